// The representative-diamond filter: feature gradients along the four edge strips of a set.
#include "synth/edge_strips.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vkbtf::synth {

EdgeStripFilter::EdgeStripFilter(const FeatureImage& f, const TileGeometry& g, double tolerance)
    : width_(f.width), height_(f.height), half_(g.half()), tolerance_(tolerance) {
  VKBTF_CHECK(tolerance > 0 && std::isfinite(tolerance), "edge-strip tolerance " << tolerance << " must be greater than 0");
  VKBTF_CHECK(f.width == g.exemplar_width() && f.height == g.exemplar_height() && f.width >= 2 && f.height >= 2,
              "edge-strip filter: feature image " << f.width << "x" << f.height << " does not match the "
                                                  << g.exemplar_width() << "x" << g.exemplar_height() << " exemplar");
  gradient_.assign(f.texels(), 0.0);
  double sum = 0;
  for (int y = 0; y + 1 < f.height; ++y)
    for (int x = 0; x + 1 < f.width; ++x) {
      const float* here = f.at(x, y);
      const float* right = f.at(x + 1, y);
      const float* below = f.at(x, y + 1);
      double s = 0;
      for (int d = 0; d < f.dims; ++d) {
        const double gx = static_cast<double>(right[d]) - here[d], gy = static_cast<double>(below[d]) - here[d];
        s += gx * gx + gy * gy;
      }
      const double m = std::sqrt(s);
      gradient_[static_cast<std::size_t>(y) * f.width + x] = m;
      sum += m;
    }
  mean_ = sum / (static_cast<double>(f.width - 1) * (f.height - 1));
}

double EdgeStripFilter::strip_sum(int x0, int y0, int x1, int y1, double& count) const {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, width_ - 1), y1 = std::min(y1, height_ - 1);
  double s = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) s += gradient_[static_cast<std::size_t>(y) * width_ + x];
  count += std::max(0, x1 - x0) * static_cast<double>(std::max(0, y1 - y0));
  return s;
}

double EdgeStripFilter::relative_strip_gradient(const CandidateSet& c) const {
  if (mean_ <= 0) return 1.0;
  double sum = 0, count = 0;
  for (const Texel& h : c.horizontal) sum += strip_sum(h.x - half_, h.y - 2, h.x + half_, h.y + 2, count);
  for (const Texel& v : c.vertical) sum += strip_sum(v.x - 2, v.y - half_, v.x + 2, v.y + half_, count);
  return count > 0 ? sum / count / mean_ : 1.0;
}

bool EdgeStripFilter::admits(const CandidateSet& c) const {
  return std::abs(relative_strip_gradient(c) - 1.0) <= tolerance_;
}

}  // namespace vkbtf::synth
