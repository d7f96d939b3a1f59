// Compute pipelines from embedded SPIR-V (one descriptor set, push constants, specialisation
// constants), the shader-module and pipeline-layout functions shared with graphics pipelines, and
// dispatch over 2D grids of work groups (at most 65535 groups per dimension).
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gpu/descriptors.hpp"
#include "gpu/handle.hpp"

namespace vkbtf::gpu {

class Context;

// A 32-bit specialisation constant (int, uint, float bits or VkBool32) for constant_id = id.
struct SpecializationConstant {
  std::uint32_t id = 0;
  std::uint32_t value = 0;
};

// The VkSpecializationInfo of a list of constants (pointing into this object: keep it alive and
// unmoved while the pipeline is created); info() is nullptr for an empty list.
class SpecializationData {
 public:
  explicit SpecializationData(const std::vector<SpecializationConstant>& constants);
  SpecializationData(const SpecializationData&) = delete;
  SpecializationData& operator=(const SpecializationData&) = delete;
  [[nodiscard]] const VkSpecializationInfo* info() const { return entries_.empty() ? nullptr : &info_; }

 private:
  std::vector<VkSpecializationMapEntry> entries_;
  std::vector<std::uint32_t> values_;
  VkSpecializationInfo info_{};
};

[[nodiscard]] UniqueShaderModule create_shader_module(const Context& ctx, std::span<const std::uint32_t> spirv,
                                                      const std::string& debug_name);
// A layout with the set (may be VK_NULL_HANDLE for none) and one push-constant range of push_size
// bytes (0 for none) visible to push_stages. Checks push_size against maxPushConstantsSize.
[[nodiscard]] UniquePipelineLayout create_pipeline_layout(const Context& ctx, VkDescriptorSetLayout set,
                                                          std::uint32_t push_size, VkShaderStageFlags push_stages);

// What compute and graphics pipelines share: the set-0 layout, the pipeline layout with one
// push-constant range, binding and pushing (the size is checked against the layout's range).
class Pipeline {
 public:
  [[nodiscard]] VkPipeline handle() const { return pipeline_.get(); }
  [[nodiscard]] VkPipelineLayout layout() const { return layout_.get(); }
  [[nodiscard]] const DescriptorSetLayout& set_layout() const { return set_layout_; }
  [[nodiscard]] std::uint32_t push_constant_size() const { return push_size_; }

  // A fresh set 0 for this pipeline (throws if the pipeline has no bindings).
  [[nodiscard]] DescriptorSet make_descriptor_set(const Context& ctx) const { return DescriptorSet(ctx, set_layout_); }
  void bind(VkCommandBuffer cmd) const;
  void bind(VkCommandBuffer cmd, const DescriptorSet& set) const;
  // Push constants; size must equal push_constant_size().
  void push(VkCommandBuffer cmd, const void* data, std::uint32_t size) const;
  template <typename T>
  void push(VkCommandBuffer cmd, const T& value) const {
    push(cmd, &value, static_cast<std::uint32_t>(sizeof(T)));
  }

 protected:
  Pipeline() = default;
  Pipeline(VkPipelineBindPoint bind_point, VkShaderStageFlags push_stages, std::uint32_t push_size, std::string name)
      : bind_point_(bind_point), push_stages_(push_stages), push_size_(push_size), name_(std::move(name)) {}

  DescriptorSetLayout set_layout_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;
  VkPipelineBindPoint bind_point_ = VK_PIPELINE_BIND_POINT_COMPUTE;
  VkShaderStageFlags push_stages_ = 0;
  std::uint32_t push_size_ = 0;
  std::string name_;
};

class ComputePipeline : public Pipeline {
 public:
  ComputePipeline() = default;
  ComputePipeline(const Context& ctx, std::span<const std::uint32_t> spirv, std::vector<DescriptorBinding> bindings,
                  std::uint32_t push_constant_size, const std::string& debug_name = {},
                  const std::vector<SpecializationConstant>& constants = {});
};

struct GroupGrid {
  std::uint32_t x = 1;
  std::uint32_t y = 1;
  std::uint32_t z = 1;
};

// ceil(items / local_size).
[[nodiscard]] std::uint64_t groups_for(std::uint64_t items, std::uint32_t local_size);
// A grid with x * y >= groups, x and y <= max_per_dimension, as little spare as possible. Shaders
// compute the linear group as gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x (see
// shaders/include/dispatch_grid.h) and skip groups past the end. Throws if groups > max^2.
[[nodiscard]] GroupGrid group_grid(std::uint64_t groups, std::uint32_t max_per_dimension = 65535);
// vkCmdDispatch over group_grid(groups).
void dispatch_groups(VkCommandBuffer cmd, std::uint64_t groups);
// dispatch_groups(groups_for(items, local_size)).
void dispatch_items(VkCommandBuffer cmd, std::uint64_t items, std::uint32_t local_size);

}  // namespace vkbtf::gpu
