// vkbtf-host-sample: an application that owns its Vulkan device, render target, command buffer and
// a pipeline of its own, and embeds vkbtf's BTF renderer (docs/embedding.md): one
// vkCmdBeginRendering draws the host's checkerboard ground and then a BTF sphere; the picture is
// written as a PNG. With --env the sphere is lit by an environment (an equirectangular .exr or
// .hdr, or `sky` / `studio`: the project's generated maps) through the renderer's API
// (DrawParams::environment, docs/embedding.md) instead of the sample's directional light. Usage:
//   vkbtf-host-sample --material FILE.exr --out IMAGE.png [--size WxH] [--pipeline-cache FILE]
//                     [--env FILE|sky|studio] [--env-rotate DEG] [--env-intensity X]
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <vkbtf/app/arguments.hpp>
#include <vkbtf/app/material_file.hpp>
#include <vkbtf/compress/compressed_file.hpp>
#include <vkbtf/core/atomic_output.hpp>
#include <vkbtf/core/error.hpp>
#include <vkbtf/gpu/context.hpp>
#include <vkbtf/gpu/pipeline_cache.hpp>
#include <vkbtf/io/image_io.hpp>
#include <vkbtf/io/mesh.hpp>
#include <vkbtf/io/srgb.hpp>
#include <vkbtf/render/environment.hpp>
#include <vkbtf/render/environment_lights.hpp>
#include <vkbtf/render/headless.hpp>
#include <vkbtf/render/renderer.hpp>
#include <vkbtf/synth/tileset_file.hpp>

#include "host_device.hpp"
#include "host_ground.hpp"

namespace {

constexpr VkFormat kColor = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kDepth = VK_FORMAT_D32_SFLOAT;

struct Args {
  std::string material, out, cache, env;
  double env_rotate = 0.0, env_intensity = 1.0;
  std::uint32_t width = 320, height = 240;
};

double parse_number(const std::string& k, const std::string& v) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x)) throw std::invalid_argument(k + " must be a number, got " + v);
  return x;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value");
    const std::string v = argv[++i];
    if (k == "--material") a.material = v;
    else if (k == "--out") a.out = v;
    else if (k == "--pipeline-cache") a.cache = v;
    else if (k == "--env") a.env = v;
    else if (k == "--env-rotate") a.env_rotate = parse_number(k, v);
    else if (k == "--env-intensity") {
      a.env_intensity = parse_number(k, v);
      if (a.env_intensity < 0) throw std::invalid_argument("--env-intensity must be at least 0, got " + v);
    } else if (k == "--size") {
      int w = 0, h = 0;
      if (!vkbtf::app::parse_size(v, w, h) || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        throw std::invalid_argument("--size must be WxH, got " + v);
      a.width = static_cast<std::uint32_t>(w), a.height = static_cast<std::uint32_t>(h);
    } else {
      throw std::invalid_argument("unknown option " + k);
    }
  }
  if (a.material.empty() || a.out.empty()) throw std::invalid_argument("--material and --out are required");
  return a;
}

void barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
             VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
             VkAccessFlags2 dst_access) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = src_stage;
  b.srcAccessMask = src_access;
  b.dstStageMask = dst_stage;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

// Everything drawn with vkbtf, on the host's device; returns the target's RGBA8 sRGB texels.
std::vector<std::uint8_t> draw_frame(const host::HostDevice& dev, const Args& args) {
  vkbtf::gpu::ExternalDevice external;
  external.instance = dev.instance;
  external.physical_device = dev.physical_device;
  external.device = dev.device;
  external.queue_family_index = dev.queue_family;
  external.enabled_features12 = dev.enabled12;
  external.enabled_features13 = dev.enabled13;
  external.debug_utils_enabled = dev.debug_utils;
  const std::unique_ptr<vkbtf::gpu::Context> ctx = vkbtf::gpu::Context::adopt(external);

  vkbtf::gpu::PipelineCache cache =
      args.cache.empty() ? vkbtf::gpu::PipelineCache(*ctx) : vkbtf::gpu::PipelineCache::load(*ctx, args.cache);
  if (!args.cache.empty()) std::printf("%s\n", cache.load_note().c_str());
  const vkbtf::render::MaterialGpu material =
      vkbtf::app::upload_material(*ctx, vkbtf::app::open_material_file(args.material));
  vkbtf::render::RendererOptions options;
  options.color_format = kColor;
  options.depth_format = kDepth;
  options.frames_in_flight = 1;
  options.draws_per_frame = 1;
  options.pipeline_cache = cache.handle();
  options.specialised_components = material.components();  // the one material this host draws
  vkbtf::render::Renderer renderer(*ctx, options);
  const vkbtf::render::MeshGpu sphere = vkbtf::render::upload_mesh(*ctx, vkbtf::load_mesh("builtin:sphere"));
  const host::GroundPipeline ground(dev.device, kColor, kDepth);

  host::HostImage color = host::create_host_image(dev, args.width, args.height, kColor,
                                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                                  VK_IMAGE_ASPECT_COLOR_BIT);
  host::HostImage depth = host::create_host_image(
      dev, args.width, args.height, kDepth, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  host::HostBuffer readback = host::create_readback_buffer(dev, VkDeviceSize(args.width) * args.height * 4);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = dev.queue_family;
  VkCommandPool pool = VK_NULL_HANDLE;
  host::check(vkCreateCommandPool(dev.device, &pool_info, nullptr, &pool), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  host::check(vkAllocateCommandBuffers(dev.device, &alloc, &cmd), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  host::check(vkCreateFence(dev.device, &fence_info, nullptr, &fence), "vkCreateFence");

  vkbtf::render::CameraParams camera;
  camera.azimuth_deg = 30.0;
  camera.elevation_deg = 25.0;
  camera.distance = 4.5;
  const vkbtf::render::CameraMatrices cam = vkbtf::render::camera_matrices(camera, args.width, args.height);
  vkbtf::render::DrawParams params;
  params.view_projection = cam.view_projection;
  params.camera_position = cam.position;
  params.uv_scale = 2.0f;
  if (args.env.empty()) {
    params.lights = {{vkbtf::render::LightType::Directional, vkbtf::render::direction_from_azimuth_elevation(40, 50),
                      glm::vec3(1.5f)}};
  } else {
    // The environment's light set is cut once; rotation and intensity are applied per draw.
    params.environment.lights =
        vkbtf::render::environment_lights(vkbtf::render::environment_by_name_or_file(args.env, 256), {});
    params.environment.rotate_deg = args.env_rotate;
    params.environment.intensity = args.env_intensity;
    std::printf("environment %s: %zu lights\n", args.env.c_str(), params.environment.lights.size());
  }

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  host::check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  barrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  barrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
          VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo color_att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color_att.imageView = color.view;
  color_att.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color_att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color_att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color_att.clearValue.color = {{0.0f, 0.0f, 0.1f, 1.0f}};
  VkRenderingAttachmentInfo depth_att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth_att.imageView = depth.view;
  depth_att.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth_att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_att.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth_att.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {args.width, args.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color_att;
  rendering.pDepthAttachment = &depth_att;
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(args.width), float(args.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {args.width, args.height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  ground.draw(cmd, &cam.view_projection[0][0]);  // the host's own geometry
  renderer.begin_frame(0);
  renderer.draw_mesh(cmd, material, sphere, params);  // the BTF object, same pass
  vkCmdEndRendering(cmd);
  barrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {args.width, args.height, 1};
  vkCmdCopyImageToBuffer(cmd, color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(cmd, &dep);
  host::check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  host::check(vkQueueSubmit2(dev.queue, 1, &submit, fence), "vkQueueSubmit2");
  host::check(vkWaitForFences(dev.device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");

  std::vector<std::uint8_t> texels(std::size_t(args.width) * args.height * 4);
  std::memcpy(texels.data(), readback.mapped, texels.size());
  if (!args.cache.empty()) cache.save(args.cache);
  vkDestroyFence(dev.device, fence, nullptr);
  vkDestroyCommandPool(dev.device, pool, nullptr);
  readback.destroy(dev.device);
  depth.destroy(dev.device);
  color.destroy(dev.device);
  return texels;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args args = parse(argc, argv);
    std::atomic<std::uint64_t> messages{0};
    bool validation = false;
    {
      host::HostDevice dev(messages);
      const std::vector<std::uint8_t> texels = draw_frame(dev, args);
      vkbtf::Image image(static_cast<int>(args.width), static_cast<int>(args.height));
      for (std::size_t t = 0; t < image.texels(); ++t)
        for (std::size_t c = 0; c < 3; ++c) image.rgb[t * 3 + c] = vkbtf::srgb8_to_linear(texels[t * 4 + c]);
      vkbtf::AtomicOutput out{std::filesystem::path(args.out)};
      vkbtf::write_png(out.temp_path(), image, 8, 6);
      out.commit();
      std::printf("%s: %u x %u\n", args.out.c_str(), args.width, args.height);
      validation = dev.validation;
    }
    if (validation) std::printf("validation messages: %llu\n", static_cast<unsigned long long>(messages.load()));
    return validation && messages.load() > 0 ? 3 : 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "vkbtf-host-sample: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkbtf-host-sample: %s\n", e.what());
    return 1;
  }
}
