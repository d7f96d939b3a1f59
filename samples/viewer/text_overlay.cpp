// The overlay's 3 x 5 font (rows top to bottom, 3 bits each, bit 2 = left column) and rasteriser.
#include "text_overlay.hpp"

#include <array>

namespace vkbtf::viewer {

namespace {

struct Glyph {
  char c;
  std::array<std::uint8_t, 5> rows;
};

constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 3, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 2, 2}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {':', {0, 2, 0, 2, 0}},
    {'/', {1, 1, 2, 4, 4}}, {'+', {0, 2, 7, 2, 0}}, {'-', {0, 0, 7, 0, 0}}, {'m', {0, 0, 7, 7, 5}},
    {'s', {0, 3, 6, 1, 6}}, {'f', {3, 4, 6, 4, 4}}, {'p', {0, 7, 5, 7, 4}}, {'E', {7, 4, 6, 4, 7}},
    {'M', {5, 7, 7, 5, 5}}, {'N', {5, 7, 7, 7, 5}}, {'x', {0, 5, 2, 2, 5}}, {'L', {4, 4, 4, 4, 7}},
};

const Glyph* find_glyph(char c) {
  for (const Glyph& g : kFont)
    if (g.c == c) return &g;
  return nullptr;
}

}  // namespace

TextBitmap rasterize_text(const std::string& text, std::uint32_t scale) {
  constexpr std::uint32_t kAdvance = 4, kRows = 5, kMargin = 1;
  TextBitmap b;
  const auto chars = static_cast<std::uint32_t>(text.size());
  b.width = (chars * kAdvance + 2 * kMargin) * scale;
  b.height = (kRows + 2 * kMargin) * scale;
  b.rgba.assign(std::size_t(b.width) * b.height * 4, 0);
  for (std::size_t i = 0; i < b.rgba.size(); i += 4) {
    b.rgba[i] = b.rgba[i + 1] = b.rgba[i + 2] = 24;
    b.rgba[i + 3] = 255;
  }
  for (std::uint32_t i = 0; i < chars; ++i) {
    const Glyph* g = find_glyph(text[i]);
    if (g == nullptr) continue;
    for (std::uint32_t row = 0; row < kRows; ++row)
      for (std::uint32_t col = 0; col < 3; ++col) {
        if (((g->rows[row] >> (2 - col)) & 1u) == 0) continue;
        const std::uint32_t x0 = (kMargin + i * kAdvance + col) * scale, y0 = (kMargin + row) * scale;
        for (std::uint32_t y = y0; y < y0 + scale; ++y)
          for (std::uint32_t x = x0; x < x0 + scale; ++x) {
            std::uint8_t* p = &b.rgba[(std::size_t(y) * b.width + x) * 4];
            p[0] = p[1] = p[2] = 255;
          }
      }
  }
  return b;
}

}  // namespace vkbtf::viewer
