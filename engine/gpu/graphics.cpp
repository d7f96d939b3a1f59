// Graphics pipelines with dynamic rendering, and offscreen render targets.
#include "gpu/graphics.hpp"

#include "core/error.hpp"
#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/pipeline.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {
namespace {
constexpr VkShaderStageFlags kGraphicsStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
}

GraphicsPipeline::GraphicsPipeline(const Context& ctx, const GraphicsPipelineDesc& desc)
    : Pipeline(VK_PIPELINE_BIND_POINT_GRAPHICS, kGraphicsStages, desc.push_constant_size, desc.debug_name) {
  const bool has_set = !desc.bindings.empty();
  set_layout_ = DescriptorSetLayout(ctx, desc.bindings, kGraphicsStages);
  layout_ = create_pipeline_layout(ctx, has_set ? set_layout_.handle() : VK_NULL_HANDLE, desc.push_constant_size,
                                   kGraphicsStages);
  const UniqueShaderModule vert = create_shader_module(ctx, desc.vertex_spirv, desc.debug_name + " vertex");
  const UniqueShaderModule frag = create_shader_module(ctx, desc.fragment_spirv, desc.debug_name + " fragment");
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vert.get();
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = frag.get();
  stages[1].pName = "main";
  const SpecializationData spec(desc.fragment_constants);
  stages[1].pSpecializationInfo = spec.info();

  VkPipelineVertexInputStateCreateInfo vertex{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex.vertexBindingDescriptionCount = static_cast<std::uint32_t>(desc.vertex_input.bindings.size());
  vertex.pVertexBindingDescriptions = desc.vertex_input.bindings.data();
  vertex.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(desc.vertex_input.attributes.size());
  vertex.pVertexAttributeDescriptions = desc.vertex_input.attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = desc.topology;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = desc.polygon_mode;
  raster.cullMode = desc.cull_mode;
  raster.frontFace = desc.front_face;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  const bool has_depth = desc.depth_format != VK_FORMAT_UNDEFINED;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = has_depth && desc.depth_test;
  depth.depthWriteEnable = has_depth && desc.depth_write;
  depth.depthCompareOp = desc.depth_compare;
  const bool has_stencil = has_depth && has_stencil_aspect(desc.depth_format);
  VKBTF_CHECK(!desc.stencil_test || has_stencil,
              "graphics pipeline '" << desc.debug_name << "': stencil test without a stencil format");
  depth.stencilTestEnable = desc.stencil_test ? VK_TRUE : VK_FALSE;
  depth.front.compareOp = desc.stencil_compare;
  depth.front.passOp = desc.stencil_pass_op;
  depth.front.failOp = VK_STENCIL_OP_KEEP;
  depth.front.depthFailOp = VK_STENCIL_OP_KEEP;
  depth.front.compareMask = 0xff;
  depth.front.writeMask = desc.stencil_pass_op == VK_STENCIL_OP_KEEP ? 0u : 0xffu;
  depth.back = depth.front;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (desc.alpha_blend) {
    blend_attachment.blendEnable = VK_TRUE;
    blend_attachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend_attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend_attachment.colorBlendOp = VK_BLEND_OP_ADD;
    blend_attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend_attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend_attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  const std::uint32_t color_count = desc.color_format != VK_FORMAT_UNDEFINED ? desc.color_attachment_count : 0;
  const std::vector<VkPipelineColorBlendAttachmentState> blend_attachments(color_count, blend_attachment);
  const std::vector<VkFormat> color_formats(color_count, desc.color_format);
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = color_count;
  blend.pAttachments = blend_attachments.data();
  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                           VK_DYNAMIC_STATE_STENCIL_REFERENCE};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = desc.stencil_test ? 3 : 2;
  dynamic.pDynamicStates = dynamic_states;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = color_count;
  rendering.pColorAttachmentFormats = color_formats.data();
  rendering.depthAttachmentFormat = desc.depth_format;
  rendering.stencilAttachmentFormat = has_stencil ? desc.depth_format : VK_FORMAT_UNDEFINED;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertex;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout_.get();
  VkPipeline pipeline = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateGraphicsPipelines(ctx.device(), desc.cache, 1, &info, nullptr, &pipeline),
                 "graphics pipeline '" << desc.debug_name << "': cannot create");
  pipeline_ = UniquePipeline(ctx.device(), pipeline);
  ctx.set_debug_name(pipeline, VK_OBJECT_TYPE_PIPELINE, desc.debug_name);
}

RenderTarget::RenderTarget(const Context& ctx, std::uint32_t width, std::uint32_t height, VkFormat color_format,
                           VkFormat depth_format, const std::string& debug_name) {
  ImageDesc color;
  color.width = width;
  color.height = height;
  color.format = color_format;
  color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  color.debug_name = debug_name + " colour";
  color_ = Image2D(ctx, color);
  if (depth_format != VK_FORMAT_UNDEFINED) {
    VKBTF_CHECK(depth_format == VK_FORMAT_D32_SFLOAT || depth_format == VK_FORMAT_D16_UNORM,
                "render target '" << debug_name << "': depth format " << static_cast<int>(depth_format)
                                  << " is not a depth-only format (D32_SFLOAT or D16_UNORM)");
    ImageDesc depth = color;
    depth.format = depth_format;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth.debug_name = debug_name + " depth";
    depth_ = Image2D(ctx, depth);
  }
}

void RenderTarget::begin(VkCommandBuffer cmd, const std::array<float, 4>& clear_color, float clear_depth) {
  image_barrier(cmd, color_.handle(), color_.full_range(), VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  color_.set_layout(VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = color_.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{clear_color[0], clear_color[1], clear_color[2], clear_color[3]}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  if (has_depth()) {
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    image_barrier(cmd, depth_.handle(), depth_.full_range(), VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  VK_ACCESS_2_MEMORY_WRITE_BIT, tests,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    depth_.set_layout(VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    depth.imageView = depth_.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {clear_depth, 0};
  }
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = {{0, 0}, {width(), height()}};
  info.layerCount = 1;
  info.colorAttachmentCount = 1;
  info.pColorAttachments = &color;
  info.pDepthAttachment = has_depth() ? &depth : nullptr;
  vkCmdBeginRendering(cmd, &info);
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(width()), static_cast<float>(height()), 0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  const VkRect2D scissor{{0, 0}, {width(), height()}};
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void RenderTarget::end(VkCommandBuffer cmd) { vkCmdEndRendering(cmd); }

}  // namespace vkbtf::gpu
