// How much a BTF image looks like a measured one: the share of near-black texels (linear Rec. 709
// luminance below 2 % of the image's 95th-percentile luminance), which a sample lit only
// straight from a point lamp has in every shadow and a measured sample hardly has.
#pragma once
#include <cstddef>

#include "btf/directions.hpp"
#include "core/image.hpp"

namespace vkbtf {

inline constexpr double kNearBlackFraction = 0.02;  // of the 95th-percentile luminance
inline constexpr double kRealismLightThetaMin = 60.0, kRealismLightThetaMax = 75.0;

// The share of near-black texels in one image, in [0, 1] (where the 95th percentile is 0: of black ones).
[[nodiscard]] double near_black_share(const Image& image);

// The near-black shares of the images whose light lies at θ ∈ [60°, 75°], accumulated.
class NearBlackStats {
 public:
  static bool counts(const Direction& light) {
    return light.theta_deg >= kRealismLightThetaMin && light.theta_deg <= kRealismLightThetaMax;
  }
  void add(const Image& image);
  [[nodiscard]] std::size_t images() const { return images_; }
  [[nodiscard]] double mean() const { return images_ ? sum_ / double(images_) : 0.0; }
  [[nodiscard]] double max() const { return max_; }

 private:
  std::size_t images_ = 0;
  double sum_ = 0, max_ = 0;
};

}  // namespace vkbtf
