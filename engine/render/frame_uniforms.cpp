// The frame uniform block of one BTF draw (mesh or texture space), with the material's counts.
#include "render/frame_uniforms.hpp"

#include <cmath>

#include "core/error.hpp"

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

}  // namespace

RenderFrame mesh_frame(const MaterialGpu& material, const DrawParams& p) {
  VKBTF_CHECK(p.lights.size() <= VKBTF_RENDER_MAX_LIGHTS,
              "BTF renderer: " << p.lights.size() << " lights; at most " << VKBTF_RENDER_MAX_LIGHTS);
  RenderFrame f{};
  f.view_projection = p.view_projection;
  f.model = p.model;
  f.camera_position = glm::vec4(p.camera_position, p.camera_at_infinity ? 0.0f : 1.0f);
  for (std::size_t i = 0; i < p.lights.size(); ++i) {
    f.light_vector[i] = glm::vec4(
        p.lights[i].type == LightType::Directional ? glm::normalize(p.lights[i].vector) : p.lights[i].vector, 0.0f);
    const float type = p.lights[i].type == LightType::Point ? float(VKBTF_LIGHT_POINT) : float(VKBTF_LIGHT_DIRECTIONAL);
    f.light_radiance[i] = glm::vec4(p.lights[i].radiance, type);
  }
  const double r = p.uv_rotate_deg * kDegToRad;
  f.uv_transform =
      glm::vec4(static_cast<float>(p.uv_scale * std::cos(r)), static_cast<float>(p.uv_scale * std::sin(r)), 0.0f, 0.0f);
  f.counts = {static_cast<std::uint32_t>(p.lights.size()), VKBTF_RENDER_MODE_MESH, 0u, 0u};
  fill_material(f, material, p.light_blend);
  return f;
}

RenderFrame texture_space_frame(const MaterialGpu& material, glm::vec3 local_view, glm::vec3 local_light,
                                float intensity, LightBlend blend) {
  RenderFrame f{};
  f.forced_view = glm::vec4(glm::normalize(local_view), 0.0f);
  f.forced_light = glm::vec4(glm::normalize(local_light), intensity);
  f.light_radiance[0] = glm::vec4(glm::vec3(intensity), float(VKBTF_LIGHT_DIRECTIONAL));
  f.uv_transform = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
  f.counts = {1u, VKBTF_RENDER_MODE_TEXTURE_SPACE, 0u, 0u};
  fill_material(f, material, blend);
  return f;
}

}  // namespace vkbtf::render
