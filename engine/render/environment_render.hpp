// Rendering under an environment (docs/environment.md): the environment's light set
// (environment_lights.hpp) and the punctual lights drawn in one pass over the light list (up to
// VKBTF_RENDER_MAX_LIGHTS). Also the texture-space combination of the brute-force reference's
// per-sampled-light weights, one texture-space draw.
#pragma once
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "btf/directions.hpp"
#include "core/image.hpp"
#include "render/environment_lights.hpp"
#include "render/headless.hpp"

namespace vkbtf::render {

// The punctual lights, then the environment's as directional lights: one draw's light list (a
// light of intensity 0 when there is none, so the image is the background). vkbtf::Error for
// more than VKBTF_RENDER_MAX_LIGHTS in all.
[[nodiscard]] std::vector<Light> lit_lights(const std::vector<Light>& punctual,
                                            std::span<const EnvironmentLight> environment);
// The mesh under lit_lights(scene.lights, environment), one render_mesh_image.
[[nodiscard]] Image render_mesh_image_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                          const SceneParams& scene, std::span<const EnvironmentLight> environment);
// The frame time of the same draw (time_mesh_frames).
[[nodiscard]] FrameTiming time_mesh_frames_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                               const SceneParams& scene, std::span<const EnvironmentLight> environment,
                                               int warmup, int frames);

// Texture space at the forced local view: each light's world direction taken in the tangent frame
// (environment_to_tangent: the map's up is the normal), RGB intensity; lights at or below the
// surface give nothing, as in the shader. One render_texture_space_image.
[[nodiscard]] Image render_texture_space_lit(const gpu::Context& ctx, const MaterialGpu& material,
                                             const Direction& view, std::span<const EnvironmentLight> lights,
                                             LightBlend blend = LightBlend::Cosine);
// Texture space: Σ_j weights[j] · (the render at sampled light j), one weight per light of the
// material (environment_reference.hpp): those lights in one texture-space draw (more than
// VKBTF_RENDER_MAX_LIGHTS: several, added).
[[nodiscard]] Image render_texture_space_sampled(const gpu::Context& ctx, const MaterialGpu& material,
                                                 const Direction& view, const std::vector<glm::dvec3>& weights,
                                                 LightBlend blend = LightBlend::Cosine);

}  // namespace vkbtf::render
