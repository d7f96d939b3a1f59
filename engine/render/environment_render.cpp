// Rendering under an environment's light set, pass by pass (environment_render.hpp).
#include "render/environment_render.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/graphics.hpp"
#include "gpu/image.hpp"
#include "render/environment.hpp"
#include "render_interface.h"

namespace vkbtf::render {

namespace {

constexpr VkFormat kColor = VK_FORMAT_R32G32B32A32_SFLOAT;

struct TangentLight {
  glm::vec3 direction, intensity;
};

// The sum of one texture-space draw per light, read back and added on the CPU.
Image accumulate_texture_space(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                               const std::vector<TangentLight>& lights, LightBlend blend) {
  const std::uint32_t w = material.size().width, h = material.size().height;
  Image sum(static_cast<int>(w), static_cast<int>(h));
  if (lights.empty()) return sum;
  RendererOptions options;
  options.color_format = kColor;
  options.depth_format = VK_FORMAT_UNDEFINED;
  options.frames_in_flight = 1;
  options.draws_per_frame = 1;
  Renderer renderer(ctx, options);
  gpu::RenderTarget target(ctx, w, h, kColor, VK_FORMAT_UNDEFINED, "btf environment texture space");
  // The texture-space draw takes one intensity: a grey light is one draw, a coloured one a draw
  // per channel (each keeping its own channel).
  const auto draw = [&](const TangentLight& l, float intensity, int first, int last) {
    renderer.begin_frame(0);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      target.begin(cmd, {0.0f, 0.0f, 0.0f, 0.0f});
      renderer.draw_texture_space(cmd, material, local_direction(view), l.direction, intensity, blend);
      target.end(cmd);
    });
    const std::vector<float> rgba = gpu::decode_rgba(kColor, target.readback_color(ctx));
    for (std::size_t t = 0; t < sum.texels(); ++t)
      for (int c = first; c <= last; ++c) sum.rgb[t * 3 + c] += rgba[t * 4 + c];
  };
  for (const TangentLight& l : lights) {
    if (l.intensity.r == l.intensity.g && l.intensity.g == l.intensity.b) {
      draw(l, l.intensity.r, 0, 2);
    } else {
      for (int c = 0; c < 3; ++c)
        if (l.intensity[c] != 0.0f) draw(l, l.intensity[c], c, c);
    }
  }
  return sum;
}

}  // namespace

std::vector<std::vector<Light>> light_passes(const std::vector<Light>& punctual,
                                             std::span<const EnvironmentLight> environment) {
  std::vector<Light> all = punctual;
  for (const EnvironmentLight& e : environment)
    all.push_back(Light{LightType::Directional, glm::vec3(e.direction), glm::vec3(e.intensity)});
  if (all.empty()) all.push_back(Light{LightType::Directional, glm::vec3(0, 1, 0), glm::vec3(0.0f)});
  std::vector<std::vector<Light>> passes;
  for (std::size_t i = 0; i < all.size(); i += VKBTF_RENDER_MAX_LIGHTS)
    passes.emplace_back(all.begin() + static_cast<std::ptrdiff_t>(i),
                        all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), i + VKBTF_RENDER_MAX_LIGHTS)));
  return passes;
}

Image render_mesh_image_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                            const SceneParams& scene, std::span<const EnvironmentLight> environment) {
  Image sum;
  SceneParams pass = scene;
  for (const std::vector<Light>& lights : light_passes(scene.lights, environment)) {
    pass.lights = lights;
    const Image image = render_mesh_image(ctx, material, mesh, pass);
    if (sum.rgb.empty()) {
      sum = image;
      pass.background = {0.0f, 0.0f, 0.0f, 0.0f};
    } else {
      for (std::size_t i = 0; i < sum.rgb.size(); ++i) sum.rgb[i] += image.rgb[i];
    }
  }
  return sum;
}

FrameTiming time_mesh_frames_lit(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                 const SceneParams& scene, std::span<const EnvironmentLight> environment, int warmup,
                                 int frames) {
  FrameTiming total;
  total.gpu_ms = 0;
  SceneParams pass = scene;
  for (const std::vector<Light>& lights : light_passes(scene.lights, environment)) {
    pass.lights = lights;
    const FrameTiming t = time_mesh_frames(ctx, material, mesh, pass, MeshShader::Btf, warmup, frames);
    total.wall_ms += t.wall_ms;
    total.cpu_ms += t.cpu_ms;
    total.gpu_ms = (t.gpu_ms < 0 || total.gpu_ms < 0) ? -1.0 : total.gpu_ms + t.gpu_ms;
    total.frames = t.frames;
  }
  return total;
}

Image render_texture_space_lit(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                               std::span<const EnvironmentLight> lights, LightBlend blend) {
  std::vector<TangentLight> tangent;
  for (const EnvironmentLight& l : lights) {
    const glm::dvec3 d = environment_to_tangent(l.direction);
    if (d.z > 0) tangent.push_back({glm::vec3(d), glm::vec3(l.intensity)});
  }
  return accumulate_texture_space(ctx, material, view, tangent, blend);
}

Image render_texture_space_sampled(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                                   const std::vector<glm::dvec3>& weights, LightBlend blend) {
  const DirectionSet& set = material.light_directions().set;
  VKBTF_CHECK(weights.size() == set.size(),
              material.name() << ": " << weights.size() << " weights for " << set.size() << " sampled lights");
  std::vector<TangentLight> lights;
  for (std::size_t j = 0; j < set.size(); ++j)
    if (weights[j] != glm::dvec3(0.0)) lights.push_back({local_direction(set[j]), glm::vec3(weights[j])});
  return accumulate_texture_space(ctx, material, view, lights, blend);
}

}  // namespace vkbtf::render
