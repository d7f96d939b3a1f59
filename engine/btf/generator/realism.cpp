// The near-black share of an image and its accumulation over images.
#include "btf/generator/realism.hpp"

#include <algorithm>
#include <vector>

namespace vkbtf {

double near_black_share(const Image& image) {
  const std::size_t n = image.texels();
  if (n == 0) return 0.0;
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i)
    y[i] = 0.2126 * image.rgb[3 * i] + 0.7152 * image.rgb[3 * i + 1] + 0.0722 * image.rgb[3 * i + 2];
  std::vector<double> sorted = y;
  const auto k = static_cast<std::ptrdiff_t>(0.95 * double(n - 1));
  std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
  const double threshold = kNearBlackFraction * sorted[static_cast<std::size_t>(k)];
  // With a 95th percentile of 0, the black texels themselves are the near-black ones.
  const auto dark = std::count_if(y.begin(), y.end(), [&](double v) { return threshold > 0 ? v < threshold : v <= 0; });
  return double(dark) / double(n);
}

void NearBlackStats::add(const Image& image) {
  const double share = near_black_share(image);
  ++images_;
  sum_ += share;
  max_ = std::max(max_, share);
}

}  // namespace vkbtf
