// Radiance HDR: hand-built flat, run-length and transposed (`+X W -Y H`) files on non-square images,
// the writer's round trip, and corrupt headers/scanlines.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "error_text.hpp"
#include "io/image_io.hpp"
#include "io/rgbe.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::error_text;

namespace {

// Header + resolution line, then raw bytes.
std::vector<std::uint8_t> hdr_bytes(const std::string& res, const std::vector<std::uint8_t>& data) {
  const std::string head = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + res + "\n";
  std::vector<std::uint8_t> b(head.begin(), head.end());
  b.insert(b.end(), data.begin(), data.end());
  return b;
}

// A pixel whose red mantissa is `m` at exponent 136: it decodes to exactly m + 0.5 (Radiance's
// convention centres each mantissa step); green = 2m, blue = 0.
void push_pixel(std::vector<std::uint8_t>& d, int m) {
  d.insert(d.end(), {static_cast<std::uint8_t>(m), static_cast<std::uint8_t>(2 * m), 0, 136});
}

}  // namespace

TEST_CASE("rgbe: standard `-Y H +X W` flat file is row-major from the top", "[io]") {
  test::ScratchDir dir("hdrflat");
  std::vector<std::uint8_t> d;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) push_pixel(d, 10 * x + y + 1);
  test::write_bytes(dir / "a.hdr", hdr_bytes("-Y 2 +X 3", d));
  const Image img = read_image_file(dir / "a.hdr");
  REQUIRE(img.width == 3);
  REQUIRE(img.height == 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      CHECK(img.at(x, y)[0] == 10 * x + y + 1.5f);
      CHECK(img.at(x, y)[1] == 2 * (10 * x + y + 1) + 0.5f);
      CHECK(img.at(x, y)[2] == 0.5f);
    }
}

TEST_CASE("rgbe: `+X W -Y H` is column-major (Radiance: first axis slow), on a 3x2 image", "[io]") {
  test::ScratchDir dir("hdrtransposed");
  std::vector<std::uint8_t> d;
  // Three scanlines (columns x = 0, 1, 2 from the left), each two pixels from the top down.
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 2; ++y) push_pixel(d, 10 * x + y + 1);
  test::write_bytes(dir / "t.hdr", hdr_bytes("+X 3 -Y 2", d));
  const Image img = read_image_file(dir / "t.hdr");
  REQUIRE(img.width == 3);
  REQUIRE(img.height == 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) CHECK(img.at(x, y)[0] == 10 * x + y + 1.5f);
  // `+Y` scans from the bottom: the first scanline is the bottom row.
  std::vector<std::uint8_t> up;
  for (int s = 0; s < 2; ++s)
    for (int x = 0; x < 3; ++x) push_pixel(up, 10 * x + s + 1);
  test::write_bytes(dir / "up.hdr", hdr_bytes("+Y 2 +X 3", up));
  const Image u = read_image_file(dir / "up.hdr");
  for (int x = 0; x < 3; ++x) {
    CHECK(u.at(x, 1)[0] == 10 * x + 1.5f);
    CHECK(u.at(x, 0)[0] == 10 * x + 2.5f);
  }
}

TEST_CASE("rgbe: new-style run-length scanlines (runs and literals per channel)", "[io]") {
  test::ScratchDir dir("hdrrle");
  // One 9-wide scanline, then a second; each channel as runs/literals written by hand.
  std::vector<std::uint8_t> d;
  for (int row = 0; row < 2; ++row) {
    d.insert(d.end(), {2, 2, 0, 9});
    // red: run of 4 x (5+row), literal 5 values 1..5
    d.insert(d.end(), {128 + 4, static_cast<std::uint8_t>(5 + row), 5, 1, 2, 3, 4, 5});
    // green: literal 9 values 9..1
    d.insert(d.end(), {9, 9, 8, 7, 6, 5, 4, 3, 2, 1});
    // blue: run of 9 zeros
    d.insert(d.end(), {128 + 9, 0});
    // exponent: run of 9 x 136
    d.insert(d.end(), {128 + 9, 136});
  }
  test::write_bytes(dir / "r.hdr", hdr_bytes("-Y 2 +X 9", d));
  const Image img = read_image_file(dir / "r.hdr");
  REQUIRE(img.width == 9);
  REQUIRE(img.height == 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 9; ++x) {
      const int red = x < 4 ? 5 + y : x - 3;
      CHECK(img.at(x, y)[0] == red + 0.5f);
      CHECK(img.at(x, y)[1] == 9 - x + 0.5f);
      CHECK(img.at(x, y)[2] == 0.5f);
    }
  // A run that overflows the scanline is corrupt.
  auto bad = d;
  bad[4] = 128 + 12;
  test::write_bytes(dir / "bad.hdr", hdr_bytes("-Y 2 +X 9", bad));
  CHECK(error_text([&] {
          (void)read_image_file(dir / "bad.hdr");
        }).find((dir / "bad.hdr").string() + ": corrupt run-length") == 0);
}

TEST_CASE("rgbe: writer round trip within RGBE precision, run-length and flat widths", "[io]") {
  test::ScratchDir dir("hdrwrite");
  for (int w : {5, 40}) {
    Image src(w, 3);
    for (std::size_t i = 0; i < src.rgb.size(); ++i)
      src.rgb[i] = (i % 7 == 0) ? 2.0f : 0.001f * static_cast<float>(i * i + 1);
    const fs::path p = dir / ("w" + std::to_string(w) + ".hdr");
    write_rgbe(p, src);
    const Image got = read_image_file(p);
    REQUIRE(got.width == w);
    REQUIRE(got.height == 3);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < w; ++x) {
        const float* s = src.at(x, y);
        const float m = std::max({s[0], s[1], s[2]});
        for (int c = 0; c < 3; ++c) CHECK(std::fabs(got.at(x, y)[c] - s[c]) <= m / 256.0f + 1e-12f);
      }
  }
}

TEST_CASE("rgbe: bad header, resolution line, absurd size, truncation, infinite values", "[io]") {
  test::ScratchDir dir("hdrbad");
  auto expect_error = [&](const std::string& name, const std::vector<std::uint8_t>& b, const std::string& what) {
    const fs::path p = dir / name;
    test::write_bytes(p, b);
    const std::string e = error_text([&] { (void)read_image_file(p); });
    INFO(e);
    CHECK(e.find(p.string() + ": " + what) == 0);
  };
  std::vector<std::uint8_t> d;
  for (int i = 0; i < 6; ++i) push_pixel(d, i);
  expect_error("res.hdr", hdr_bytes("-Y 2 -Y 3", d), "bad resolution line");
  expect_error("res2.hdr", hdr_bytes("Y 2 X 3", d), "bad resolution line");
  expect_error("huge.hdr", hdr_bytes("-Y 100000 +X 3", d), "image size 3x100000 is absurd");
  expect_error("many.hdr", hdr_bytes("-Y 40000 +X 40000", d),
               "image size 40000x40000 is absurd (more than 2^28 texels)");
  expect_error("big.hdr", hdr_bytes("-Y 16000 +X 16000", d),
               "truncated (24 bytes of pixels cannot hold 16000x16000 texels)");
  expect_error("short.hdr", hdr_bytes("-Y 2 +X 3", {d.begin(), d.end() - 5}), "truncated");
  const std::string head = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n";
  expect_error("nohead.hdr", {head.begin(), head.end()}, "truncated");
  const std::string xyz = "#?RADIANCE\nFORMAT=32-bit_rle_foo\n\n-Y 1 +X 1\n";
  expect_error("fmt.hdr", {xyz.begin(), xyz.end()}, "unsupported Radiance format");
  const std::string exp = "#?RADIANCE\nEXPOSURE=1e-300\n\n-Y 1 +X 1\n";
  std::vector<std::uint8_t> big(exp.begin(), exp.end());
  big.insert(big.end(), {255, 255, 255, 255});
  expect_error("inf.hdr", big, "contains NaN/Inf at (0,0)");
}
