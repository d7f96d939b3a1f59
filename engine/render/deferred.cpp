// Deferred BTF shading: the G-buffer and depth-stencil images, the G-buffer and resolve
// pipelines, and the barriers between the two passes.
#include "render/deferred.hpp"

#include <tuple>

#include "core/error.hpp"
#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "render/frame_uniforms.hpp"
#include "render_gbuffer.h"
#include "render_interface.h"
#include "vkbtf_shaders.hpp"

namespace vkbtf::render {

namespace {

constexpr VkFormat kGBufferFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

bool optimal_has(const gpu::Context& ctx, VkFormat format, VkFormatFeatureFlags features) {
  VkFormatProperties p{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &p);
  return (p.optimalTilingFeatures & features) == features;
}

VkFormat choose_depth_stencil(const gpu::Context& ctx) {
  VkFormat chosen = VK_FORMAT_UNDEFINED;
  for (VkFormat f : {VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT})
    if (optimal_has(ctx, f, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)) chosen = f;
  VKBTF_CHECK(chosen != VK_FORMAT_UNDEFINED,
              ctx.device_name() << ": deferred BTF shading needs a depth-stencil attachment format (D32S8 or D24S8)");
  return chosen;
}

// Viewport and scissor over the whole w x h target.
void set_viewport(VkCommandBuffer cmd, std::uint32_t w, std::uint32_t h) {
  const VkViewport viewport{0.0f, 0.0f, float(w), float(h), 0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  const VkRect2D scissor{{0, 0}, {w, h}};
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace

DeferredRenderer::DeferredRenderer(const gpu::Context& ctx, const DeferredOptions& options)
    : ctx_(&ctx), options_(options) {
  const std::string dev = ctx.device_name();
  VKBTF_CHECK(
      options.max_lights >= 1 && options.max_lights <= VKBTF_RENDER_MAX_LIGHTS,
      "deferred BTF renderer: max_lights " << options.max_lights << " is outside 1 .. " << VKBTF_RENDER_MAX_LIGHTS);
  VKBTF_CHECK(options.draws_per_frame >= 1 && options.draws_per_frame <= 255,
              "deferred BTF renderer: draws_per_frame " << options.draws_per_frame << " is outside 1 .. 255");
  const std::uint32_t max_size = ctx.limits().maxImageDimension2D;
  VKBTF_CHECK(options.width >= 1 && options.height >= 1 && options.width <= max_size && options.height <= max_size,
              "deferred BTF renderer: size " << options.width << " x " << options.height << " is outside 1 .. "
                                             << max_size << " (maxImageDimension2D of " << dev << ")");
  const VkFormat ds_format = choose_depth_stencil(ctx);
  Renderer::check_device(ctx, options.color_format, ds_format);
  VKBTF_CHECK(
      optimal_has(ctx, kGBufferFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT),
      dev << ": deferred BTF shading needs RGBA32F colour attachments that can be sampled (its G-buffer)");
  gbuffer_layers_ = VKBTF_GBUFFER_LAYERS;
  VKBTF_CHECK(gbuffer_layers_ <= ctx.limits().maxColorAttachments,
              dev << ": deferred BTF shading needs " << gbuffer_layers_
                  << " colour attachments (its G-buffer); the device has " << ctx.limits().maxColorAttachments);

  std::vector<gpu::DescriptorBinding> bindings = material_bindings();
  bindings.push_back({VKBTF_RENDER_BINDING_GBUFFER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER});

  gpu::GraphicsPipelineDesc geometry;
  geometry.vertex_spirv = shaders::btf_mesh_vert;
  geometry.fragment_spirv = shaders::btf_gbuffer_frag;
  geometry.bindings = bindings;
  geometry.vertex_input.bindings = {{0, 12 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
  geometry.vertex_input.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)},
                                      {2, 0, VK_FORMAT_R32G32_SFLOAT, 6 * sizeof(float)},
                                      {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 8 * sizeof(float)}};
  geometry.color_format = kGBufferFormat;
  geometry.color_attachment_count = gbuffer_layers_;
  geometry.depth_format = ds_format;
  geometry.cull_mode = VK_CULL_MODE_BACK_BIT;
  geometry.stencil_test = true;  // always passes; where the depth test passes the draw's number is written
  geometry.stencil_compare = VK_COMPARE_OP_ALWAYS;
  geometry.stencil_pass_op = VK_STENCIL_OP_REPLACE;
  geometry.cache = options.pipeline_cache;
  geometry.debug_name = "btf deferred geometry";
  geometry_pipeline_ = gpu::GraphicsPipeline(ctx, geometry);
  geometry_triplanar_desc_ = geometry;
  geometry_triplanar_desc_.vertex_spirv = shaders::btf_mesh_triplanar_vert;
  geometry_triplanar_desc_.fragment_spirv = shaders::btf_gbuffer_triplanar_frag;
  geometry_triplanar_desc_.cache = VK_NULL_HANDLE;  // the host's cache is used by the constructor only
  geometry_triplanar_desc_.debug_name = "btf deferred geometry triplanar";

  gpu::GraphicsPipelineDesc resolve;
  resolve.vertex_spirv = shaders::btf_resolve_vert;
  resolve.fragment_spirv =
      options.profile == DeferredOptions::Profile::Locate         ? shaders::btf_resolve_profile_locate_frag
      : options.profile == DeferredOptions::Profile::Coefficients ? shaders::btf_resolve_profile_coefficients_frag
                                                                  : shaders::btf_resolve_frag;
  resolve.bindings = bindings;
  resolve.color_format = options.color_format;
  resolve.depth_format = ds_format;
  resolve.depth_test = false;
  resolve.depth_write = false;
  resolve.stencil_test = true;  // only the pixels where this draw is in front
  resolve.stencil_compare = VK_COMPARE_OP_EQUAL;
  resolve.stencil_pass_op = VK_STENCIL_OP_KEEP;
  resolve.cache = options.pipeline_cache;
  resolve.debug_name = "btf deferred resolve";
  resolve_desc_ = resolve;

  layer_sampler_ = gpu::Sampler(ctx, layer_sampler_desc(options.nearest_mip_level, 1.0f), "btf deferred layers");
  lookup_sampler_ = gpu::Sampler(ctx, texel_sampler_desc(), "btf deferred direction lookup");
  gbuffer_sampler_ = gpu::Sampler(ctx, texel_sampler_desc(), "btf deferred g-buffer");

  gpu::ImageDesc g;
  g.width = options.width;
  g.height = options.height;
  g.layers = gbuffer_layers_;
  g.format = kGBufferFormat;
  g.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  g.array_view = true;
  g.debug_name = "btf g-buffer";
  gbuffer_ = gpu::Image2D(ctx, g);
  for (std::uint32_t k = 0; k < gbuffer_layers_; ++k)
    gbuffer_layer_views_.push_back(gbuffer_.create_view(ctx, VK_IMAGE_VIEW_TYPE_2D, 0, 1, k, 1));
  gpu::ImageDesc ds = g;
  ds.layers = 1;
  ds.array_view = false;
  ds.format = ds_format;
  ds.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  ds.debug_name = "btf g-buffer depth-stencil";
  depth_stencil_ = gpu::Image2D(ctx, ds);

  slots_ =
      DrawSlots(ctx, geometry_pipeline_, options.frames_in_flight, options.draws_per_frame, "btf deferred renderer");
}

VkDeviceSize DeferredRenderer::gbuffer_bytes() const {
  const VkDeviceSize texels = VkDeviceSize(options_.width) * options_.height;
  return texels * (16u * gbuffer_layers_ + (depth_stencil_.format() == VK_FORMAT_D32_SFLOAT_S8_UINT ? 8u : 4u));
}

const gpu::GraphicsPipeline& DeferredRenderer::resolve_pipeline(const MaterialGpu& material, std::size_t lights,
                                                                bool triplanar) {
  const int components = material.components();
  const LayerSplit split = material.size().split;
  // A small light count is a constant too: each view then combines its own coefficients
  // (render_shading.h, "kept lights"); 0 = any count.
  const std::uint32_t spec_lights =
      lights >= 1 && lights <= VKBTF_RENDER_MAX_SPECIALISED_LIGHTS ? static_cast<std::uint32_t>(lights) : 0u;
  const auto key = std::make_tuple(components, split.images, split.per_image, spec_lights, triplanar);
  auto it = resolve_pipelines_.find(key);
  if (it != resolve_pipelines_.end()) return it->second;
  gpu::GraphicsPipelineDesc desc = resolve_desc_;
  if (triplanar) {
    desc.fragment_spirv = shaders::btf_resolve_triplanar_frag;
    desc.debug_name += " triplanar";
  }
  // C, the layer images and K all constants: every layer fetch reads one image at a constant layer
  // offset (render_shading.h, fetch_layer).
  desc.fragment_constants = {{VKBTF_RENDER_CONSTANT_COMPONENTS, static_cast<std::uint32_t>(components)},
                             {VKBTF_RENDER_CONSTANT_LAYER_IMAGES, split.images},
                             {VKBTF_RENDER_CONSTANT_LAYERS_PER_IMAGE, split.per_image},
                             {VKBTF_RENDER_CONSTANT_LIGHTS, spec_lights}};
  desc.debug_name += " C=" + std::to_string(components);
  if (spec_lights > 0) desc.debug_name += " lights=" + std::to_string(spec_lights);
  if (split.images > 1) desc.debug_name += " images=" + std::to_string(split.images);
  return resolve_pipelines_.emplace(key, gpu::GraphicsPipeline(*ctx_, desc)).first->second;
}

void DeferredRenderer::begin_frame(std::uint32_t slot) {
  slots_.begin_frame(slot);
  draws_.clear();
}

void DeferredRenderer::begin_geometry(VkCommandBuffer cmd) {
  // The previous frame's resolve read both images: wait for those reads, discard the contents.
  gpu::image_barrier(cmd, gbuffer_.handle(), gbuffer_.full_range(), VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  gbuffer_.set_layout(VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  gpu::image_barrier(cmd, depth_stencil_.handle(), depth_stencil_.full_range(), VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests, 0, kFragmentTests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  depth_stencil_.set_layout(VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);

  std::vector<VkRenderingAttachmentInfo> colors(gbuffer_layers_, {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO});
  for (std::uint32_t k = 0; k < gbuffer_layers_; ++k) {
    colors[k].imageView = gbuffer_layer_views_[k].get();
    colors[k].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colors[k].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // read only where the stencil says a draw wrote
    colors[k].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  }
  VkRenderingAttachmentInfo ds{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  ds.imageView = depth_stencil_.view();
  ds.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  ds.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  ds.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  ds.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, {options_.width, options_.height}};
  info.layerCount = 1;
  info.colorAttachmentCount = gbuffer_layers_;
  info.pColorAttachments = colors.data();
  info.pDepthAttachment = &ds;
  info.pStencilAttachment = &ds;
  vkCmdBeginRendering(cmd, &info);
  set_viewport(cmd, options_.width, options_.height);
}

void DeferredRenderer::draw_mesh(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh,
                                 const DrawParams& params) {
  const std::size_t lights = params.lights.size() + params.environment.lights.size();
  VKBTF_CHECK(lights <= options_.max_lights, "deferred BTF renderer: " << lights << " lights; built for at most "
                                                                       << options_.max_lights
                                                                       << " (DeferredOptions::max_lights)");
  const gpu_interface::RenderFrame f = mesh_frame(material, params);
  gpu::DescriptorSet& set = slots_.next(&f, material, layer_sampler_.handle(), lookup_sampler_.handle());
  set.combined_image_sampler(VKBTF_RENDER_BINDING_GBUFFER, gbuffer_.view(), gbuffer_sampler_.handle());
  const std::uint32_t stencil = slots_.used();  // 1, 2, ...: 0 is the cleared background
  draws_.push_back({&set, &resolve_pipeline(material, lights, mesh.triplanar), stencil});
  if (mesh.triplanar && geometry_triplanar_pipeline_.handle() == VK_NULL_HANDLE)
    geometry_triplanar_pipeline_ = gpu::GraphicsPipeline(*ctx_, geometry_triplanar_desc_);
  (mesh.triplanar ? geometry_triplanar_pipeline_ : geometry_pipeline_).bind(cmd, set);
  vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, stencil);
  const VkBuffer vb = mesh.vertices.handle();
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
  vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, mesh.index_count, 1, 0, 0, 0);
}

void DeferredRenderer::end_geometry(VkCommandBuffer cmd) {
  vkCmdEndRendering(cmd);
  gpu::image_barrier(cmd, gbuffer_.handle(), gbuffer_.full_range(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  gbuffer_.set_layout(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  // The stencil written by the G-buffer pass is tested by the resolve (same layout).
  gpu::image_barrier(cmd, depth_stencil_.handle(), depth_stencil_.full_range(),
                     VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                     kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kFragmentTests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
}

void DeferredRenderer::resolve(VkCommandBuffer cmd, VkImageView target, const std::array<float, 4>* clear) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = target;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = clear != nullptr ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  if (clear != nullptr) color.clearValue.color = {{(*clear)[0], (*clear)[1], (*clear)[2], (*clear)[3]}};
  VkRenderingAttachmentInfo ds{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  ds.imageView = depth_stencil_.view();
  ds.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  ds.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  ds.storeOp = VK_ATTACHMENT_STORE_OP_NONE;  // read only: no write to synchronise with
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, {options_.width, options_.height}};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &color;
  info.pDepthAttachment = &ds;
  info.pStencilAttachment = &ds;
  vkCmdBeginRendering(cmd, &info);
  set_viewport(cmd, options_.width, options_.height);
  if (options_.profile == DeferredOptions::Profile::GeometryOnly) draws_.clear();
  for (const Draw& d : draws_) {
    d.resolve->bind(cmd, *d.set);
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, d.stencil);
    vkCmdDraw(cmd, 3, 1, 0, 0);
  }
  vkCmdEndRendering(cmd);
}

}  // namespace vkbtf::render
