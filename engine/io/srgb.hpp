// sRGB transfer functions: the exact piecewise IEC 61966-2-1 curve, and fast 8-bit encode/decode tables.
#pragma once
#include <cstdint>

namespace vkbtf {

// Encoded sRGB value in [0, 1] -> linear; the piecewise curve (linear toe below 0.04045).
[[nodiscard]] float srgb_to_linear(float encoded);
// Linear -> encoded sRGB; inputs outside [0, 1] are clamped first.
[[nodiscard]] float linear_to_srgb(float linear);
// The same curve in double precision (linear_to_srgb is this rounded to float): the engine's one
// sRGB encoder, which the 8/16-bit encodes and the compression report's PSNR share.
[[nodiscard]] double linear_to_srgb_exact(double linear);
// Linear values up to this encode on the curve's linear toe (12.92 · x), above it on the power law.
inline constexpr double kSrgbLinearToeEnd = 0.0031308;
// The power-law piece alone, 1.055 · x^(1/2.4) − 0.055, at any x ≥ 0: what linear_to_srgb_exact
// evaluates above kSrgbLinearToeEnd, for tables whose segments must not straddle the toe's end.
[[nodiscard]] double srgb_power_law(double linear);
// 8-bit code -> linear, from a 256-entry table (exactly srgb_to_linear(code / 255)).
[[nodiscard]] float srgb8_to_linear(std::uint8_t code);
// 16-bit code -> linear, from a 65536-entry table built on first use (srgb_to_linear(code / 65535)).
[[nodiscard]] float srgb16_to_linear(std::uint16_t code);
// Linear -> nearest 8-bit sRGB code (the code whose encoded value is closest), via a lookup; NaN -> 0.
[[nodiscard]] std::uint8_t linear_to_srgb8(float linear);
// Linear -> nearest 16-bit sRGB code (exact curve, rounded); NaN -> 0.
[[nodiscard]] std::uint16_t linear_to_srgb16(float linear);

}  // namespace vkbtf
