// The frame uniform block of one BTF draw (mesh or texture space), with the material's counts.
#include "render/frame_uniforms.hpp"

#include <cmath>

#include "core/error.hpp"
#include "render/environment_lights.hpp"

namespace vkbtf::render {

namespace {

using gpu_interface::RenderFrame;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void fill_material(RenderFrame& f, const MaterialGpu& m, LightBlend blend) {
  f.counts.z = m.kind() == MaterialKind::TileSet ? VKBTF_MATERIAL_TILE_SET : VKBTF_MATERIAL_COMPRESSED;
  f.counts.w = static_cast<std::uint32_t>(m.components());
  f.material = {static_cast<std::uint32_t>(m.view_count()), static_cast<std::uint32_t>(m.light_count()),
                layers_per_view(m.components()), static_cast<std::uint32_t>((m.components() + 4) / 4)};
  f.layer_split = {m.size().split.per_image, m.size().split.images, 0u, 0u};
  f.tiling = {static_cast<std::uint32_t>(m.tile_size()), m.seed32(), 4u * static_cast<std::uint32_t>(m.tile_size()),
              0u};
  const auto set_counts = [](const DirectionSetGpu& d) {
    return glm::uvec4(static_cast<std::uint32_t>(d.lookup->triangle_count()),
                      static_cast<std::uint32_t>(d.lookup->hull_edge_count()),
                      static_cast<std::uint32_t>(d.lookup->face_size()), 0u);
  };
  f.view_set = set_counts(m.view_directions());
  f.light_set = set_counts(m.light_directions());
  // The light blend: view_set.w = 1 multiplies by the true cosine; light_set.w = the first texel of
  // the blend's weight table (material_gpu.hpp).
  const bool paper = blend == LightBlend::Paper;
  f.view_set.w = paper ? 0u : 1u;
  f.light_set.w = paper ? static_cast<std::uint32_t>(m.size().weight_texels / kLightBlendTables) : 0u;
}

// Light i of the list: w = 1 a point light's position, w = 0 a unit direction towards the light.
void set_light(RenderFrame& f, std::size_t i, const Light& l) {
  const bool point = l.type == LightType::Point;
  f.lights[i].vector = glm::vec4(point ? l.vector : glm::normalize(l.vector), point ? 1.0f : 0.0f);
  f.lights[i].radiance = glm::vec4(l.radiance, 0.0f);
}

}  // namespace

RenderFrame mesh_frame(const MaterialGpu& material, const DrawParams& p) {
  const std::size_t count = p.lights.size() + p.environment.lights.size();
  VKBTF_CHECK(count <= VKBTF_RENDER_MAX_LIGHTS,
              "BTF renderer: " << count << " lights (" << p.lights.size() << " + " << p.environment.lights.size()
                               << " of the environment); at most " << VKBTF_RENDER_MAX_LIGHTS);
  RenderFrame f{};
  f.view_projection = p.view_projection;
  f.model = p.model;
  f.camera_position = glm::vec4(p.camera_position, p.camera_at_infinity ? 0.0f : 1.0f);
  for (std::size_t i = 0; i < p.lights.size(); ++i) set_light(f, i, p.lights[i]);
  const std::vector<Light> environment = environment_draw_lights(p.environment);
  for (std::size_t i = 0; i < environment.size(); ++i) set_light(f, p.lights.size() + i, environment[i]);
  const double r = p.uv_rotate_deg * kDegToRad;
  f.uv_transform =
      glm::vec4(static_cast<float>(p.uv_scale * std::cos(r)), static_cast<float>(p.uv_scale * std::sin(r)), 0.0f, 0.0f);
  f.counts = {static_cast<std::uint32_t>(count), VKBTF_RENDER_MODE_MESH, 0u, 0u};
  fill_material(f, material, p.light_blend);
  return f;
}

RenderFrame texture_space_frame(const MaterialGpu& material, glm::vec3 local_view, std::span<const Light> local_lights,
                                LightBlend blend) {
  VKBTF_CHECK(local_lights.size() <= VKBTF_RENDER_MAX_LIGHTS,
              "BTF renderer: " << local_lights.size() << " lights; at most " << VKBTF_RENDER_MAX_LIGHTS);
  RenderFrame f{};
  // The texture-space vertex stage's frame is the identity at position 0: the camera (w = 0) is
  // the local view direction and the lights are local.
  f.camera_position = glm::vec4(glm::normalize(local_view), 0.0f);
  for (std::size_t i = 0; i < local_lights.size(); ++i) set_light(f, i, local_lights[i]);
  f.uv_transform = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
  f.counts = {static_cast<std::uint32_t>(local_lights.size()), VKBTF_RENDER_MODE_TEXTURE_SPACE, 0u, 0u};
  fill_material(f, material, blend);
  return f;
}

}  // namespace vkbtf::render
