// Tile interiors: candidate patch centres per tile, the closed seam in the ring, the fill.
#include "synth/interiors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <thread>

#include "core/error.hpp"
#include "core/parallel_for.hpp"
#include "synth/random.hpp"
#include "synth/seams.hpp"

namespace vkbtf::synth {
namespace {

int ring_half_width(const TileGeometry& g) {
  return std::max(0, std::min({g.overlap(), std::max(1, g.tile_size() / 16), (g.half() - 3) / 2}));
}

std::size_t atlas_texel(const TileMap& map, Texel cell, Texel p) {
  return static_cast<std::size_t>(cell.y * map.tile_size + p.y) * map.width + cell.x * map.tile_size + p.x;
}

}  // namespace

bool InteriorRing::contains(LocalTexel l) const { return std::abs(std::max(l.a, l.b) - radius) <= half_width; }

bool interiors_fit(const TileGeometry& g) {
  const int w = ring_half_width(g);
  const int r = g.half() - 2 - w;
  return r - w >= 1;
}

InteriorRing interior_ring(const TileGeometry& g) {
  VKBTF_CHECK(interiors_fit(g), "tile interiors: " << g.tile_size() << "x" << g.tile_size()
                                                   << " tiles leave no room for an interior (T ≥ 8 needed)");
  const int w = ring_half_width(g);
  return {g.half() - 2 - w, w};
}

std::array<TileInterior, kTileCount> add_tile_interiors(const TileGeometry& g, const DiamondSet& diamonds,
                                                        const FeatureImage& features, TileMap& map,
                                                        const InteriorSettings& settings) {
  const InteriorRing ring = interior_ring(g);
  VKBTF_CHECK(settings.tries >= 1, "tile interiors: tries " << settings.tries << " must be at least 1");
  VKBTF_CHECK(map.tile_size == g.tile_size() && map.exemplar_width == g.exemplar_width() &&
                  map.exemplar_height == g.exemplar_height() && features.width == g.exemplar_width() &&
                  features.height == g.exemplar_height(),
              "tile interiors: the atlas or the feature image does not match the tile geometry");
  if (map.interior.size() != map.texels()) map.interior.assign(map.texels(), 0);
  const SeamGradient gradient(features, settings.gradient_weight);
  const int t = g.tile_size(), h = g.half();
  // The ring's local texels (the same in every quadrant).
  std::vector<LocalTexel> ring_texels;
  for (int b = 0; b < h; ++b)
    for (int a = 0; a < h; ++a)
      if (ring.contains({a, b})) ring_texels.push_back({a, b});
  auto patch_texel = [&](Texel centre, Texel p) {
    return static_cast<std::uint32_t>((centre.y + p.y - h) * g.exemplar_width() + centre.x + p.x - h);
  };
  // Centres that would repeat a diamond triangle, then the interiors chosen so far.
  std::vector<Texel> taken;
  for (int c = 0; c < 2; ++c) {
    taken.push_back({diamonds.horizontal[c].x, diamonds.horizontal[c].y + h});
    taken.push_back({diamonds.horizontal[c].x, diamonds.horizontal[c].y - h});
    taken.push_back({diamonds.vertical[c].x + h, diamonds.vertical[c].y});
    taken.push_back({diamonds.vertical[c].x - h, diamonds.vertical[c].y});
  }
  const int keep_away = std::max(2, t / 8);
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::array<TileInterior, kTileCount> out;
  for (int index = 0; index < kTileCount; ++index) {
    const Texel cell = atlas_cell(tile_colours(index));
    SplitMix64 rng(hash_ints(settings.seed, index, 0x696e746572696f72));  // "interior"
    std::vector<Texel> candidates, fallback;
    for (int draw = 0; draw < 8 * settings.tries && static_cast<int>(candidates.size()) < settings.tries; ++draw) {
      const Texel c{rng.uniform(g.centre_min(), g.centre_max_x()), rng.uniform(g.centre_min(), g.centre_max_y())};
      const bool near = std::any_of(taken.begin(), taken.end(), [&](const Texel& u) {
        return std::max(std::abs(u.x - c.x), std::abs(u.y - c.y)) < keep_away;
      });
      (near ? fallback : candidates).push_back(c);
    }
    if (candidates.empty()) candidates = fallback;  // an exemplar too small to keep away
    std::vector<double> rms(candidates.size(), 0.0);
    parallel_for(candidates.size(), threads, [&](std::size_t k) {
      double diff = 0, norm = 0;
      for (Quadrant q : kQuadrants)
        for (const LocalTexel& l : ring_texels) {
          const Texel p = g.tile_texel(q, l);
          accumulate_distance(features.at(patch_texel(candidates[k], p)),
                              features.at(map.source[atlas_texel(map, cell, p)]), features.dims, diff, norm);
        }
      rms[k] = std::sqrt(diff / static_cast<double>(4 * ring_texels.size()));
    });
    const std::size_t best = static_cast<std::size_t>(std::min_element(rms.begin(), rms.end()) - rms.begin());
    TileInterior& interior = out[static_cast<std::size_t>(index)];
    interior.centre = candidates[best];
    interior.ring_rms = rms[best];
    taken.push_back(interior.centre);

    for (Quadrant q : kQuadrants) {
      std::vector<double> cost(static_cast<std::size_t>(h) * h, 0.0);
      std::vector<unsigned char> allowed(cost.size(), 0);
      for (const LocalTexel& l : ring_texels) {
        const Texel p = g.tile_texel(q, l);
        const std::uint32_t ta = patch_texel(interior.centre, p), tb = map.source[atlas_texel(map, cell, p)];
        const float* a = features.at(ta);
        const float* b = features.at(tb);
        double c = gradient.penalty(ta, tb);
        for (int d = 0; d < features.dims; ++d)
          c += (static_cast<double>(a[d]) - b[d]) * (static_cast<double>(a[d]) - b[d]);
        const std::size_t i = static_cast<std::size_t>(l.b) * h + l.a;
        cost[i] = c;
        allowed[i] = 1;
      }
      const GridPath path = min_cost_path(h, h, cost, allowed, ring.radius * h, ring.radius);
      interior.cost += path.cost;
      std::vector<unsigned char> blocked(cost.size(), 0);
      for (int i : path.texels) {
        blocked[static_cast<std::size_t>(i)] = 1;
        interior.paths[static_cast<std::size_t>(q)].push_back({i % h, i / h});
      }
      // The texels 4-connected to the tile centre (local (0, 0)) without crossing the path.
      std::vector<unsigned char> inside(cost.size(), 0);
      std::vector<int> stack{0};
      inside[0] = 1;
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const int a = i % h, b = i / h;
        const int next[4][2] = {{a + 1, b}, {a - 1, b}, {a, b + 1}, {a, b - 1}};
        for (const auto& n : next) {
          if (n[0] < 0 || n[1] < 0 || n[0] >= h || n[1] >= h) continue;
          const int j = n[1] * h + n[0];
          if (blocked[static_cast<std::size_t>(j)] || inside[static_cast<std::size_t>(j)]) continue;
          inside[static_cast<std::size_t>(j)] = 1;
          stack.push_back(j);
        }
      }
      for (int i = 0; i < h * h; ++i) {
        const Texel p = g.tile_texel(q, {i % h, i / h});
        const std::size_t at = atlas_texel(map, cell, p);
        if (inside[static_cast<std::size_t>(i)]) {
          VKBTF_CHECK(std::max(i % h, i / h) <= h - 2, "tile interiors: the fill reached an edge row");
          map.source[at] = patch_texel(interior.centre, p);
          map.seam[at] = 0;
          map.interior[at] = 1;
          ++interior.texels;
        } else if (blocked[static_cast<std::size_t>(i)]) {
          map.seam[at] = 1;
        }
      }
    }
  }
  return out;
}

}  // namespace vkbtf::synth
