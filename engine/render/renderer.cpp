// The BTF renderer: device checks, the two pipelines (mesh and texture space, one fragment
// shader), per-slot uniform regions and descriptor sets, mesh upload and the world/local direction conversions.
#include "render/renderer.hpp"

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "render_interface.h"
#include "vkbtf_shaders.hpp"

namespace vkbtf::render {

namespace {

using gpu_interface::RenderFrame;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::vector<gpu::DescriptorBinding> bindings() {
  return {{VKBTF_RENDER_BINDING_LAYERS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
          {VKBTF_RENDER_BINDING_WEIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
          {VKBTF_RENDER_BINDING_VIEW_GEOMETRY, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
          {VKBTF_RENDER_BINDING_VIEW_LOOKUP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
          {VKBTF_RENDER_BINDING_LIGHT_GEOMETRY, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
          {VKBTF_RENDER_BINDING_LIGHT_LOOKUP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
          {VKBTF_RENDER_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}};
}

void fill_material(RenderFrame& f, const MaterialGpu& m) {
  f.counts.z = m.kind() == MaterialKind::TileSet ? VKBTF_MATERIAL_TILE_SET : VKBTF_MATERIAL_COMPRESSED;
  f.counts.w = static_cast<std::uint32_t>(m.components());
  f.material = {static_cast<std::uint32_t>(m.view_count()), static_cast<std::uint32_t>(m.light_count()),
                layers_per_view(m.components()), weight_texels_per_pair(m.components())};
  f.tiling = {static_cast<std::uint32_t>(m.tile_size()), m.seed32(), 4u * static_cast<std::uint32_t>(m.tile_size()),
              0u};
  const auto set_counts = [](const DirectionSetGpu& d) {
    return glm::uvec4(static_cast<std::uint32_t>(d.lookup->triangle_count()),
                      static_cast<std::uint32_t>(d.lookup->hull_edge_count()),
                      static_cast<std::uint32_t>(d.lookup->face_size()), 0u);
  };
  f.view_set = set_counts(m.view_directions());
  f.light_set = set_counts(m.light_directions());
}

bool format_has(const gpu::Context& ctx, VkFormat format, VkFormatFeatureFlags optimal, VkFormatFeatureFlags buffer) {
  VkFormatProperties p{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &p);
  return (p.optimalTilingFeatures & optimal) == optimal && (p.bufferFeatures & buffer) == buffer;
}

}  // namespace

glm::vec3 direction_from_azimuth_elevation(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kDegToRad, el = elevation_deg * kDegToRad;
  return {static_cast<float>(std::cos(el) * std::cos(az)), static_cast<float>(std::sin(el)),
          static_cast<float>(-std::cos(el) * std::sin(az))};
}

glm::vec3 local_direction(const Direction& d) {
  const double t = d.theta_deg * kDegToRad, p = d.phi_deg * kDegToRad;
  return {static_cast<float>(std::sin(t) * std::cos(p)), static_cast<float>(std::sin(t) * std::sin(p)),
          static_cast<float>(std::cos(t))};
}

MeshGpu upload_mesh(const gpu::Context& ctx, const Mesh& mesh) {
  validate_mesh(mesh, mesh.name);
  VKBTF_CHECK(mesh.tangents.size() == mesh.vertex_count(), mesh.name << ": mesh has no tangents");
  std::vector<float> v;
  v.reserve(mesh.vertex_count() * 12);
  for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
    const auto &p = mesh.positions[i], &n = mesh.normals[i];
    const auto &uv = mesh.uvs[i];
    const auto& t = mesh.tangents[i];
    v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y, t.x, t.y, t.z, t.w});
  }
  MeshGpu g;
  g.vertices = gpu::create_buffer_with_data(ctx, std::span<const float>(v), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                            mesh.name + " vertices");
  g.indices = gpu::create_buffer_with_data(ctx, std::span<const std::uint32_t>(mesh.indices),
                                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT, mesh.name + " indices");
  g.index_count = static_cast<std::uint32_t>(mesh.indices.size());
  return g;
}

void Renderer::check_device(const gpu::Context& ctx, VkFormat color_format, VkFormat depth_format) {
  const std::string dev = ctx.device_name();
  VKBTF_CHECK(ctx.enabled_features13().dynamicRendering, dev << ": the BTF renderer needs dynamicRendering (Vulkan 1.3)");
  VKBTF_CHECK(color_format != VK_FORMAT_UNDEFINED && format_has(ctx, color_format, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT, 0),
              dev << ": colour format " << color_format << " is not usable as a colour attachment");
  VKBTF_CHECK(depth_format == VK_FORMAT_UNDEFINED ||
                  format_has(ctx, depth_format, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT, 0),
              dev << ": depth format " << depth_format << " is not usable as a depth attachment");
  VKBTF_CHECK(format_has(ctx, VK_FORMAT_R16G16B16A16_SFLOAT,
                         VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                             VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT,
                         0),
              dev << ": RGBA16F images must be sampled with linear filtering and blitted (material layers, mip-maps)");
  VKBTF_CHECK(format_has(ctx, VK_FORMAT_R32_UINT, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT, 0),
              dev << ": R32UI images must be sampleable (direction lookup cubemaps)");
  VKBTF_CHECK(format_has(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, 0, VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT),
              dev << ": RGBA32F uniform texel buffers are needed (weights, direction geometry)");
}

Renderer::Renderer(const gpu::Context& ctx, const RendererOptions& options) : ctx_(&ctx), options_(options) {
  check_device(ctx, options.color_format, options.depth_format);
  VKBTF_CHECK(options.frames_in_flight >= 1 && options.draws_per_frame >= 1,
              "BTF renderer: frames_in_flight and draws_per_frame must be at least 1");
  gpu::GraphicsPipelineDesc mesh;
  mesh.vertex_spirv = shaders::btf_mesh_vert;
  mesh.fragment_spirv = shaders::btf_mesh_frag;
  mesh.bindings = bindings();
  mesh.vertex_input.bindings = {{0, 12 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
  mesh.vertex_input.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                  {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)},
                                  {2, 0, VK_FORMAT_R32G32_SFLOAT, 6 * sizeof(float)},
                                  {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 8 * sizeof(float)}};
  mesh.color_format = options.color_format;
  mesh.depth_format = options.depth_format;
  mesh.cull_mode = VK_CULL_MODE_BACK_BIT;
  mesh.debug_name = "btf mesh";
  mesh.cache = options.pipeline_cache;
  const bool overridden = !options.mesh_fragment_override.empty();
  if (overridden) mesh.fragment_spirv = options.mesh_fragment_override;
  mesh_pipeline_ = gpu::GraphicsPipeline(ctx, mesh);

  gpu::GraphicsPipelineDesc tiled = mesh;
  tiled.fragment_spirv = overridden ? options.mesh_fragment_override : shaders::btf_tiled_frag;
  tiled.debug_name = "btf mesh tile set";
  tiled_pipeline_ = gpu::GraphicsPipeline(ctx, tiled);

  gpu::GraphicsPipelineDesc plain = mesh;
  plain.fragment_spirv = shaders::btf_plain_frag;
  plain.debug_name = "btf plain baseline";
  plain_pipeline_ = gpu::GraphicsPipeline(ctx, plain);

  gpu::GraphicsPipelineDesc ts = mesh;
  ts.vertex_spirv = shaders::btf_texture_space_vert;
  ts.fragment_spirv = shaders::btf_texture_space_frag;
  ts.vertex_input = {};
  ts.cull_mode = VK_CULL_MODE_NONE;
  ts.depth_test = false;
  ts.depth_write = false;
  ts.debug_name = "btf texture space";
  texture_space_pipeline_ = gpu::GraphicsPipeline(ctx, ts);

  gpu::SamplerDesc layers;
  layers.address = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  layers.max_anisotropy = options.max_anisotropy;
  if (options.nearest_mip_level) layers.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  layer_sampler_ = gpu::Sampler(ctx, layers, "btf layers");
  gpu::SamplerDesc lookup;
  lookup.filter = VK_FILTER_NEAREST;
  lookup.mipmaps = false;
  lookup_sampler_ = gpu::Sampler(ctx, lookup, "btf direction lookup");

  const VkDeviceSize align = ctx.limits().minUniformBufferOffsetAlignment;
  uniform_stride_ = (sizeof(RenderFrame) + align - 1) / align * align;
  slots_.resize(options.frames_in_flight);
  for (std::uint32_t s = 0; s < options.frames_in_flight; ++s) {
    slots_[s].uniforms = gpu::Buffer(ctx, uniform_stride_ * options.draws_per_frame, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                     gpu::MemoryUse::Upload, "btf frame uniforms " + std::to_string(s));
    for (std::uint32_t d = 0; d < options.draws_per_frame; ++d) slots_[s].sets.push_back(mesh_pipeline_.make_descriptor_set(ctx));
  }
}

void Renderer::begin_frame(std::uint32_t slot) {
  VKBTF_CHECK(slot < slots_.size(), "BTF renderer: frame slot " << slot << " of " << slots_.size());
  slot_ = slot;
  slots_[slot].used = 0;
}

gpu::DescriptorSet& Renderer::next_set(const MaterialGpu& m, const void* frame_data) {
  Slot& slot = slots_[slot_];
  VKBTF_CHECK(slot.used < slot.sets.size(), "BTF renderer: more than " << slot.sets.size()
                                                                       << " draws in one frame (draws_per_frame)");
  const VkDeviceSize offset = uniform_stride_ * slot.used;
  slot.uniforms.write(frame_data, sizeof(RenderFrame), offset);
  gpu::DescriptorSet& set = slot.sets[slot.used++];
  set.combined_image_sampler(VKBTF_RENDER_BINDING_LAYERS, m.layers().view(), layer_sampler_.handle())
      .uniform_texel_buffer(VKBTF_RENDER_BINDING_WEIGHTS, m.weights())
      .uniform_texel_buffer(VKBTF_RENDER_BINDING_VIEW_GEOMETRY, m.view_directions().geometry_view)
      .combined_image_sampler(VKBTF_RENDER_BINDING_VIEW_LOOKUP, m.view_directions().cubemap.view(),
                              lookup_sampler_.handle())
      .uniform_texel_buffer(VKBTF_RENDER_BINDING_LIGHT_GEOMETRY, m.light_directions().geometry_view)
      .combined_image_sampler(VKBTF_RENDER_BINDING_LIGHT_LOOKUP, m.light_directions().cubemap.view(),
                              lookup_sampler_.handle())
      .uniform_buffer(VKBTF_RENDER_BINDING_FRAME, slot.uniforms, offset, sizeof(RenderFrame));
  return set;
}

void Renderer::draw_mesh(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh, const DrawParams& p) {
  record_mesh(cmd, material.kind() == MaterialKind::TileSet ? tiled_pipeline_ : mesh_pipeline_, material, mesh, p);
}

void Renderer::draw_mesh_plain(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh,
                               const DrawParams& p) {
  record_mesh(cmd, plain_pipeline_, material, mesh, p);
}

void Renderer::record_mesh(VkCommandBuffer cmd, const gpu::GraphicsPipeline& pipeline, const MaterialGpu& material,
                           const MeshGpu& mesh, const DrawParams& p) {
  VKBTF_CHECK(p.lights.size() <= VKBTF_RENDER_MAX_LIGHTS,
              "BTF renderer: " << p.lights.size() << " lights; at most " << VKBTF_RENDER_MAX_LIGHTS);
  RenderFrame f{};
  f.view_projection = p.view_projection;
  f.model = p.model;
  f.camera_position = glm::vec4(p.camera_position, p.camera_at_infinity ? 0.0f : 1.0f);
  for (std::size_t i = 0; i < p.lights.size(); ++i) {
    f.light_vector[i] = glm::vec4(p.lights[i].type == LightType::Directional ? glm::normalize(p.lights[i].vector)
                                                                             : p.lights[i].vector,
                                  0.0f);
    const float type = p.lights[i].type == LightType::Point ? float(VKBTF_LIGHT_POINT) : float(VKBTF_LIGHT_DIRECTIONAL);
    f.light_radiance[i] = glm::vec4(p.lights[i].radiance, type);
  }
  const double r = p.uv_rotate_deg * kDegToRad;
  f.uv_transform = glm::vec4(static_cast<float>(p.uv_scale * std::cos(r)), static_cast<float>(p.uv_scale * std::sin(r)),
                             0.0f, 0.0f);
  f.counts = {static_cast<std::uint32_t>(p.lights.size()), VKBTF_RENDER_MODE_MESH, 0u, 0u};
  fill_material(f, material);
  gpu::DescriptorSet& set = next_set(material, &f);
  pipeline.bind(cmd, set);
  const VkBuffer vb = mesh.vertices.handle();
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
  vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, mesh.index_count, 1, 0, 0, 0);
}

void Renderer::draw_texture_space(VkCommandBuffer cmd, const MaterialGpu& material, glm::vec3 local_view,
                                  glm::vec3 local_light, float intensity) {
  RenderFrame f{};
  f.forced_view = glm::vec4(glm::normalize(local_view), 0.0f);
  f.forced_light = glm::vec4(glm::normalize(local_light), intensity);
  f.light_radiance[0] = glm::vec4(glm::vec3(intensity), float(VKBTF_LIGHT_DIRECTIONAL));
  f.uv_transform = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
  f.counts = {1u, VKBTF_RENDER_MODE_TEXTURE_SPACE, 0u, 0u};
  fill_material(f, material);
  gpu::DescriptorSet& set = next_set(material, &f);
  texture_space_pipeline_.bind(cmd, set);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace vkbtf::render
