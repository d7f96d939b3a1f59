// The frame uniform block (render_interface.h's RenderFrame) of one BTF draw: a mesh draw from
// DrawParams, or a texture-space draw at forced local directions. Shared by both renderers.
#pragma once
#include <span>

#include <glm/vec3.hpp>

#include "render/material_gpu.hpp"
#include "render/renderer.hpp"
#include "render_interface.h"

namespace vkbtf::render {

// The draw's lights then its environment's (environment_draw_lights) in one list; vkbtf::Error
// for more than VKBTF_RENDER_MAX_LIGHTS in all.
[[nodiscard]] gpu_interface::RenderFrame mesh_frame(const MaterialGpu& material, const DrawParams& params);
// Lights in the tangent frame (directional: the local direction; point: a local position
// relative to the texel); vkbtf::Error for more than VKBTF_RENDER_MAX_LIGHTS.
[[nodiscard]] gpu_interface::RenderFrame texture_space_frame(const MaterialGpu& material, glm::vec3 local_view,
                                                             std::span<const Light> local_lights,
                                                             LightBlend blend = LightBlend::Cosine);

}  // namespace vkbtf::render
