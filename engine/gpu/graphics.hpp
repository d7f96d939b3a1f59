// Graphics pipelines for dynamic rendering (VkPipelineRenderingCreateInfo: colour and optional
// depth format, vertex input, one descriptor set, push constants) and RenderTarget, an offscreen
// colour (+ depth) pair that begins/ends rendering and reads its pixels back.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gpu/descriptors.hpp"
#include "gpu/handle.hpp"
#include "gpu/image.hpp"
#include "gpu/pipeline.hpp"

namespace vkbtf::gpu {

class Context;

struct VertexInput {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
};

struct GraphicsPipelineDesc {
  std::span<const std::uint32_t> vertex_spirv;
  std::span<const std::uint32_t> fragment_spirv;
  std::vector<DescriptorBinding> bindings;  // set 0, visible to vertex and fragment stages
  std::uint32_t push_constant_size = 0;     // visible to vertex and fragment stages
  VertexInput vertex_input;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;  // VK_FORMAT_UNDEFINED: no colour attachment
  std::uint32_t color_attachment_count = 1;          // attachments of color_format (0 as UNDEFINED)
  VkFormat depth_format = VK_FORMAT_UNDEFINED;       // VK_FORMAT_UNDEFINED: no depth attachment;
                                                     // a format with stencil is also the stencil attachment
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  bool depth_test = true;  // when there is a depth attachment
  bool depth_write = true;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  // Stencil test (depth_format with stencil): compare against the dynamic reference
  // (vkCmdSetStencilReference), `stencil_pass_op` where the stencil and depth tests pass.
  bool stencil_test = false;
  VkCompareOp stencil_compare = VK_COMPARE_OP_ALWAYS;
  VkStencilOp stencil_pass_op = VK_STENCIL_OP_KEEP;
  bool alpha_blend = false;                                // src_alpha, one_minus_src_alpha
  std::vector<SpecializationConstant> fragment_constants;  // of the fragment stage
  VkPipelineCache cache = VK_NULL_HANDLE;                  // optional; the caller keeps it alive during creation
  std::string debug_name;
};

// Viewport and scissor are dynamic state (RenderTarget::begin sets them to the whole target), and
// with the stencil test its reference.
class GraphicsPipeline : public Pipeline {
 public:
  GraphicsPipeline() = default;
  GraphicsPipeline(const Context& ctx, const GraphicsPipelineDesc& desc);
};

class RenderTarget {
 public:
  RenderTarget() = default;
  // The colour image is also sampled-capable; depth_format VK_FORMAT_UNDEFINED gives no depth.
  RenderTarget(const Context& ctx, std::uint32_t width, std::uint32_t height,
               VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM, VkFormat depth_format = VK_FORMAT_D32_SFLOAT,
               const std::string& debug_name = {});

  [[nodiscard]] std::uint32_t width() const { return color_.width(); }
  [[nodiscard]] std::uint32_t height() const { return color_.height(); }
  [[nodiscard]] Image2D& color() { return color_; }
  [[nodiscard]] bool has_depth() const { return depth_.handle() != VK_NULL_HANDLE; }
  [[nodiscard]] Image2D& depth() { return depth_; }

  // Moves the attachments to attachment layouts (discarding old contents), begins dynamic
  // rendering with clears, and sets viewport and scissor to the whole target.
  void begin(VkCommandBuffer cmd, const std::array<float, 4>& clear_color, float clear_depth = 1.0f);
  void end(VkCommandBuffer cmd);
  // Tightly packed colour texels (row 0 at the top) after all submitted work.
  [[nodiscard]] std::vector<std::byte> readback_color(const Context& ctx) { return readback_image(ctx, color_, 0, 0); }
  [[nodiscard]] std::vector<std::byte> readback_depth(const Context& ctx) { return readback_image(ctx, depth_, 0, 0); }

 private:
  Image2D color_;
  Image2D depth_;
};

}  // namespace vkbtf::gpu
