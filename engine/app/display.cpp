// Tone mapping, background compositing and image output by extension.
#include "app/display.hpp"

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "app/arguments.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "io/image_io.hpp"

namespace vkbtf::app {

Image display_image(const Image& linear, double exposure, const std::string& tone_map) {
  Image out = linear;
  const float scale = static_cast<float>(std::exp2(exposure));
  for (float& v : out.rgb) {
    v *= scale;
    if (tone_map == "reinhard") v = v / (1.0f + v);
  }
  return out;
}

void composite_background(Image& shown, const std::string& background) {
  if (shown.alpha.empty() || background == "transparent") return;
  glm::vec3 bg(0.18f);
  if (background == "black") bg = glm::vec3(0.0f);
  else if (background == "white") bg = glm::vec3(1.0f);
  else if (background != "grey") {
    const std::vector<double> v = numbers_of(background);
    bg = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
  }
  for (std::size_t t = 0; t < shown.texels(); ++t) {
    const float a = std::clamp(shown.alpha[t], 0.0f, 1.0f);
    for (int ch = 0; ch < 3; ++ch) shown.rgb[t * 3 + ch] = std::min(shown.rgb[t * 3 + ch], 1.0f) * a + bg[ch] * (1 - a);
  }
  shown.alpha.clear();
}

void write_image_by_extension(const std::filesystem::path& out, const Image& image) {
  const std::string ext = out.extension().string();
  if (ext != ".png" && ext != ".exr") throw file_error(out, "unknown image extension (expected .png or .exr)");
  AtomicOutput file(out);
  if (ext == ".png") write_png(file.temp_path(), image, 8, 6);
  else write_exr(file.temp_path(), image, false);
  file.commit();
}

}  // namespace vkbtf::app
