// Rendering under an environment (docs/environment.md): the environment's light set
// (environment_lights.hpp) drawn with the renderer's per-light shading, at most
// VKBTF_RENDER_MAX_LIGHTS lights a pass, the passes' linear images added. Also the
// texture-space combination of the brute-force reference's per-sampled-light weights.
#pragma once
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "btf/directions.hpp"
#include "core/image.hpp"
#include "render/environment_lights.hpp"
#include "render/headless.hpp"

namespace vkbtf::render {

// Punctual lights of `scene` and the environment's lights, as directional lights in passes of
// at most 4 (the background only in the first pass; alpha from it). With no light at all the
// image is the background.
[[nodiscard]] std::vector<std::vector<Light>> light_passes(const std::vector<Light>& punctual,
                                                           std::span<const EnvironmentLight> environment);
[[nodiscard]] Image render_mesh_image_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                          const SceneParams& scene, std::span<const EnvironmentLight> environment);
// The frame time of the same passes (time_mesh_frames per pass, summed).
[[nodiscard]] FrameTiming time_mesh_frames_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                               const SceneParams& scene, std::span<const EnvironmentLight> environment,
                                               int warmup, int frames);

// Texture space at the forced local view: each light's world direction taken in the tangent frame
// (environment_to_tangent: the map's up is the normal), RGB intensity; lights at or below the
// surface give nothing, as in the shader.
[[nodiscard]] Image render_texture_space_lit(const gpu::Context& ctx, const MaterialGpu& material,
                                             const Direction& view, std::span<const EnvironmentLight> lights,
                                             LightBlend blend = LightBlend::Cosine);
// Texture space: Σ_j weights[j] · (the render at sampled light j), one weight per light of the
// material (environment_reference.hpp).
[[nodiscard]] Image render_texture_space_sampled(const gpu::Context& ctx, const MaterialGpu& material,
                                                 const Direction& view, const std::vector<glm::dvec3>& weights,
                                                 LightBlend blend = LightBlend::Cosine);

}  // namespace vkbtf::render
