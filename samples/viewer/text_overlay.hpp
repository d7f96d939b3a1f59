// A tiny on-screen text overlay: a built-in 3 x 5 pixel font for digits, a few letters and signs,
// rasterised on the CPU into grey 8-bit RGBA texels (so the byte order of the swapchain format
// does not matter), to be copied onto the presented image.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace vkbtf::viewer {

struct TextBitmap {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width · height · 4, row 0 at the top
};

// White text on a dark box, each font pixel drawn as scale × scale pixels; characters without a
// glyph are drawn as a blank.
[[nodiscard]] TextBitmap rasterize_text(const std::string& text, std::uint32_t scale);

}  // namespace vkbtf::viewer
