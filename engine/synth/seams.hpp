// Minimum-cost seams (docs/design.md §5): Dijkstra on an 8-connected grid with per-texel costs, and the
// seam of one half-diagonal: the cheapest path through its quadrant's overlap band from the texel
// at the tile centre to the corner texel, which splits the quadrant between its two diamonds.
#pragma once
#include <span>
#include <vector>

#include "synth/features.hpp"
#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

// A path of grid texels (index y * width + x) and its cost: the sum of the costs of all its
// texels, both ends included.
struct GridPath {
  std::vector<int> texels;
  double cost = 0;
};

// The minimum-cost 8-connected path from `start` to `goal` through texels whose `allowed` entry
// is non-zero (empty `allowed`: all texels). Costs must be finite and ≥ 0. Deterministic: ties
// between equal costs are broken by texel index. Throws vkbtf::Error when no path exists.
[[nodiscard]] GridPath min_cost_path(int width, int height, std::span<const double> cost,
                                     std::span<const unsigned char> allowed, int start, int goal);

// The seam of one half-diagonal for horizontal colour h and vertical colour v.
struct Seam {
  Quadrant quadrant = Quadrant::north_east;
  int horizontal_colour = 0;
  int vertical_colour = 0;
  std::vector<LocalTexel> path;  // from (0,0) at the tile centre to (T/2−1, T/2−1) at the corner
  double cost = 0;               // Σ over the path of |F_h(p) − F_v(p)|²
  std::vector<Side> sides;       // (T/2)² entries, index b·T/2 + a: the diamond each texel copies

  [[nodiscard]] Side side(LocalTexel l, int half) const { return sides[static_cast<std::size_t>(l.b) * half + l.a]; }
};

// The gradient term of the seam cost (docs/synthesis.md, "Seams that keep the contrast"): a
// minimum-cost path of |F_a − F_b|² alone runs where both patches are smooth (smooth texels differ
// little), so the texels around seams came out smoother than the rest. The cost of a texel whose
// two candidates a, b have feature gradients g_a, g_b (feature_gradient) is then
//   |F_a − F_b|² + weight · (½(g_a + g_b) − ḡ)²,   ḡ the exemplar's mean feature gradient,
// which steers the path to texels of typical contrast. weight 0: the plain difference.
inline constexpr double kDefaultSeamGradientWeight = 0.0;  // off: measured, no clear gain (docs)
struct SeamGradient {
  SeamGradient() = default;
  SeamGradient(const FeatureImage& features, double weight);
  [[nodiscard]] double penalty(std::size_t texel_a, std::size_t texel_b) const {
    if (weight == 0) return 0.0;
    const double g = 0.5 * (gradient[texel_a] + gradient[texel_b]) - mean;
    return weight * g * g;
  }
  std::vector<double> gradient;
  double mean = 0, weight = 0;
};

// Per-texel seam costs |F_h(p) − F_v(p)|² (+ the gradient term) over the quadrant, index b·T/2 + a.
[[nodiscard]] std::vector<double> seam_costs(const TileGeometry& geometry, const FeatureImage& features,
                                             const DiamondSet& diamonds, Quadrant q, int horizontal_colour,
                                             int vertical_colour, const SeamGradient& gradient = {});

// Dijkstra inside the band, then the sides: texels 4-connected (not crossing the path) to the
// quadrant's horizontal boundary (a = 0 or b = T/2−1) copy the horizontal diamond, those connected
// to the vertical boundary (b = 0 or a = T/2−1) the vertical one, path texels the horizontal one.
// Texels outside the band always keep their default side (nearest edge).
[[nodiscard]] Seam compute_seam(const TileGeometry& geometry, const FeatureImage& features, const DiamondSet& diamonds,
                                Quadrant q, int horizontal_colour, int vertical_colour,
                                const SeamGradient& gradient = {});

// All 16 seams, indexed by overlap_index(q, h, v).
[[nodiscard]] std::vector<Seam> compute_seams(const TileGeometry& geometry, const FeatureImage& features,
                                              const DiamondSet& diamonds,
                                              double gradient_weight = kDefaultSeamGradientWeight);

}  // namespace vkbtf::synth
