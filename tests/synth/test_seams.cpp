// Dijkstra seams (docs/design.md §5): minimal against brute force over all simple paths on small
// grids; seams are connected, inside the band, pinned at the centre and the corner.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <functional>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "synth/seams.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

// Minimum over all simple 8-connected paths by depth-first enumeration (pruned only by the best
// cost found so far, which is exact for positive costs).
double brute_force_min(int w, int h, const std::vector<double>& cost, const std::vector<unsigned char>& allowed,
                       int start, int goal, bool prune) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<unsigned char> on_path(cost.size(), 0);
  std::function<void(int, double)> walk = [&](int i, double sum) {
    if (prune && sum >= best) return;
    if (i == goal) {
      best = std::min(best, sum);
      return;
    }
    on_path[i] = 1;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = i % w + dx, y = i / w + dy;
        if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= w || y >= h) continue;
        const int j = y * w + x;
        if (on_path[j] || !allowed[j]) continue;
        walk(j, sum + cost[j]);
      }
    on_path[i] = 0;
  };
  walk(start, cost[start]);
  return best;
}

bool adjacent8(int i, int j, int w) { return i != j && std::abs(i % w - j % w) <= 1 && std::abs(i / w - j / w) <= 1; }

bool on_path(const Seam& s, LocalTexel l) {
  for (const LocalTexel& p : s.path)
    if (p == l) return true;
  return false;
}

// Uniform noise of two dimensions; `ramp`: its amplitude grows from 0 on the left to 1 on the right.
FeatureImage noise_features(int size, unsigned seed, bool ramp) {
  FeatureImage f{size, size, 2, std::vector<float>(static_cast<std::size_t>(size) * size * 2)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int d = 0; d < 2; ++d)
        f.values[(static_cast<std::size_t>(y) * size + x) * 2 + d] = (ramp ? x / float(size) : 1.0f) * uni(rng);
  return f;
}

}  // namespace

TEST_CASE("synth seams: Dijkstra equals brute force over all simple paths", "[synth]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> uni(0.05, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    const bool small = trial < 4;
    const int w = small ? 3 : 4, h = small ? 3 : 5;
    std::vector<double> cost(w * h);
    for (auto& c : cost) c = uni(rng);
    std::vector<unsigned char> allowed(w * h, 1);
    if (trial % 2 == 1)
      for (auto& a : allowed) a = uni(rng) < 0.8;
    const int start = static_cast<int>(rng() % (w * h));
    const int goal = static_cast<int>(rng() % (w * h));
    allowed[start] = allowed[goal] = 1;
    const double brute = brute_force_min(w, h, cost, allowed, start, goal, !small);
    if (std::isinf(brute)) {
      CHECK_THROWS_WITH(min_cost_path(w, h, cost, allowed, start, goal), Catch::Contains("no path"));
      continue;
    }
    const GridPath path = min_cost_path(w, h, cost, allowed, start, goal);
    CHECK(path.cost == Approx(brute).epsilon(1e-12));
    REQUIRE(!path.texels.empty());
    CHECK(path.texels.front() == start);
    CHECK(path.texels.back() == goal);
    double sum = 0;
    for (std::size_t i = 0; i < path.texels.size(); ++i) {
      sum += cost[path.texels[i]];
      CHECK(allowed[path.texels[i]]);
      if (i > 0) CHECK(adjacent8(path.texels[i - 1], path.texels[i], w));
    }
    CHECK(sum == Approx(path.cost).epsilon(1e-12));
  }
  const std::vector<double> bad{1, -1, 1, 1};
  CHECK_THROWS_WITH(min_cost_path(2, 2, bad, {}, 0, 3), Catch::Contains("negative"));
}

TEST_CASE("synth seams: each half-diagonal seam is connected, in its band and splits at its path", "[synth]") {
  const int size = 24;
  const FeatureImage f = noise_features(size, 7, false);
  const TileGeometry g(16, 3, size, size);
  const DiamondSet diamonds{{Texel{8, 8}, Texel{15, 9}}, {Texel{9, 16}, Texel{12, 12}}};
  const std::vector<Seam> seams = compute_seams(g, f, diamonds);
  const SeamGradient gradient(f, kDefaultSeamGradientWeight);  // compute_seams' default cost
  REQUIRE(seams.size() == 16);
  const int h = g.half();
  for (Quadrant q : kQuadrants)
    for (int hc = 0; hc < 2; ++hc)
      for (int vc = 0; vc < 2; ++vc) {
        const Seam& s = seams[overlap_index(q, hc, vc)];
        CHECK(s.quadrant == q);
        REQUIRE(!s.path.empty());
        CHECK(s.path.front() == LocalTexel{0, 0});
        CHECK(s.path.back() == LocalTexel{h - 1, h - 1});
        const auto costs = seam_costs(g, f, diamonds, q, hc, vc, gradient);
        double sum = 0;
        for (std::size_t i = 0; i < s.path.size(); ++i) {
          const LocalTexel l = s.path[i];
          CHECK(g.in_band(l));
          CHECK(s.side(l, h) == Side::horizontal);
          sum += costs[static_cast<std::size_t>(l.b) * h + l.a];
          if (i > 0) CHECK(std::max(std::abs(l.a - s.path[i - 1].a), std::abs(l.b - s.path[i - 1].b)) == 1);
        }
        CHECK(sum == Approx(s.cost).epsilon(1e-12));
        // Brute force over the band confirms minimality (band: 8x8 grid, pruned DFS).
        std::vector<unsigned char> band(costs.size(), 0);
        for (const LocalTexel& l : g.band()) band[static_cast<std::size_t>(l.b) * h + l.a] = 1;
        if (q == Quadrant::north_east && hc == 0 && vc == 0)
          CHECK(s.cost == Approx(brute_force_min(h, h, costs, band, 0, h * h - 1, true)).epsilon(1e-12));
        // Outside the band every texel keeps the diamond of its nearest edge; the split is
        // 4-separated by the path (no horizontal texel 4-touches a vertical one off the path).
        for (int b = 0; b < h; ++b)
          for (int a = 0; a < h; ++a) {
            const LocalTexel l{a, b};
            if (!g.in_band(l)) CHECK(s.side(l, h) == TileGeometry::default_side(l));
            if (a + 1 < h && !on_path(s, l) && !on_path(s, {a + 1, b})) CHECK(s.side(l, h) == s.side({a + 1, b}, h));
            if (b + 1 < h && !on_path(s, l) && !on_path(s, {a, b + 1})) CHECK(s.side(l, h) == s.side({a, b + 1}, h));
          }
      }
  // Identical diamonds make every cost zero.
  const DiamondSet same{{Texel{10, 10}, Texel{10, 10}}, {Texel{10, 10}, Texel{10, 10}}};
  FeatureImage flat{size, size, 1, std::vector<float>(size * size, 0.5f)};
  CHECK(compute_seam(g, flat, same, Quadrant::south_west, 1, 0).cost == 0);
}

TEST_CASE(
    "synth seams: the gradient term adds weight times the squared distance of the mean gradient from the exemplar's",
    "[synth]") {
  const int size = 24;
  const FeatureImage f = noise_features(size, 3, true);
  const TileGeometry g(16, 3, size, size);
  const DiamondSet diamonds{{Texel{8, 8}, Texel{15, 9}}, {Texel{9, 16}, Texel{12, 12}}};
  auto grad = [&](int x, int y) {
    if (x + 1 >= size || y + 1 >= size) return 0.0;
    double s = 0;
    for (int d = 0; d < 2; ++d) {
      const double gx = double(f.at(x + 1, y)[d]) - f.at(x, y)[d], gy = double(f.at(x, y + 1)[d]) - f.at(x, y)[d];
      s += gx * gx + gy * gy;
    }
    return std::sqrt(s);
  };
  double mean = 0;
  for (int y = 0; y + 1 < size; ++y)
    for (int x = 0; x + 1 < size; ++x) mean += grad(x, y) / ((size - 1.0) * (size - 1.0));
  const double weight = 2.5;
  const SeamGradient gradient(f, weight);
  CHECK(gradient.mean == Approx(mean).epsilon(1e-12));
  const int h = g.half();
  for (Quadrant q : kQuadrants) {
    const auto plain = seam_costs(g, f, diamonds, q, 1, 0);
    const auto with = seam_costs(g, f, diamonds, q, 1, 0, gradient);
    TileColours c;  // horizontal colour 1, vertical colour 0
    (horizontal_edge(q) == Edge::north ? c.north : c.south) = 1;
    for (int b = 0; b < h; ++b)
      for (int a = 0; a < h; ++a) {
        const Texel p = g.tile_texel(q, {a, b});
        const std::uint32_t ta = g.source_texel(diamonds, c, p, Side::horizontal),
                            tb = g.source_texel(diamonds, c, p, Side::vertical);
        const double m = 0.5 * (grad(int(ta % size), int(ta / size)) + grad(int(tb % size), int(tb / size))) - mean;
        const std::size_t i = static_cast<std::size_t>(b) * h + a;
        CHECK(with[i] - plain[i] == Approx(weight * m * m).margin(1e-12));
      }
  }
  CHECK_THROWS_WITH(SeamGradient(f, -1.0), Catch::Contains("must be 0 or a positive number"));
  CHECK(SeamGradient(f, 0.0).penalty(0, 5) == 0);
}
