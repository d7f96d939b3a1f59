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

bool adjacent8(int i, int j, int w) {
  return i != j && std::abs(i % w - j % w) <= 1 && std::abs(i / w - j / w) <= 1;
}

bool on_path(const Seam& s, LocalTexel l) {
  for (const LocalTexel& p : s.path)
    if (p == l) return true;
  return false;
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
  FeatureImage f{size, size, 2, {}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  f.values.resize(f.texels() * 2);
  for (auto& v : f.values) v = uni(rng);
  const TileGeometry g(16, 3, size, size);
  const DiamondSet diamonds{{Texel{8, 8}, Texel{15, 9}}, {Texel{9, 16}, Texel{12, 12}}};
  const std::vector<Seam> seams = compute_seams(g, f, diamonds);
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
        const auto costs = seam_costs(g, f, diamonds, q, hc, vc);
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
