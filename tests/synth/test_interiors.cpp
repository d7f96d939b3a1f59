// Tile interiors (docs/synthesis.md): each tile's own patch stays clear of the tile's edges (so
// neighbouring tiles still agree there), copies one contiguous exemplar patch, is bounded by the
// minimum-cost closed seam, and lowers the share of identical texel pairs at lag T from ½ to the
// value the map predicts exactly over the independent edge colours.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "core/error.hpp"
#include "synth/interiors.hpp"
#include "synth/tile_set.hpp"
#include "synth/tiling.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

FeatureImage random_features(int w, int h, int dims, unsigned seed) {
  FeatureImage f{w, h, dims, std::vector<float>(static_cast<std::size_t>(w) * h * dims)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (auto& v : f.values) v = uni(rng);
  return f;
}

std::uint32_t tile_source(const TileMap& m, TileColours c, int x, int y) {
  const Texel cell = atlas_cell(c);
  return m.at(cell.x * m.tile_size + x, cell.y * m.tile_size + y);
}

// The expected share of texel pairs at lag (T, 0) that copy the same exemplar texel, over the
// 2⁷ equally likely colourings of two horizontal neighbours (the right tile's W is the left's E),
// averaged with lag (0, T) (the lower tile's N is the upper's S).
double expected_same_source(const TileMap& m) {
  const int t = m.tile_size;
  double same = 0;
  for (int bits = 0; bits < 128; ++bits) {
    const int b[7] = {bits & 1,      bits >> 1 & 1, bits >> 2 & 1, bits >> 3 & 1,
                      bits >> 4 & 1, bits >> 5 & 1, bits >> 6 & 1};
    const TileColours left{b[0], b[1], b[2], b[3]}, right{b[4], b[5], b[6], b[1]};
    const TileColours upper{b[0], b[1], b[2], b[3]}, lower{b[2], b[4], b[5], b[6]};
    for (int y = 0; y < t; ++y)
      for (int x = 0; x < t; ++x) {
        same += tile_source(m, left, x, y) == tile_source(m, right, x, y);
        same += tile_source(m, upper, x, y) == tile_source(m, lower, x, y);
      }
  }
  return same / (2.0 * 128 * t * t);
}

double measured_same_source(const TileMap& m, int size, std::uint64_t seed) {
  const int t = m.tile_size;
  const std::vector<std::uint32_t> src = compose(tiling_atlas_map(t, size, size, seed), m.source);
  std::size_t same = 0, n = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const std::uint32_t here = src[static_cast<std::size_t>(y) * size + x];
      if (x + t < size) same += here == src[static_cast<std::size_t>(y) * size + x + t], ++n;
      if (y + t < size) same += here == src[static_cast<std::size_t>(y + t) * size + x], ++n;
    }
  return static_cast<double>(same) / static_cast<double>(n);
}

}  // namespace

TEST_CASE("synth interiors: the patch stays off the tile edges, is contiguous and bounded by its seam", "[synth]") {
  const int W = 72, H = 64, T = 16;
  const FeatureImage f = random_features(W, H, 4, 5);
  TileSetSettings settings;
  settings.tile_size = T;
  settings.overlap = 2;
  settings.search = {0.5, 8, 3};
  TileSynthesis set = build_tile_set(f, settings);
  const TileMap frame = set.atlas;
  const TileGeometry& g = set.geometry;
  REQUIRE(interiors_fit(g));
  const InteriorRing ring = interior_ring(g);
  CHECK(ring.half_width == 1);  // min(overlap 2, T/16 = 1, (T/2 − 3)/2 = 2)
  CHECK(ring.radius == T / 2 - 2 - 1);
  const auto interiors = add_tile_interiors(g, set.search.diamonds, f, set.atlas, {16, 9});
  const int h = T / 2;
  for (int i = 0; i < kTileCount; ++i) {
    const TileColours c = tile_colours(i);
    const TileInterior& in = interiors[static_cast<std::size_t>(i)];
    int copied = 0;
    for (int y = 0; y < T; ++y)
      for (int x = 0; x < T; ++x) {
        const Texel cell = atlas_cell(c);
        const std::size_t at = static_cast<std::size_t>(cell.y * T + y) * set.atlas.width + cell.x * T + x;
        const LocalTexel l = g.local_of({x, y});
        const int m = std::max(l.a, l.b);
        if (set.atlas.interior[at]) {
          ++copied;
          CHECK(m <= ring.radius + ring.half_width);
          CHECK(set.atlas.source[at] == static_cast<std::uint32_t>((in.centre.y + y - h) * W + in.centre.x + x - h));
          CHECK(set.atlas.seam[at] == 0);
        } else {
          // Outside the patch nothing changed: edge rows and columns stay the diamonds'.
          CHECK(set.atlas.source[at] == frame.source[at]);
          if (m < ring.radius - ring.half_width) FAIL_CHECK("texel inside the ring kept the frame");
        }
      }
    CHECK(copied == in.texels);
    CHECK(copied > (2 * (ring.radius - ring.half_width)) * (2 * (ring.radius - ring.half_width)));
    // Each quadrant's path runs inside the ring from (0, r) to (r, 0), 8-connected.
    for (const auto& path : in.paths) {
      REQUIRE(!path.empty());
      CHECK(path.front() == LocalTexel{0, ring.radius});
      CHECK(path.back() == LocalTexel{ring.radius, 0});
      for (std::size_t k = 0; k < path.size(); ++k) {
        CHECK(ring.contains(path[k]));
        if (k) CHECK(std::max(std::abs(path[k].a - path[k - 1].a), std::abs(path[k].b - path[k - 1].b)) == 1);
      }
    }
    // The 16 interiors are distinct and repeat no diamond triangle.
    for (int j = 0; j < i; ++j) {
      const Texel o = interiors[static_cast<std::size_t>(j)].centre;
      CHECK(std::max(std::abs(o.x - in.centre.x), std::abs(o.y - in.centre.y)) >= 2);
    }
  }
  // Determinism.
  TileMap again = frame;
  const auto second = add_tile_interiors(g, set.search.diamonds, f, again, {16, 9});
  CHECK(again.source == set.atlas.source);
  CHECK(second[5].centre == interiors[5].centre);
}

TEST_CASE("synth interiors: repetition at lag T drops from one half to the predicted share", "[synth]") {
  const int W = 128, T = 32;
  const FeatureImage f = random_features(W, W, 3, 8);
  TileSetSettings settings;
  settings.tile_size = T;
  settings.overlap = 4;
  settings.search = {0.5, 8, 4};
  TileSynthesis set = build_tile_set(f, settings);
  const double before = expected_same_source(set.atlas);
  // Without interiors every triangle is shared with probability ½ (band texels a little less).
  CHECK(before > 0.45);
  CHECK(before <= 0.5);
  (void)add_tile_interiors(set.geometry, set.search.diamonds, f, set.atlas, {8, 4});
  const double after = expected_same_source(set.atlas);
  INFO("same-source share at lag T: " << before << " without interiors, " << after << " with");
  CHECK(after < 0.35);
  for (std::uint64_t seed : {1u, 2u, 3u}) CHECK(std::abs(measured_same_source(set.atlas, 512, seed) - after) < 0.04);
}

TEST_CASE("synth interiors: tiles too small for a ring are refused", "[synth]") {
  const TileGeometry tiny(4, 0, 16, 16);
  CHECK_FALSE(interiors_fit(tiny));
  CHECK_THROWS_WITH(interior_ring(tiny), Catch::Contains("no room for an interior"));
  CHECK(interiors_fit(TileGeometry(8, 1, 16, 16)));
}
