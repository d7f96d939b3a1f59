// Dijkstra seams along the half-diagonals and the split of each quadrant between its diamonds.
#include "synth/seams.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "core/error.hpp"

namespace vkbtf::synth {

GridPath min_cost_path(int width, int height, std::span<const double> cost, std::span<const unsigned char> allowed,
                       int start, int goal) {
  const int n = width * height;
  VKBTF_CHECK(width > 0 && height > 0, "path grid " << width << "x" << height << " is empty");
  VKBTF_CHECK(static_cast<int>(cost.size()) == n, "path grid: " << cost.size() << " costs for " << n << " texels");
  VKBTF_CHECK(allowed.empty() || static_cast<int>(allowed.size()) == n,
              "path grid: " << allowed.size() << " mask entries for " << n << " texels");
  VKBTF_CHECK(start >= 0 && start < n && goal >= 0 && goal < n, "path grid: start or goal outside the grid");
  for (double c : cost)
    VKBTF_CHECK(std::isfinite(c) && c >= 0, "path grid: cost " << c << " is negative or not finite");
  auto ok = [&](int i) { return allowed.empty() || allowed[i] != 0; };
  VKBTF_CHECK(ok(start) && ok(goal), "path grid: start or goal is masked out");

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<int> previous(n, -1);
  std::vector<unsigned char> done(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  dist[start] = cost[start];
  queue.push({dist[start], start});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (done[i]) continue;
    done[i] = 1;
    if (i == goal) break;
    const int x = i % width, y = i / width;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const int j = ny * width + nx;
        if (!ok(j) || done[j]) continue;
        const double nd = d + cost[j];
        if (nd < dist[j]) {
          dist[j] = nd;
          previous[j] = i;
          queue.push({nd, j});
        }
      }
  }
  VKBTF_CHECK(done[goal], "path grid: no path from texel " << start << " to texel " << goal);
  GridPath path;
  path.cost = dist[goal];
  for (int i = goal; i != -1; i = previous[i]) path.texels.push_back(i);
  std::reverse(path.texels.begin(), path.texels.end());
  return path;
}

namespace {

TileColours colours_for(Quadrant q, int horizontal_colour, int vertical_colour) {
  TileColours c;
  (horizontal_edge(q) == Edge::north ? c.north : c.south) = horizontal_colour;
  (vertical_edge(q) == Edge::east ? c.east : c.west) = vertical_colour;
  return c;
}

}  // namespace

SeamGradient::SeamGradient(const FeatureImage& features, double w) : weight(w) {
  VKBTF_CHECK(w >= 0 && std::isfinite(w), "seam gradient weight " << w << " must be 0 or a positive number");
  if (w > 0) gradient = feature_gradient(features, mean);
}

std::vector<double> seam_costs(const TileGeometry& g, const FeatureImage& f, const DiamondSet& diamonds, Quadrant q,
                               int horizontal_colour, int vertical_colour, const SeamGradient& gradient) {
  const int h = g.half();
  const TileColours c = colours_for(q, horizontal_colour, vertical_colour);
  std::vector<double> costs(static_cast<std::size_t>(h) * h);
  for (int b = 0; b < h; ++b)
    for (int a = 0; a < h; ++a) {
      const Texel p = g.tile_texel(q, {a, b});
      const std::uint32_t ta = g.source_texel(diamonds, c, p, Side::horizontal);
      const std::uint32_t tb = g.source_texel(diamonds, c, p, Side::vertical);
      double sum = 0, unused = 0;
      accumulate_distance(f.at(ta), f.at(tb), f.dims, sum, unused);
      costs[static_cast<std::size_t>(b) * h + a] = sum + gradient.penalty(ta, tb);
    }
  return costs;
}

Seam compute_seam(const TileGeometry& g, const FeatureImage& f, const DiamondSet& diamonds, Quadrant q,
                  int horizontal_colour, int vertical_colour, const SeamGradient& gradient) {
  VKBTF_CHECK(f.width == g.exemplar_width() && f.height == g.exemplar_height(),
              "seam: feature image " << f.width << "x" << f.height << " is not the " << g.exemplar_width() << "x"
                                     << g.exemplar_height() << " exemplar of the tile geometry");
  const int h = g.half();
  const std::vector<double> costs = seam_costs(g, f, diamonds, q, horizontal_colour, vertical_colour, gradient);
  std::vector<unsigned char> band(costs.size(), 0);
  for (const LocalTexel& l : g.band()) band[static_cast<std::size_t>(l.b) * h + l.a] = 1;
  const int corner = (h - 1) * h + (h - 1);
  const GridPath grid_path = min_cost_path(h, h, costs, band, 0, corner);

  Seam seam;
  seam.quadrant = q;
  seam.horizontal_colour = horizontal_colour;
  seam.vertical_colour = vertical_colour;
  seam.cost = grid_path.cost;
  constexpr unsigned char kUnset = 0, kPath = 1, kHorizontal = 2, kVertical = 3;
  std::vector<unsigned char> label(costs.size(), kUnset);
  for (int i : grid_path.texels) {
    seam.path.push_back({i % h, i / h});
    label[i] = kPath;
  }
  // Flood fill (4-connected) from each boundary arc; the 8-connected path separates them.
  auto flood = [&](unsigned char mark, auto on_arc) {
    std::vector<int> stack;
    for (int b = 0; b < h; ++b)
      for (int a = 0; a < h; ++a) {
        const int i = b * h + a;
        if (on_arc(a, b) && label[i] == kUnset) {
          label[i] = mark;
          stack.push_back(i);
        }
      }
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int a = i % h, b = i / h;
      const int next[4][2] = {{a - 1, b}, {a + 1, b}, {a, b - 1}, {a, b + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= h || n[1] >= h) continue;
        const int j = n[1] * h + n[0];
        if (label[j] != kUnset) continue;
        label[j] = mark;
        stack.push_back(j);
      }
    }
  };
  flood(kHorizontal, [h](int a, int b) { return a == 0 || b == h - 1; });
  flood(kVertical, [h](int a, int b) { return b == 0 || a == h - 1; });
  seam.sides.resize(costs.size());
  for (int b = 0; b < h; ++b)
    for (int a = 0; a < h; ++a) {
      const int i = b * h + a;
      const LocalTexel l{a, b};
      Side s = Side::horizontal;
      if (label[i] == kVertical) s = Side::vertical;
      else if (label[i] == kUnset) s = TileGeometry::default_side(l);  // a pocket enclosed by the path alone
      if (!g.in_band(l) && s != TileGeometry::default_side(l))
        VKBTF_FATAL("seam split moved texel (" << a << ", " << b << ") outside the band to the other diamond");
      seam.sides[i] = s;
    }
  return seam;
}

std::vector<Seam> compute_seams(const TileGeometry& g, const FeatureImage& f, const DiamondSet& diamonds,
                                double gradient_weight) {
  const SeamGradient gradient(f, gradient_weight);
  std::vector<Seam> seams(kOverlapCount);
  for (Quadrant q : kQuadrants)
    for (int hc = 0; hc < 2; ++hc)
      for (int vc = 0; vc < 2; ++vc)
        seams[overlap_index(q, hc, vc)] = compute_seam(g, f, diamonds, q, hc, vc, gradient);
  return seams;
}

}  // namespace vkbtf::synth
