// The viewer's environment (docs/environment.md): a map by file or by the project's own names,
// cut into the light set that DrawParams::environment takes; turned and dimmed per frame.
#pragma once
#include <string>

#include "render/environment_lights.hpp"

namespace vkbtf::viewer {

// "sky" or "studio" (render::generate_environment at 512 × 256), else an .exr or .hdr file
// (render::load_environment: one vkbtf::Error naming the file for a bad map). Empty: no lights.
[[nodiscard]] render::DrawEnvironment load_viewer_environment(const std::string& spec);

}  // namespace vkbtf::viewer
