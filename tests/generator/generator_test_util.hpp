// Helpers of the generator tests: luminance, image statistics, self-similarity under shifts, and
// the difference between a backend's images and the CPU reference's.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/image.hpp"

namespace vkbtf::test {

inline std::vector<double> luminance(const Image& im) {
  std::vector<double> y(im.texels());
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = 0.2126 * im.rgb[3 * i] + 0.7152 * im.rgb[3 * i + 1] + 0.0722 * im.rgb[3 * i + 2];
  return y;
}

inline bool bit_identical(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

inline double mean_abs_difference(const Image& a, const Image& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) s += std::fabs(double(a.rgb[i]) - b.rgb[i]);
  return s / double(a.rgb.size());
}

// How far one backend's images are from the CPU reference's. Both backends run the same kernel
// source (generator_kernels.h), so they differ only by float rounding in exp/sqrt/normalize and
// contractions the GPU compiler may do (~1e-7 relative on lavapipe). A march can still flip
// between two surfaces at a silhouette on some driver: such values (outliers, beyond 1e-4
// relative) may differ by more, but at most 1 in 2000 of them. within_tolerance() is that rule.
struct BackendDifference {
  double max_rel = 0, sum_abs = 0;  // max_rel: over the values that are not outliers
  std::size_t values = 0, outliers = 0;

  void add(const Image& backend, const Image& cpu) {
    for (std::size_t i = 0; i < cpu.rgb.size(); ++i) {
      const double d = std::fabs(double(backend.rgb[i]) - cpu.rgb[i]);
      const double rel = d / std::max(1.0, std::fabs(double(cpu.rgb[i])));
      sum_abs += d, ++values;
      if (rel > 1e-4) ++outliers;
      else max_rel = std::max(max_rel, rel);
    }
  }
  [[nodiscard]] double mean_abs() const { return values > 0 ? sum_abs / double(values) : 0.0; }
  [[nodiscard]] std::string describe() const {
    std::ostringstream s;
    s << "max relative " << max_rel << ", mean absolute " << mean_abs() << ", " << outliers << " outliers of "
      << values;
    return s.str();
  }
  [[nodiscard]] bool within_tolerance() const {
    return values > 0 && max_rel <= 1e-4 && mean_abs() <= 1e-6 && outliers * 2000 <= values;
  }
};

// Normalised cross-correlation of a w×h field with itself shifted by (dx, dy), over the overlap.
inline double shifted_correlation(const std::vector<double>& f, int w, int h, int dx, int dy) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int n = 0;
  for (int y = std::max(0, -dy); y < std::min(h, h - dy); ++y)
    for (int x = std::max(0, -dx); x < std::min(w, w - dx); ++x) {
      const double a = f[std::size_t(y) * w + x], b = f[std::size_t(y + dy) * w + x + dx];
      sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b, ++n;
    }
  const double cov = sab / n - (sa / n) * (sb / n);
  const double va = saa / n - (sa / n) * (sa / n), vb = sbb / n - (sb / n) * (sb / n);
  return cov / std::sqrt(va * vb);
}

// The largest self-correlation over every shift with max(|dx|, |dy|) in [min_shift, max_shift].
inline double max_shifted_correlation(const std::vector<double>& f, int w, int h, int min_shift, int max_shift) {
  double best = -1;
  for (int dy = -max_shift; dy <= max_shift; ++dy)
    for (int dx = 0; dx <= max_shift; ++dx) {
      if (std::max(std::abs(dx), std::abs(dy)) < min_shift) continue;
      best = std::max(best, shifted_correlation(f, w, h, dx, dy));
    }
  return best;
}

}  // namespace vkbtf::test
