// The BTF renderer: device checks, the two pipelines (mesh and texture space, one fragment
// shader), per-slot uniform regions and descriptor sets, mesh upload and the world/local direction conversions.
#include "render/renderer.hpp"

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "render/frame_uniforms.hpp"
#include "render_interface.h"
#include "vkbtf_shaders.hpp"

namespace vkbtf::render {

namespace {

using gpu_interface::RenderFrame;
static_assert(kMaxDrawLights == VKBTF_RENDER_MAX_LIGHTS, "renderer.hpp's light limit is the shader's");

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

bool format_has(const gpu::Context& ctx, VkFormat format, VkFormatFeatureFlags optimal, VkFormatFeatureFlags buffer) {
  VkFormatProperties p{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &p);
  return (p.optimalTilingFeatures & optimal) == optimal && (p.bufferFeatures & buffer) == buffer;
}

}  // namespace

LightBlend parse_light_blend(const std::string& name) {
  if (name == "cosine") return LightBlend::Cosine;
  if (name == "paper") return LightBlend::Paper;
  VKBTF_CHECK(false, "unknown light blend '" << name << "': use cosine or paper");
  return LightBlend::Cosine;
}

const char* light_blend_name(LightBlend blend) { return blend == LightBlend::Paper ? "paper" : "cosine"; }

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

std::vector<Light> environment_draw_lights(const DrawEnvironment& environment) {
  std::vector<Light> lights;
  lights.reserve(environment.lights.size());
  for (const EnvironmentLight& e : environment.lights)
    lights.push_back({LightType::Directional, glm::vec3(rotate_about_up(e.direction, environment.rotate_deg)),
                      glm::vec3(e.intensity * environment.intensity)});
  return lights;
}

MeshGpu upload_mesh(const gpu::Context& ctx, const Mesh& mesh) {
  validate_mesh(mesh, mesh.name);
  VKBTF_CHECK(mesh.triplanar() || mesh.tangents.size() == mesh.vertex_count(), mesh.name << ": mesh has no tangents");
  std::vector<float> v;
  v.reserve(mesh.vertex_count() * 12);
  for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
    const auto &p = mesh.positions[i], &n = mesh.normals[i];
    if (mesh.triplanar()) {  // btf_mesh_triplanar.vert's layout: the rotation's w (≥ 0) is implied
      const glm::vec3& q = mesh.node_positions[i];
      const glm::vec4& r = mesh.node_rotations[i];
      v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z, q.x, q.y, q.z, r.x, r.y, r.z});
      continue;
    }
    const auto& uv = mesh.uvs[i];
    const auto& t = mesh.tangents[i];
    v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y, t.x, t.y, t.z, t.w});
  }
  MeshGpu g;
  g.vertices = gpu::create_buffer_with_data(ctx, std::span<const float>(v), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                            mesh.name + " vertices");
  g.indices = gpu::create_buffer_with_data(ctx, std::span<const std::uint32_t>(mesh.indices),
                                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT, mesh.name + " indices");
  g.index_count = static_cast<std::uint32_t>(mesh.indices.size());
  g.triplanar = mesh.triplanar();
  return g;
}

void Renderer::check_device(const gpu::Context& ctx, VkFormat color_format, VkFormat depth_format) {
  const std::string dev = ctx.device_name();
  VKBTF_CHECK(ctx.enabled_features13().dynamicRendering,
              dev << ": the BTF renderer needs dynamicRendering (Vulkan 1.3)");
  // Per stage: the array of layer images (render_interface.h), 2 lookup cubemaps and the deferred
  // G-buffer; 3 texel buffers.
  const VkPhysicalDeviceLimits& lim = ctx.limits();
  const std::uint32_t samplers = VKBTF_RENDER_MAX_LAYER_IMAGES + 3;
  VKBTF_CHECK(lim.maxPerStageDescriptorSamplers >= samplers && lim.maxPerStageDescriptorSampledImages >= samplers + 3 &&
                  lim.maxPerStageResources >= samplers + 4,
              dev << ": the BTF renderer binds " << samplers << " samplers and " << samplers + 3
                  << " sampled images per stage; the device's maxPerStageDescriptorSamplers is "
                  << lim.maxPerStageDescriptorSamplers << ", maxPerStageDescriptorSampledImages "
                  << lim.maxPerStageDescriptorSampledImages);
  VKBTF_CHECK(lim.maxUniformBufferRange >= sizeof(gpu_interface::RenderFrame),
              dev << ": the BTF renderer's frame block (with its list of " << VKBTF_RENDER_MAX_LIGHTS << " lights) is "
                  << sizeof(gpu_interface::RenderFrame) << " bytes; the device's maxUniformBufferRange is "
                  << lim.maxUniformBufferRange);
  VKBTF_CHECK(
      color_format != VK_FORMAT_UNDEFINED && format_has(ctx, color_format, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT, 0),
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
              dev << ": RGBA32F uniform texel buffers are needed (direction geometry)");
  VKBTF_CHECK(format_has(ctx, VK_FORMAT_R32G32B32A32_UINT, 0, VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT),
              dev << ": RGBA32UI uniform texel buffers are needed (weights)");
}

Renderer::Renderer(const gpu::Context& ctx, const RendererOptions& options) : ctx_(&ctx), options_(options) {
  check_device(ctx, options.color_format, options.depth_format);
  VKBTF_CHECK(options.frames_in_flight >= 1 && options.draws_per_frame >= 1,
              "BTF renderer: frames_in_flight and draws_per_frame must be at least 1");
  gpu::GraphicsPipelineDesc mesh;
  mesh.vertex_spirv = shaders::btf_mesh_vert;
  mesh.fragment_spirv = shaders::btf_mesh_frag;
  mesh.bindings = material_bindings();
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
  mesh_pipeline_ = gpu::GraphicsPipeline(ctx, mesh);

  gpu::GraphicsPipelineDesc tiled = mesh;
  tiled.fragment_spirv = shaders::btf_tiled_frag;
  tiled.debug_name = "btf mesh tile set";
  tiled_pipeline_ = gpu::GraphicsPipeline(ctx, tiled);
  VKBTF_CHECK(options.specialised_components >= 0,
              "BTF renderer: specialised_components " << options.specialised_components << " is below 0");
  if (options.specialised_components > 0) {
    const std::vector<gpu::SpecializationConstant> c = {
        {VKBTF_RENDER_CONSTANT_COMPONENTS, static_cast<std::uint32_t>(options.specialised_components)}};
    gpu::GraphicsPipelineDesc m = mesh, t = tiled;
    m.fragment_constants = t.fragment_constants = c;
    m.debug_name += " C=" + std::to_string(options.specialised_components);
    t.debug_name += " C=" + std::to_string(options.specialised_components);
    mesh_specialised_ = gpu::GraphicsPipeline(ctx, m);
    tiled_specialised_ = gpu::GraphicsPipeline(ctx, t);
    t.fragment_constants.push_back({VKBTF_RENDER_CONSTANT_LIGHTS, 1u});
    t.debug_name += " lights=1";
    tiled_one_light_ = gpu::GraphicsPipeline(ctx, t);
  }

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
  mesh_desc_ = mesh;
  tiled_desc_ = tiled;
  texture_space_desc_ = ts;

  layer_sampler_ =
      gpu::Sampler(ctx, layer_sampler_desc(options.nearest_mip_level, options.max_anisotropy), "btf layers");
  lookup_sampler_ = gpu::Sampler(ctx, texel_sampler_desc(), "btf direction lookup");

  slots_ = DrawSlots(ctx, mesh_pipeline_, options.frames_in_flight, options.draws_per_frame, "btf renderer");
}

void Renderer::begin_frame(std::uint32_t slot) { slots_.begin_frame(slot); }

gpu::DescriptorSet& Renderer::next_set(const MaterialGpu& m, const void* frame_data) {
  return slots_.next(frame_data, m, layer_sampler_.handle(), lookup_sampler_.handle());
}

Renderer::BtfPipelines Renderer::pipelines_for(const MaterialGpu& material) {
  const std::uint32_t images = material.size().split.images;
  if (images <= 1)
    return {&mesh_pipeline_,     &tiled_pipeline_,  &mesh_specialised_,
            &tiled_specialised_, &tiled_one_light_, &texture_space_pipeline_};
  auto it = split_pipelines_.find(images);
  if (it == split_pipelines_.end()) {
    // The split variants: the layer image count specialised (render_shading.h, fetch_layer); K
    // from the frame block. Built without the host's pipeline cache (used by the constructor only).
    const gpu::SpecializationConstant split{VKBTF_RENDER_CONSTANT_LAYER_IMAGES, images};
    const auto build = [&](gpu::GraphicsPipelineDesc desc, int components, std::uint32_t lights = 0) {
      desc.cache = VK_NULL_HANDLE;
      desc.fragment_constants = {split};
      desc.debug_name += " images=" + std::to_string(images);
      if (components > 0) {
        desc.fragment_constants.push_back({VKBTF_RENDER_CONSTANT_COMPONENTS, static_cast<std::uint32_t>(components)});
        desc.debug_name += " C=" + std::to_string(components);
      }
      if (lights > 0) {
        desc.fragment_constants.push_back({VKBTF_RENDER_CONSTANT_LIGHTS, lights});
        desc.debug_name += " lights=" + std::to_string(lights);
      }
      return gpu::GraphicsPipeline(*ctx_, desc);
    };
    SplitPipelines p;
    p.mesh = build(mesh_desc_, 0);
    p.tiled = build(tiled_desc_, 0);
    if (options_.specialised_components > 0) {
      p.mesh_specialised = build(mesh_desc_, options_.specialised_components);
      p.tiled_specialised = build(tiled_desc_, options_.specialised_components);
      p.tiled_one_light = build(tiled_desc_, options_.specialised_components, 1);
    }
    p.texture_space = build(texture_space_desc_, 0);
    it = split_pipelines_.emplace(images, std::move(p)).first;
  }
  SplitPipelines& p = it->second;
  return {&p.mesh, &p.tiled, &p.mesh_specialised, &p.tiled_specialised, &p.tiled_one_light, &p.texture_space};
}

const gpu::GraphicsPipeline& Renderer::triplanar_pipeline(const MaterialGpu& material) {
  const std::uint32_t images = material.size().split.images;
  const int components = options_.specialised_components > 0 && material.components() == options_.specialised_components
                             ? options_.specialised_components
                             : 0;
  const auto key = std::make_pair(images, components);
  auto it = triplanar_pipelines_.find(key);
  if (it != triplanar_pipelines_.end()) return it->second;
  gpu::GraphicsPipelineDesc desc = mesh_desc_;
  desc.vertex_spirv = shaders::btf_mesh_triplanar_vert;
  desc.fragment_spirv = shaders::btf_mesh_triplanar_frag;
  desc.cache = VK_NULL_HANDLE;
  desc.debug_name = "btf mesh triplanar";
  if (images > 1) {
    desc.fragment_constants.push_back({VKBTF_RENDER_CONSTANT_LAYER_IMAGES, images});
    desc.debug_name += " images=" + std::to_string(images);
  }
  if (components > 0) {
    desc.fragment_constants.push_back({VKBTF_RENDER_CONSTANT_COMPONENTS, static_cast<std::uint32_t>(components)});
    desc.debug_name += " C=" + std::to_string(components);
  }
  return triplanar_pipelines_.emplace(key, gpu::GraphicsPipeline(*ctx_, desc)).first->second;
}

void Renderer::draw_mesh(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh, const DrawParams& p) {
  if (mesh.triplanar) {
    record_mesh(cmd, triplanar_pipeline(material), material, mesh, p);
    return;
  }
  const bool tiles = material.kind() == MaterialKind::TileSet;
  const BtfPipelines pipes = pipelines_for(material);
  const bool one_light = p.lights.size() + p.environment.lights.size() == 1;
  if (options_.specialised_components > 0 && material.components() == options_.specialised_components)
    record_mesh(cmd, tiles ? (one_light ? *pipes.tiled_one_light : *pipes.tiled_specialised) : *pipes.mesh_specialised,
                material, mesh, p);
  else record_mesh(cmd, tiles ? *pipes.tiled : *pipes.mesh, material, mesh, p);
}

void Renderer::draw_mesh_plain(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh,
                               const DrawParams& p) {
  VKBTF_CHECK(!mesh.triplanar, "BTF renderer: the plain baseline draws UV-mapped meshes only");
  record_mesh(cmd, plain_pipeline_, material, mesh, p);
}

void Renderer::record_mesh(VkCommandBuffer cmd, const gpu::GraphicsPipeline& pipeline, const MaterialGpu& material,
                           const MeshGpu& mesh, const DrawParams& p) {
  const RenderFrame f = mesh_frame(material, p);
  gpu::DescriptorSet& set = next_set(material, &f);
  pipeline.bind(cmd, set);
  const VkBuffer vb = mesh.vertices.handle();
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
  vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, mesh.index_count, 1, 0, 0, 0);
}

void Renderer::draw_texture_space(VkCommandBuffer cmd, const MaterialGpu& material, glm::vec3 local_view,
                                  glm::vec3 local_light, float intensity, LightBlend blend) {
  const Light light{LightType::Directional, local_light, glm::vec3(intensity)};
  draw_texture_space(cmd, material, local_view, std::span<const Light>(&light, 1), blend);
}

void Renderer::draw_texture_space(VkCommandBuffer cmd, const MaterialGpu& material, glm::vec3 local_view,
                                  std::span<const Light> local_lights, LightBlend blend) {
  const RenderFrame f = texture_space_frame(material, local_view, local_lights, blend);
  const gpu::GraphicsPipeline& pipeline = *pipelines_for(material).texture_space;
  gpu::DescriptorSet& set = next_set(material, &f);
  pipeline.bind(cmd, set);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace vkbtf::render
