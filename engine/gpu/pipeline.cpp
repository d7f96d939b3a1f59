// Compute pipelines, shader modules, pipeline layouts and 2D dispatch grids.
#include "gpu/pipeline.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {

SpecializationData::SpecializationData(const std::vector<SpecializationConstant>& constants) {
  for (const SpecializationConstant& c : constants) {
    entries_.push_back(
        {c.id, static_cast<std::uint32_t>(values_.size() * sizeof(std::uint32_t)), sizeof(std::uint32_t)});
    values_.push_back(c.value);
  }
  info_.mapEntryCount = static_cast<std::uint32_t>(entries_.size());
  info_.pMapEntries = entries_.data();
  info_.dataSize = values_.size() * sizeof(std::uint32_t);
  info_.pData = values_.data();
}

UniqueShaderModule create_shader_module(const Context& ctx, std::span<const std::uint32_t> spirv,
                                        const std::string& debug_name) {
  VKBTF_CHECK(!spirv.empty() && spirv[0] == 0x07230203u, "shader '" << debug_name << "': not SPIR-V");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module),
                 "shader '" << debug_name << "': cannot create");
  ctx.set_debug_name(module, VK_OBJECT_TYPE_SHADER_MODULE, debug_name);
  return UniqueShaderModule(ctx.device(), module);
}

UniquePipelineLayout create_pipeline_layout(const Context& ctx, VkDescriptorSetLayout set, std::uint32_t push_size,
                                            VkShaderStageFlags push_stages) {
  VKBTF_CHECK(push_size % 4 == 0 && push_size <= ctx.limits().maxPushConstantsSize,
              "push constants of " << push_size << " bytes: must be a multiple of 4 and at most maxPushConstantsSize ("
                                   << ctx.limits().maxPushConstantsSize << ")");
  VkPushConstantRange range{push_stages, 0, push_size};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = set != VK_NULL_HANDLE ? 1 : 0;
  info.pSetLayouts = &set;
  info.pushConstantRangeCount = push_size > 0 ? 1 : 0;
  info.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreatePipelineLayout(ctx.device(), &info, nullptr, &layout),
                 "Vulkan: cannot create a pipeline layout");
  return UniquePipelineLayout(ctx.device(), layout);
}

ComputePipeline::ComputePipeline(const Context& ctx, std::span<const std::uint32_t> spirv,
                                 std::vector<DescriptorBinding> bindings, std::uint32_t push_constant_size,
                                 const std::string& debug_name, const std::vector<SpecializationConstant>& constants)
    : Pipeline(VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT, push_constant_size, debug_name) {
  const bool has_set = !bindings.empty();
  set_layout_ = DescriptorSetLayout(ctx, std::move(bindings), VK_SHADER_STAGE_COMPUTE_BIT);
  layout_ = create_pipeline_layout(ctx, has_set ? set_layout_.handle() : VK_NULL_HANDLE, push_constant_size,
                                   VK_SHADER_STAGE_COMPUTE_BIT);
  const UniqueShaderModule module = create_shader_module(ctx, spirv, debug_name);

  const SpecializationData spec(constants);

  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module.get();
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = spec.info();
  info.layout = layout_.get();
  VkPipeline pipeline = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
                 "compute pipeline '" << debug_name << "': cannot create");
  pipeline_ = UniquePipeline(ctx.device(), pipeline);
  ctx.set_debug_name(pipeline, VK_OBJECT_TYPE_PIPELINE, debug_name);
}

void Pipeline::bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, bind_point_, pipeline_.get()); }

void Pipeline::bind(VkCommandBuffer cmd, const DescriptorSet& set) const {
  bind(cmd);
  const VkDescriptorSet handle = set.handle();
  vkCmdBindDescriptorSets(cmd, bind_point_, layout_.get(), 0, 1, &handle, 0, nullptr);
}

void Pipeline::push(VkCommandBuffer cmd, const void* data, std::uint32_t size) const {
  VKBTF_CHECK(size == push_size_, (bind_point_ == VK_PIPELINE_BIND_POINT_COMPUTE ? "compute" : "graphics")
                                      << " pipeline '" << name_ << "': pushed " << size << " bytes, its layout has "
                                      << push_size_);
  vkCmdPushConstants(cmd, layout_.get(), push_stages_, 0, size, data);
}

std::uint64_t groups_for(std::uint64_t items, std::uint32_t local_size) {
  VKBTF_CHECK(local_size > 0, "groups_for: local size is zero");
  return (items + local_size - 1) / local_size;
}

GroupGrid group_grid(std::uint64_t groups, std::uint32_t max_per_dimension) {
  VKBTF_CHECK(max_per_dimension > 0, "group_grid: zero groups per dimension allowed");
  const std::uint64_t max = max_per_dimension;
  VKBTF_CHECK(groups <= max * max, "dispatch of " << groups << " work groups exceeds " << max << " x " << max);
  GroupGrid g;
  if (groups <= max) {
    g.x = static_cast<std::uint32_t>(groups);
    return g;
  }
  const std::uint64_t rows = (groups + max - 1) / max;
  g.y = static_cast<std::uint32_t>(rows);
  g.x = static_cast<std::uint32_t>((groups + rows - 1) / rows);
  return g;
}

void dispatch_groups(VkCommandBuffer cmd, std::uint64_t groups) {
  if (groups == 0) return;
  const GroupGrid g = group_grid(groups);
  vkCmdDispatch(cmd, g.x, g.y, g.z);
}

void dispatch_items(VkCommandBuffer cmd, std::uint64_t items, std::uint32_t local_size) {
  dispatch_groups(cmd, groups_for(items, local_size));
}

}  // namespace vkbtf::gpu
