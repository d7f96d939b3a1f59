// Representative diamonds (docs/synthesis.md, "Representative edge strips"): with two colours per
// edge direction, the middle strips of the four diamonds run along every tile edge of the plane,
// so a diamond set whose strips are much smoother (or busier) than the exemplar shows as a
// lattice, and the search's preference for small d (smooth patches differ little) drifts towards
// such sets. The filter admits a candidate set only when the mean feature gradient over its four
// edge strips is within a tolerance of the exemplar's mean gradient.
#pragma once
#include <vector>

#include "synth/features.hpp"
#include "synth/search.hpp"
#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

class EdgeStripFilter {
 public:
  // Gradient magnitude per texel: |F(x+1, y) − F(x, y)|² + |F(x, y+1) − F(x, y)|², square-rooted,
  // for x < width − 1, y < height − 1 (the forward differences of the quality measure). The strip
  // of a horizontal diamond at centre C: rows C.y − 2 … C.y + 1, columns C.x − T/2 … C.x + T/2 − 1
  // (the tile edge runs between rows C.y − 1 and C.y); of a vertical one the transpose. Throws
  // vkbtf::Error for tolerance ≤ 0 or an image that does not match the geometry.
  EdgeStripFilter(const FeatureImage& features, const TileGeometry& geometry, double tolerance);

  // Mean gradient over the four strips divided by the exemplar's mean gradient (1 when constant).
  [[nodiscard]] double relative_strip_gradient(const CandidateSet& set) const;
  [[nodiscard]] bool admits(const CandidateSet& set) const;
  [[nodiscard]] double tolerance() const { return tolerance_; }

 private:
  [[nodiscard]] double strip_sum(int x0, int y0, int x1, int y1, double& count) const;  // [x0, x1) × [y0, y1)
  int width_ = 0, height_ = 0, half_ = 0;
  double tolerance_ = 0, mean_ = 0;
  std::vector<double> gradient_;
};

}  // namespace vkbtf::synth
