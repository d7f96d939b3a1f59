// The layers' float → half conversion: bit for bit Imath's, on every half value and on values
// that are not representable (rounded), out of range, Inf and NaN.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "compress/layer_parts.hpp"

using namespace vkbtf;

namespace {
std::uint32_t float_bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

void check_same_as_imath(const std::vector<float>& values) {
  std::vector<Imath::half> fast(values.size());
  floats_to_half(values, fast.data());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Imath::half want(values[i]);
    if (fast[i].bits() != want.bits()) {
      INFO("value " << values[i] << " (bits 0x" << std::hex << float_bits(values[i]) << "): 0x" << fast[i].bits()
                    << " against Imath's 0x" << want.bits());
      FAIL("floats_to_half differs from Imath::half");
    }
  }
}
}  // namespace

TEST_CASE("layer parts: floats_to_half equals Imath::half bit for bit", "[compress]") {
  SECTION("every half value, subnormals, zeros, Inf and NaN included") {
    std::vector<float> values;
    for (std::uint32_t h = 0; h < 0x10000u; ++h) {
      Imath::half x;
      x.setBits(static_cast<unsigned short>(h));
      if (!x.isNan()) values.push_back(static_cast<float>(x));  // NaN payloads: below
    }
    REQUIRE(values.size() == 0x10000u - 2 * 1023);
    check_same_as_imath(values);
  }
  SECTION("values that half cannot hold: rounded, overflowing, underflowing, NaN") {
    std::vector<float> values = {1.0f + 1e-7f,
                                 65504.0f * 1.0001f,
                                 70000.0f,
                                 -1e9f,
                                 3e-8f,
                                 1e-8f,
                                 -5.96046e-8f * 1.5f,
                                 std::numeric_limits<float>::denorm_min(),
                                 std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(),
                                 std::numeric_limits<float>::quiet_NaN()};
    std::mt19937 random(7);
    std::uniform_int_distribution<std::uint32_t> bits;
    for (int i = 0; i < 200000; ++i) {
      const std::uint32_t b = bits(random);
      float v;
      std::memcpy(&v, &b, sizeof v);
      if (!std::isnan(v)) values.push_back(v);
    }
    check_same_as_imath(values);
    std::vector<Imath::half> nan(1);
    floats_to_half(std::vector<float>{std::numeric_limits<float>::quiet_NaN()}, nan.data());
    CHECK(nan[0].isNan());
  }
}
