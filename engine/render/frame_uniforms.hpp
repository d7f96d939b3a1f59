// The frame uniform block (render_interface.h's RenderFrame) of one BTF draw: a mesh draw from
// DrawParams, or a texture-space draw at forced local directions. Shared by both renderers.
#pragma once
#include <glm/vec3.hpp>

#include "render/material_gpu.hpp"
#include "render/renderer.hpp"
#include "render_interface.h"

namespace vkbtf::render {

// vkbtf::Error for more than VKBTF_RENDER_MAX_LIGHTS lights.
[[nodiscard]] gpu_interface::RenderFrame mesh_frame(const MaterialGpu& material, const DrawParams& params);
[[nodiscard]] gpu_interface::RenderFrame texture_space_frame(const MaterialGpu& material, glm::vec3 local_view,
                                                             glm::vec3 local_light, float intensity,
                                                             LightBlend blend = LightBlend::Cosine);

}  // namespace vkbtf::render
