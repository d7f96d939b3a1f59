// Deferred BTF shading (docs/rendering.md): a G-buffer pass rasterises the meshes and stores the
// BTF pass's exact varyings (the shading frame and position) and mip level per pixel (shaders/include/render_gbuffer.h), with the
// draw's number in the stencil; a resolve pass then runs the BTF shading once per covered pixel,
// one full-target triangle per draw under a stencil test. Same image as the forward renderer
// (renderer.hpp); on a CPU device such as lavapipe it avoids shading the lanes that small
// triangles leave empty in each fragment block, and overdraw. The renderer owns the G-buffer;
// the host owns the command buffer and the output image.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "gpu/graphics.hpp"
#include "gpu/image.hpp"
#include "render/draw_slots.hpp"
#include "render/renderer.hpp"

namespace vkbtf::render {

struct DeferredOptions {
  VkFormat color_format = VK_FORMAT_R16G16B16A16_SFLOAT;  // the output image the resolve writes
  std::uint32_t width = 0, height = 0;                    // the output's size (the G-buffer's)
  // Lights a draw may have (1 .. kMaxDrawLights, with its environment's): the G-buffer stores
  // the shading frame (4 layers) whatever the number, the resolve loops over the list.
  std::uint32_t max_lights = kMaxDrawLights;
  std::uint32_t frames_in_flight = 2;  // frame slots (uniform regions, descriptor sets)
  std::uint32_t draws_per_frame = 4;   // draws per slot, at most 255 (their stencil numbers)
  bool nearest_mip_level = false;      // as RendererOptions::nearest_mip_level
  // Optional; used by the constructor and by the draws that build a resolve pipeline, so it must
  // outlive the renderer (externally synchronised with other users of the cache).
  VkPipelineCache pipeline_cache = VK_NULL_HANDLE;
  // Profiling (vkbtf bench): Full shades the material; the others stop the resolve after a part,
  // so the image is not the material's: GeometryOnly draws nothing in the resolve, Locate stops
  // after the G-buffer reads, tiling hash and direction locates, Coefficients after the lights'
  // combined weights (everything but the layer fetches).
  enum class Profile { Full, GeometryOnly, Locate, Coefficients } profile = Profile::Full;
};

class DeferredRenderer {
 public:
  // Checks the device (Renderer::check_device, RGBA32F colour attachments, a depth-stencil format)
  // and the options; builds the pipelines and the G-buffer.
  DeferredRenderer(const gpu::Context& ctx, const DeferredOptions& options);

  [[nodiscard]] const DeferredOptions& options() const { return options_; }
  [[nodiscard]] VkFormat depth_stencil_format() const { return depth_stencil_.format(); }
  // Device memory of the G-buffer and its depth-stencil image.
  [[nodiscard]] VkDeviceSize gbuffer_bytes() const;

  // Starts frame slot `slot` (< frames_in_flight): the GPU has finished the work last recorded
  // with it. Forgets the previous frame's draws.
  void begin_frame(std::uint32_t slot);
  // Outside any rendering: starts the G-buffer pass (clears it; waits for the previous resolve's reads).
  void begin_geometry(VkCommandBuffer cmd);
  // Inside the G-buffer pass: rasterises the mesh; its pixels will be shaded with this material.
  // A triplanar mesh (MeshGpu::triplanar) stores the triplanar G-buffer layout (render_gbuffer.h)
  // and is resolved with the three blended projections (pipelines built at its first draw; the
  // benchmark's profiles do not apply to it).
  // The resolve is specialised for the material's component count and layer split (images, K): the
  // first draw of a layout not drawn before builds that pipeline (on lavapipe an LLVM compile of 0.1-0.4 s).
  void draw_mesh(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh, const DrawParams& params);
  // Ends the G-buffer pass and makes it readable by the resolve.
  void end_geometry(VkCommandBuffer cmd);
  // Outside any rendering: renders into `target` (a view of an image of color_format and the
  // G-buffer's size, in COLOR_ATTACHMENT_OPTIMAL layout): cleared to `clear` when given, else
  // loaded; every draw of the frame shaded where it is in front. Leaves the image in that layout.
  void resolve(VkCommandBuffer cmd, VkImageView target, const std::array<float, 4>* clear = nullptr);

 private:
  struct Draw {
    gpu::DescriptorSet* set;
    const gpu::GraphicsPipeline* resolve;
    std::uint32_t stencil;
  };
  // The resolve pipeline specialised for C components, the layer split, a small light count and
  // the mapping (a triplanar mesh's G-buffer layout; built at the first draw that needs it).
  const gpu::GraphicsPipeline& resolve_pipeline(const MaterialGpu& material, std::size_t lights, bool triplanar);
  const gpu::Context* ctx_;
  DeferredOptions options_;
  std::uint32_t gbuffer_layers_ = 0;
  gpu::GraphicsPipeline geometry_pipeline_;
  gpu::GraphicsPipelineDesc geometry_triplanar_desc_;
  gpu::GraphicsPipeline geometry_triplanar_pipeline_;  // built at the first triplanar draw
  gpu::GraphicsPipelineDesc resolve_desc_;
  // (C, images, K, lights when specialised, triplanar)
  std::map<std::tuple<int, std::uint32_t, std::uint32_t, std::uint32_t, bool>, gpu::GraphicsPipeline>
      resolve_pipelines_;
  gpu::Sampler layer_sampler_;
  gpu::Sampler lookup_sampler_;
  gpu::Sampler gbuffer_sampler_;
  gpu::Image2D gbuffer_;
  std::vector<gpu::UniqueImageView> gbuffer_layer_views_;
  gpu::Image2D depth_stencil_;
  DrawSlots slots_;
  std::vector<Draw> draws_;
};

}  // namespace vkbtf::render
