// JPEG through stb_image: sRGB-decoded; a flat-colour JPEG decodes to that colour within a code.
#include <catch2/catch.hpp>

#include <cmath>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wshadow"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include "error_text.hpp"
#include "io/image_io.hpp"
#include "io/srgb.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;

TEST_CASE("jpeg: flat colour decodes (sRGB) within one code, truncation is an error", "[io]") {
  test::ScratchDir dir("jpeg");
  const int w = 16, h = 8;
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < px.size(); i += 3) px[i] = 200, px[i + 1] = 100, px[i + 2] = 30;
  const fs::path p = dir / "a.jpg";
  REQUIRE(stbi_write_jpg(p.c_str(), w, h, 3, px.data(), 100) != 0);
  const Image img = read_image_file(p);
  REQUIRE(img.width == w);
  REQUIRE(img.height == h);
  const int expect[3] = {200, 100, 30};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) CHECK(std::abs(linear_to_srgb8(img.at(x, y)[c]) - expect[c]) <= 1);
  const auto bytes = test::read_bytes(p);
  test::write_bytes(dir / "cut.jpg", {bytes.begin(), bytes.begin() + 30});
  CHECK(test::error_text([&] {
          (void)read_image_file(dir / "cut.jpg");
        }).find((dir / "cut.jpg").string() + ": corrupt JPEG") == 0);
}
