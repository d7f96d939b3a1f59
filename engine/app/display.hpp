// Images for display and images written by extension: exposure and tone mapping (PNG output of
// `vkbtf render`), the background behind uncovered pixels, and one image to .png or .exr.
#pragma once
#include <filesystem>
#include <string>

#include "core/image.hpp"

namespace vkbtf::app {

// Exposure (stops: ×2^exposure) then tone mapping: "clamp" (none here; the PNG writer clamps) or
// "reinhard" (v / (1 + v)). Alpha is kept.
[[nodiscard]] Image display_image(const Image& linear, double exposure, const std::string& tone_map);

// The PNG background behind uncovered pixels (a display colour, after exposure and tone mapping):
// grey (linear 0.18), black, white, R,G,B (linear 0..1), or transparent (alpha kept). Other
// backgrounds drop the alpha channel.
void composite_background(Image& shown, const std::string& background);

// One image by the output's extension (.png 8-bit sRGB, .exr 32-bit float), atomically;
// vkbtf::Error "OUT: unknown image extension (expected .png or .exr)" otherwise.
void write_image_by_extension(const std::filesystem::path& out, const Image& image);

}  // namespace vkbtf::app
