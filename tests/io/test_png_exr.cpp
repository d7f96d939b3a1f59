// PNG and OpenEXR reading/writing: round trips, gAMA 1.0, XYZ channels, corrupt and absurd files.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <png.h>
#include <zlib.h>

#include "error_text.hpp"
#include "io/image_io.hpp"
#include "io/srgb.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::error_text;

static Image random_image(int w, int h, unsigned seed, float hi = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, hi);
  Image img(w, h);
  for (auto& v : img.rgb) v = u(rng);
  return img;
}

TEST_CASE("png: 8-bit write/read is within half an 8-bit sRGB step, exactly the quantised value", "[io]") {
  test::ScratchDir dir("png8");
  const Image src = random_image(7, 5, 1, 1.2f);
  write_png(dir / "a.png", src, 8, 1);
  const Image got = read_image_file(dir / "a.png");
  REQUIRE(got.width == 7);
  REQUIRE(got.height == 5);
  for (std::size_t i = 0; i < src.rgb.size(); ++i) {
    CHECK(got.rgb[i] == srgb8_to_linear(linear_to_srgb8(src.rgb[i])));
    CHECK(std::fabs(linear_to_srgb(got.rgb[i]) - linear_to_srgb(src.rgb[i])) <= 0.5f / 255 + 1e-6f);
  }
}

TEST_CASE("png: 16-bit write/read is within half a 16-bit sRGB step, rows keep their order", "[io]") {
  test::ScratchDir dir("png16");
  Image src = random_image(4, 9, 2);
  src.at(0, 0)[0] = 1.0f;  // top-left marker
  src.at(3, 8)[2] = 0.0f;  // bottom-right marker
  write_png(dir / "a.png", src, 16, 6);
  const Image got = read_image_file(dir / "a.png");
  REQUIRE(got.width == 4);
  REQUIRE(got.height == 9);
  CHECK(got.at(0, 0)[0] == Approx(1.0f).epsilon(1e-6));
  CHECK(got.at(3, 8)[2] == 0.0f);
  for (std::size_t i = 0; i < src.rgb.size(); ++i)
    CHECK(std::fabs(linear_to_srgb(got.rgb[i]) - linear_to_srgb(src.rgb[i])) <= 0.5f / 65535 + 1e-6f);
}

// A grey 8-bit PNG written directly with libpng, optionally with a gAMA chunk.
static void write_grey_png(const fs::path& p, const std::vector<std::uint8_t>& values, int w, int h, double gamma) {
  FILE* f = std::fopen(p.c_str(), "wb");
  REQUIRE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8, PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (gamma > 0) png_set_gAMA(png, info, gamma);
  png_write_info(png, info);
  for (int y = 0; y < h; ++y) png_write_row(png, values.data() + static_cast<std::size_t>(y) * w);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

TEST_CASE("png: grey is expanded, gAMA 1.0 means linear samples, otherwise sRGB-decoded", "[io]") {
  test::ScratchDir dir("pnggama");
  const std::vector<std::uint8_t> v{0, 51, 128, 255, 200, 10};
  write_grey_png(dir / "lin.png", v, 3, 2, 1.0);
  write_grey_png(dir / "srgb.png", v, 3, 2, 0.0);
  const Image lin = read_image_file(dir / "lin.png");
  const Image srgb = read_image_file(dir / "srgb.png");
  for (int i = 0; i < 6; ++i)
    for (int c = 0; c < 3; ++c) {
      CHECK(lin.rgb[3 * i + c] == v[i] / 255.0f);
      CHECK(srgb.rgb[3 * i + c] == srgb8_to_linear(v[i]));
    }
}

TEST_CASE("png: truncated, corrupt and absurd files are clear errors naming the file", "[io]") {
  test::ScratchDir dir("pngbad");
  write_png(dir / "good.png", random_image(16, 16, 3), 8, 1);
  const auto bytes = test::read_bytes(dir / "good.png");
  for (std::size_t cut : {std::size_t{10}, std::size_t{40}, bytes.size() / 2, bytes.size() - 5}) {
    const fs::path p = dir / ("cut" + std::to_string(cut) + ".png");
    test::write_bytes(p, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)});
    const std::string e = error_text([&] { (void)read_image_file(p); });
    CHECK(e.find(p.string() + ": corrupt PNG") == 0);
  }
  auto flipped = bytes;
  flipped[bytes.size() / 2] ^= 0xff;  // breaks the IDAT CRC
  test::write_bytes(dir / "flip.png", flipped);
  CHECK(error_text([&] {
          (void)read_image_file(dir / "flip.png");
        }).find((dir / "flip.png").string() + ": corrupt PNG") == 0);

  // A valid IHDR claiming 100000 x 100000: refused before any pixel buffer exists.
  std::vector<std::uint8_t> huge(bytes.begin(), bytes.begin() + 8);
  auto chunk = [&huge](std::vector<std::uint8_t> type_and_data) {
    const auto n = static_cast<std::uint32_t>(type_and_data.size() - 4);
    for (int s = 24; s >= 0; s -= 8) huge.push_back(static_cast<std::uint8_t>(n >> s));
    huge.insert(huge.end(), type_and_data.begin(), type_and_data.end());
    const uLong crc = crc32(0, type_and_data.data(), static_cast<uInt>(type_and_data.size()));
    for (int s = 24; s >= 0; s -= 8) huge.push_back(static_cast<std::uint8_t>(crc >> s));
  };
  const std::vector<std::uint8_t> signature = huge;
  chunk({'I', 'H', 'D', 'R', 0, 1, 0x86, 0xa0, 0, 1, 0x86, 0xa0, 8, 2, 0, 0, 0});
  chunk({'I', 'D', 'A', 'T', 0x78, 0x01});
  chunk({'I', 'E', 'N', 'D'});
  test::write_bytes(dir / "huge.png", huge);
  CHECK(error_text([&] { (void)read_image_file(dir / "huge.png"); }) ==
        (dir / "huge.png").string() + ": image size 100000x100000 is absurd (more than 65536 per side)");
  // 16000 x 16000 is a legal size, but 78 bytes cannot hold it: refused before allocating 768 MB.
  huge = signature;
  chunk({'I', 'H', 'D', 'R', 0, 0, 0x3e, 0x80, 0, 0, 0x3e, 0x80, 8, 2, 0, 0, 0});
  chunk({'I', 'D', 'A', 'T', 0x78, 0x01});
  chunk({'I', 'E', 'N', 'D'});
  test::write_bytes(dir / "big.png", huge);
  CHECK(error_text([&] { (void)read_image_file(dir / "big.png"); }) ==
        (dir / "big.png").string() + ": truncated or corrupt (a PNG of " + std::to_string(huge.size()) +
            " bytes cannot hold 16000x16000 texels)");

  CHECK(error_text([&] { (void)read_image_file(dir / "none.png"); }) == (dir / "none.png").string() + ": no such file");
  test::write_bytes(dir / "junk.png", {'h', 'e', 'l', 'l', 'o'});
  CHECK(error_text([&] { (void)read_image_file(dir / "junk.png"); }).find("unknown image format") != std::string::npos);
  CHECK(error_text([&] {
          write_png(dir / "no" / "dir.png", random_image(2, 2, 1), 8, 1);
        }).find((dir / "no" / "dir.png").string() + ": cannot create") == 0);
}

TEST_CASE("exr: float write/read is bit-exact, half within half precision, HDR values kept", "[io]") {
  test::ScratchDir dir("exr");
  const Image src = random_image(5, 3, 4, 40.0f);
  write_exr(dir / "f.exr", src);
  write_exr(dir / "h.exr", src, true);
  const Image f = read_image_file(dir / "f.exr");
  const Image h = read_image_file(dir / "h.exr");
  REQUIRE(f.width == 5);
  REQUIRE(f.height == 3);
  CHECK(std::memcmp(f.rgb.data(), src.rgb.data(), src.rgb.size() * sizeof(float)) == 0);
  for (std::size_t i = 0; i < src.rgb.size(); ++i) CHECK(h.rgb[i] == Approx(src.rgb[i]).epsilon(1.0 / 1024));
}

static void write_exr_channels(const fs::path& p, const char* const names[3], std::vector<float> interleaved, int w,
                               int h) {
  Imf::Header header(w, h);
  for (int c = 0; c < 3; ++c) header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer fb;
  char* base = reinterpret_cast<char*>(interleaved.data());
  for (int c = 0; c < 3; ++c)
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + 4 * c, 12, 12 * static_cast<std::size_t>(w)));
  Imf::OutputFile file(p.c_str(), header);
  file.setFrameBuffer(fb);
  file.writePixels(h);
}

TEST_CASE("exr: X,Y,Z channels are CIE XYZ D65: the D65 white becomes linear sRGB (1,1,1)", "[io]") {
  test::ScratchDir dir("exrxyz");
  const char* const xyz[3] = {"X", "Y", "Z"};
  // D65 white, then pure sRGB red's XYZ (0.4124564, 0.2126729, 0.0193339).
  write_exr_channels(dir / "xyz.exr", xyz, {0.95047f, 1.0f, 1.08883f, 0.4124564f, 0.2126729f, 0.0193339f}, 2, 1);
  const Image img = read_image_file(dir / "xyz.exr");
  for (int c = 0; c < 3; ++c) CHECK(img.at(0, 0)[c] == Approx(1.0).margin(2e-4));
  CHECK(img.at(1, 0)[0] == Approx(1.0).margin(2e-4));
  CHECK(img.at(1, 0)[1] == Approx(0.0).margin(2e-4));
  CHECK(img.at(1, 0)[2] == Approx(0.0).margin(2e-4));
}

TEST_CASE("exr: NaN or Inf pixels, truncation and missing channels are clear errors", "[io]") {
  test::ScratchDir dir("exrbad");
  Image src = random_image(4, 3, 5);
  src.at(2, 1)[1] = std::nanf("");
  write_exr(dir / "nan.exr", src);
  CHECK(error_text([&] { (void)read_image_file(dir / "nan.exr"); }) ==
        (dir / "nan.exr").string() + ": contains NaN/Inf at (2,1)");
  src.at(2, 1)[1] = 0.5f;
  src.at(3, 2)[0] = INFINITY;
  write_exr(dir / "inf.exr", src);
  CHECK(error_text([&] { (void)read_image_file(dir / "inf.exr"); }) ==
        (dir / "inf.exr").string() + ": contains NaN/Inf at (3,2)");

  write_exr(dir / "good.exr", random_image(32, 32, 6));
  const auto bytes = test::read_bytes(dir / "good.exr");
  for (std::size_t cut : {std::size_t{6}, std::size_t{100}, bytes.size() / 2, bytes.size() - 3}) {
    const fs::path p = dir / ("cut" + std::to_string(cut) + ".exr");
    test::write_bytes(p, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)});
    const std::string e = error_text([&] { (void)read_image_file(p); });
    CHECK(e.find(p.string() + ": ") == 0);
    CHECK(!e.empty());
  }
  const char* const abc[3] = {"A", "B2", "C"};
  write_exr_channels(dir / "abc.exr", abc, {1, 2, 3}, 1, 1);
  CHECK(error_text([&] { (void)read_image_file(dir / "abc.exr"); }).find("has no R,G,B") != std::string::npos);
}
