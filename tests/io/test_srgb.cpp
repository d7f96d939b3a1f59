// sRGB transfer: the piecewise curve's defining points, and 8/16-bit codes surviving a round trip.
#include <catch2/catch.hpp>

#include <cmath>

#include "io/srgb.hpp"

using namespace vkbtf;

TEST_CASE("srgb: piecewise curve at its defining points", "[io]") {
  CHECK(srgb_to_linear(0.0f) == 0.0f);
  CHECK(srgb_to_linear(1.0f) == Approx(1.0f).epsilon(1e-7));
  CHECK(srgb_to_linear(0.04f) == Approx(0.04 / 12.92).epsilon(1e-6));  // linear toe
  CHECK(srgb_to_linear(0.5f) == Approx(std::pow((0.5 + 0.055) / 1.055, 2.4)).epsilon(1e-6));
  CHECK(linear_to_srgb(0.002f) == Approx(0.002 * 12.92).epsilon(1e-6));
  CHECK(linear_to_srgb(0.2140411f) == Approx(0.5f).epsilon(1e-5));
  CHECK(linear_to_srgb(-1.0f) == 0.0f);
  CHECK(linear_to_srgb(7.0f) == Approx(1.0f));
}

TEST_CASE("srgb: the double-precision encoder is the curve, and the float one is it rounded", "[io]") {
  CHECK(linear_to_srgb_exact(0.002) == 0.002 * 12.92);                            // toe
  CHECK(linear_to_srgb_exact(0.5) == Approx(0.7353569830524495).epsilon(1e-15));  // power law
  CHECK(linear_to_srgb_exact(-0.25) == 0.0);
  CHECK(linear_to_srgb_exact(3.0) == Approx(1.0).epsilon(1e-15));
  CHECK(linear_to_srgb_exact(kSrgbLinearToeEnd) == kSrgbLinearToeEnd * 12.92);
  CHECK(linear_to_srgb_exact(0.01) == srgb_power_law(0.01));
  // The two pieces meet at the toe's end (to the curve's published precision).
  CHECK(std::abs(srgb_power_law(kSrgbLinearToeEnd) - 12.92 * kSrgbLinearToeEnd) < 1e-7);
  for (const float l : {0.0f, 0.001f, 0.0031308f, 0.004f, 0.1f, 0.2140411f, 0.73f, 1.0f})
    CHECK(linear_to_srgb(l) == static_cast<float>(linear_to_srgb_exact(l)));
}

TEST_CASE("srgb: every 8-bit code decodes and re-encodes to itself, and encode rounds to nearest", "[io]") {
  for (int c = 0; c < 256; ++c) {
    const float l = srgb8_to_linear(static_cast<std::uint8_t>(c));
    CHECK(l == srgb_to_linear(static_cast<float>(c / 255.0)));
    CHECK(linear_to_srgb8(l) == c);
  }
  // Nearest code in encoded space, checked against the exact curve on a dense sweep.
  for (int i = 0; i <= 2000; ++i) {
    const float l = static_cast<float>(i / 2000.0);
    const int expect = static_cast<int>(std::lround(linear_to_srgb(l) * 255.0));
    const int got = linear_to_srgb8(l);
    CHECK(std::abs(got - expect) <= 1);
    CHECK(std::fabs(got / 255.0 - linear_to_srgb(l)) <= 0.5 / 255.0 + 1e-6);
  }
  // Exactly at each midpoint between codes the encode rounds up; just below it, down.
  for (int c = 0; c < 255; ++c) {
    const float mid = srgb_to_linear(static_cast<float>((c + 0.5) / 255.0));
    CHECK(linear_to_srgb8(mid) == c + 1);
    CHECK(linear_to_srgb8(std::nextafter(mid, 0.0f)) == c);
  }
  CHECK(linear_to_srgb8(std::nanf("")) == 0);
  CHECK(linear_to_srgb8(2.0f) == 255);
  for (int c = 0; c < 65536; c += 257) CHECK(linear_to_srgb16(srgb16_to_linear(static_cast<std::uint16_t>(c))) == c);
}
