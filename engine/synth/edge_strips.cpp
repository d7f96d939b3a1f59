// The representative-diamond filter: feature and image gradients along the four edge strips of a set.
#include "synth/edge_strips.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vkbtf::synth {

EdgeStripFilter::EdgeStripFilter(const FeatureImage& f, const TileGeometry& g, double tolerance)
    : width_(f.width), height_(f.height), half_(g.half()), tolerance_(tolerance) {
  VKBTF_CHECK(tolerance > 0 && std::isfinite(tolerance),
              "edge-strip tolerance " << tolerance << " must be greater than 0");
  VKBTF_CHECK(f.width == g.exemplar_width() && f.height == g.exemplar_height() && f.width >= 2 && f.height >= 2,
              "edge-strip filter: feature image " << f.width << "x" << f.height << " does not match the "
                                                  << g.exemplar_width() << "x" << g.exemplar_height() << " exemplar");
  double mean = 0;
  const std::vector<double> gradient = feature_gradient(f, mean);
  features_ = make_layer(gradient, mean);
}

EdgeStripFilter::Layer EdgeStripFilter::make_layer(const std::vector<double>& gradient, double mean) const {
  Layer layer;
  layer.mean = mean;
  const std::size_t w = static_cast<std::size_t>(width_) + 1;
  layer.prefix.assign(w * (static_cast<std::size_t>(height_) + 1), 0.0);
  for (int y = 0; y < height_; ++y) {
    double row = 0;
    for (int x = 0; x < width_; ++x) {
      row += gradient[static_cast<std::size_t>(y) * width_ + x];
      layer.prefix[(y + 1) * w + x + 1] = layer.prefix[y * w + x + 1] + row;
    }
  }
  return layer;
}

void EdgeStripFilter::add_direction_images(const std::vector<ImageView>& images, double tolerance) {
  VKBTF_CHECK(tolerance > 0 && std::isfinite(tolerance),
              "edge-strip direction tolerance " << tolerance << " must be greater than 0");
  direction_tolerance_ = tolerance;
  for (const ImageView& image : images) {
    VKBTF_CHECK(image.width == width_ && image.height == height_,
                "edge-strip filter: direction image " << image.width << "x" << image.height << " does not match the "
                                                      << width_ << "x" << height_ << " exemplar");
    std::vector<double> gradient(static_cast<std::size_t>(width_) * height_, 0.0);
    double sum = 0;
    for (int y = 0; y + 1 < height_; ++y)
      for (int x = 0; x + 1 < width_; ++x)
        sum += gradient[static_cast<std::size_t>(y) * width_ + x] = gradient_magnitude(image, x, y);
    directions_.push_back(make_layer(gradient, sum / (static_cast<double>(width_ - 1) * (height_ - 1))));
  }
}

double EdgeStripFilter::strip_sum(const Layer& layer, int x0, int y0, int x1, int y1, double& count) const {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, width_ - 1), y1 = std::min(y1, height_ - 1);
  if (x1 <= x0 || y1 <= y0) return 0.0;
  count += static_cast<double>(x1 - x0) * (y1 - y0);
  const std::size_t w = static_cast<std::size_t>(width_) + 1;
  const auto at = [&](int x, int y) { return layer.prefix[static_cast<std::size_t>(y) * w + x]; };
  return at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0);
}

double EdgeStripFilter::relative(const Layer& layer, const CandidateSet& c) const {
  if (layer.mean <= 0) return 1.0;
  double sum = 0, count = 0;
  for (const Texel& h : c.horizontal) sum += strip_sum(layer, h.x - half_, h.y - 2, h.x + half_, h.y + 2, count);
  for (const Texel& v : c.vertical) sum += strip_sum(layer, v.x - 2, v.y - half_, v.x + 2, v.y + half_, count);
  return count > 0 ? sum / count / layer.mean : 1.0;
}

double EdgeStripFilter::relative_strip_gradient(const CandidateSet& c) const { return relative(features_, c); }

double EdgeStripFilter::worst_direction_deviation(const CandidateSet& c) const {
  double worst = 0;
  for (const Layer& layer : directions_) worst = std::max(worst, std::abs(relative(layer, c) - 1.0));
  return worst;
}

bool EdgeStripFilter::admits(const CandidateSet& c) const {
  return std::abs(relative_strip_gradient(c) - 1.0) <= tolerance_ &&
         (directions_.empty() || worst_direction_deviation(c) <= direction_tolerance_);
}

}  // namespace vkbtf::synth
