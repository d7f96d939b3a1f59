// Rendering under an environment's light set in one pass (environment_render.hpp).
#include "render/environment_render.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "render/environment.hpp"
#include "render_interface.h"

namespace vkbtf::render {

namespace {

// Local lights in draws of at most VKBTF_RENDER_MAX_LIGHTS, the images added (one draw unless the
// list is longer: a material's sampled lights fit, 151 for ubo151).
Image texture_space_sum(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                        const std::vector<Light>& lights, LightBlend blend) {
  Image sum;
  std::size_t first = 0;
  do {
    const std::size_t n = std::min<std::size_t>(lights.size() - first, VKBTF_RENDER_MAX_LIGHTS);
    const Image image =
        render_texture_space_image(ctx, material, view, std::span<const Light>(lights).subspan(first, n), blend);
    if (sum.rgb.empty()) sum = image;
    else
      for (std::size_t i = 0; i < sum.rgb.size(); ++i) sum.rgb[i] += image.rgb[i];
    first += n;
  } while (first < lights.size());
  return sum;
}

}  // namespace

std::vector<Light> lit_lights(const std::vector<Light>& punctual, std::span<const EnvironmentLight> environment) {
  std::vector<Light> all = punctual;
  const std::vector<Light> env =
      environment_draw_lights({std::vector<EnvironmentLight>(environment.begin(), environment.end())});
  all.insert(all.end(), env.begin(), env.end());
  if (all.empty()) all.push_back(Light{LightType::Directional, glm::vec3(0, 1, 0), glm::vec3(0.0f)});
  VKBTF_CHECK(all.size() <= VKBTF_RENDER_MAX_LIGHTS, "render: " << punctual.size() << " lights and "
                                                                << environment.size() << " of the environment; at most "
                                                                << VKBTF_RENDER_MAX_LIGHTS << " in all");
  return all;
}

Image render_mesh_image_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                            const SceneParams& scene, std::span<const EnvironmentLight> environment) {
  SceneParams lit = scene;
  lit.lights = lit_lights(scene.lights, environment);
  return render_mesh_image(ctx, material, mesh, lit);
}

FrameTiming time_mesh_frames_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                 const SceneParams& scene, std::span<const EnvironmentLight> environment, int warmup,
                                 int frames) {
  SceneParams lit = scene;
  lit.lights = lit_lights(scene.lights, environment);
  return time_mesh_frames(ctx, material, mesh, lit, MeshShader::Btf, warmup, frames);
}

Image render_texture_space_lit(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                               std::span<const EnvironmentLight> lights, LightBlend blend) {
  std::vector<Light> tangent;
  for (const EnvironmentLight& l : lights) {
    const glm::dvec3 d = environment_to_tangent(l.direction);
    if (d.z > 0) tangent.push_back({LightType::Directional, glm::vec3(d), glm::vec3(l.intensity)});
  }
  return texture_space_sum(ctx, material, view, tangent, blend);
}

Image render_texture_space_sampled(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                                   const std::vector<glm::dvec3>& weights, LightBlend blend) {
  const DirectionSet& set = material.light_directions().set;
  VKBTF_CHECK(weights.size() == set.size(),
              material.name() << ": " << weights.size() << " weights for " << set.size() << " sampled lights");
  std::vector<Light> lights;
  for (std::size_t j = 0; j < set.size(); ++j)
    if (weights[j] != glm::dvec3(0.0))
      lights.push_back({LightType::Directional, local_direction(set[j]), glm::vec3(weights[j])});
  return texture_space_sum(ctx, material, view, lights, blend);
}

}  // namespace vkbtf::render
