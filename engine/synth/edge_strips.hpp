// Representative diamonds (docs/synthesis.md, "Representative edge strips"): with two colours per
// edge direction, the middle strips of the four diamonds run along every tile edge of the plane,
// so a diamond set whose strips are much smoother (or busier) than the exemplar shows as a
// lattice, and the search's preference for small d (smooth patches differ little) drifts towards
// such sets. The filter admits a candidate set only when the mean feature gradient over its four
// edge strips is within a tolerance of the exemplar's mean gradient and, where direction images
// are given, the mean image gradient of the strips is within a second tolerance of each image's
// own mean gradient at every one of those view/light pairs.
#pragma once
#include <vector>

#include "synth/features.hpp"
#include "synth/quality.hpp"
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

  // Adds decompressed images of the exemplar (one per view/light pair, the size of the feature
  // image): a set is then admitted only when, at every image, its strips' mean image gradient
  // (gradient_magnitude of quality.hpp) over the image's mean gradient is within `tolerance` of 1.
  void add_direction_images(const std::vector<ImageView>& images, double tolerance);

  // Mean gradient over the four strips divided by the exemplar's mean gradient (1 when constant).
  [[nodiscard]] double relative_strip_gradient(const CandidateSet& set) const;
  // Max over the direction images of |strip gradient / image mean gradient − 1| (0 with none).
  [[nodiscard]] double worst_direction_deviation(const CandidateSet& set) const;
  [[nodiscard]] bool admits(const CandidateSet& set) const;
  [[nodiscard]] double tolerance() const { return tolerance_; }

 private:
  // A summed-area table of one gradient image: (width + 1) × (height + 1) prefix sums.
  struct Layer {
    std::vector<double> prefix;
    double mean = 0;
  };
  [[nodiscard]] Layer make_layer(const std::vector<double>& gradient, double mean) const;
  [[nodiscard]] double relative(const Layer& layer, const CandidateSet& set) const;
  [[nodiscard]] double strip_sum(const Layer& layer, int x0, int y0, int x1, int y1, double& count) const;
  int width_ = 0, height_ = 0, half_ = 0;
  double tolerance_ = 0, direction_tolerance_ = 0;
  Layer features_;
  std::vector<Layer> directions_;
};

}  // namespace vkbtf::synth
