// Image: a linear-radiance RGB image in 32-bit float, row 0 at the top, channels interleaved, with
// an optional alpha (coverage) channel.
#pragma once
#include <cstddef>
#include <vector>

namespace vkbtf {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;    // width * height * 3, row-major from the top row
  std::vector<float> alpha;  // empty (opaque), or width * height coverage values in [0, 1]; rgb is not premultiplied

  Image() = default;
  Image(int w, int h, float fill = 0.0f) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, fill) {}

  [[nodiscard]] std::size_t texels() const { return static_cast<std::size_t>(width) * height; }
  [[nodiscard]] float* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  [[nodiscard]] const float* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

}  // namespace vkbtf
