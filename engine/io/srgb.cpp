// sRGB transfer: exact curve, an 8-bit decode table, and an 8-bit encode by table lookup checked
// against the exact midpoints between codes.
#include "io/srgb.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace vkbtf {

float srgb_to_linear(float encoded) {
  const double e = encoded;
  const double l = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
  return static_cast<float>(l);
}

double srgb_power_law(double linear) { return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055; }

double linear_to_srgb_exact(double linear) {
  const double l = std::clamp(linear, 0.0, 1.0);
  return l <= kSrgbLinearToeEnd ? l * 12.92 : srgb_power_law(l);
}

namespace {

constexpr int kEncodeBins = 1 << 16;

struct Srgb8Tables {
  std::array<float, 256> decode{};
  // midpoint[i]: the linear value halfway (in encoded space) between codes i and i + 1.
  std::array<float, 255> midpoint{};
  // start_code[b]: the code of the linear value b / kEncodeBins. Bins are narrower than the
  // narrowest code step (1 / (255 · 12.92) near 0), so a bin holds at most one midpoint.
  std::vector<std::uint8_t> start_code;
  Srgb8Tables() : start_code(kEncodeBins + 1) {
    for (int i = 0; i < 256; ++i) decode[i] = srgb_to_linear(static_cast<float>(i / 255.0));
    for (int i = 0; i < 255; ++i) midpoint[i] = srgb_to_linear(static_cast<float>((i + 0.5) / 255.0));
    for (int b = 0; b <= kEncodeBins; ++b) {
      const float l = static_cast<float>(static_cast<double>(b) / kEncodeBins);
      start_code[static_cast<std::size_t>(b)] =
          static_cast<std::uint8_t>(std::upper_bound(midpoint.begin(), midpoint.end(), l) - midpoint.begin());
    }
  }
};
const Srgb8Tables& tables() {
  static const Srgb8Tables t;
  return t;
}
}  // namespace

float linear_to_srgb(float linear) { return static_cast<float>(linear_to_srgb_exact(linear)); }

float srgb8_to_linear(std::uint8_t code) { return tables().decode[code]; }

std::uint8_t linear_to_srgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also NaN
  if (linear >= 1.0f) return 255;
  const auto& t = tables();
  int code = t.start_code[static_cast<std::size_t>(linear * kEncodeBins)];
  // Values at a midpoint round up, as upper_bound over the midpoints would.
  while (code < 255 && linear >= t.midpoint[static_cast<std::size_t>(code)]) ++code;
  return static_cast<std::uint8_t>(code);
}

float srgb16_to_linear(std::uint16_t code) {
  static const std::vector<float> table = [] {
    std::vector<float> t(65536);
    for (int i = 0; i < 65536; ++i) t[static_cast<std::size_t>(i)] = srgb_to_linear(static_cast<float>(i / 65535.0));
    return t;
  }();
  return table[code];
}

std::uint16_t linear_to_srgb16(float linear) {
  if (!(linear > 0.0f)) return 0;
  return static_cast<std::uint16_t>(std::lround(linear_to_srgb_exact(linear) * 65535.0));
}

}  // namespace vkbtf
