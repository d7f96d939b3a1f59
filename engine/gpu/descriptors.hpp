// Descriptor sets: the binding list of one set, its layout, and DescriptorSet (a set with its own
// pool) whose writers check each binding's type before writing.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gpu/handle.hpp"

namespace vkbtf::gpu {

class Context;
class Buffer;
class BufferView;

struct DescriptorBinding {
  std::uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  std::uint32_t count = 1;  // array size in the shader
};

class DescriptorSetLayout {
 public:
  DescriptorSetLayout() = default;
  DescriptorSetLayout(const Context& ctx, std::vector<DescriptorBinding> bindings, VkShaderStageFlags stages);
  [[nodiscard]] VkDescriptorSetLayout handle() const { return layout_.get(); }
  [[nodiscard]] const std::vector<DescriptorBinding>& bindings() const { return bindings_; }

 private:
  UniqueDescriptorSetLayout layout_;
  std::vector<DescriptorBinding> bindings_;
};

// One descriptor set (set 0 of a pipeline) in a pool of its own. Writes take effect immediately
// (vkUpdateDescriptorSets); do not rewrite a set while the GPU uses it. Each writer throws
// vkbtf::Error if the binding is missing, of another type, or the element is out of range; buffer
// writers also check the offset alignment and the range against maxStorageBufferRange /
// maxUniformBufferRange (VK_WHOLE_SIZE means the rest of the buffer).
class DescriptorSet {
 public:
  DescriptorSet() = default;
  DescriptorSet(const Context& ctx, const DescriptorSetLayout& layout);
  DescriptorSet(DescriptorSet&& other) noexcept;
  DescriptorSet& operator=(DescriptorSet&& other) noexcept;
  ~DescriptorSet() = default;
  [[nodiscard]] VkDescriptorSet handle() const { return set_; }

  DescriptorSet& storage_buffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset = 0,
                                VkDeviceSize range = VK_WHOLE_SIZE, std::uint32_t element = 0);
  DescriptorSet& uniform_buffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset = 0,
                                VkDeviceSize range = VK_WHOLE_SIZE, std::uint32_t element = 0);
  DescriptorSet& uniform_texel_buffer(std::uint32_t binding, const BufferView& view, std::uint32_t element = 0);
  DescriptorSet& storage_texel_buffer(std::uint32_t binding, const BufferView& view, std::uint32_t element = 0);
  DescriptorSet& sampled_image(std::uint32_t binding, VkImageView view,
                               VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                               std::uint32_t element = 0);
  DescriptorSet& combined_image_sampler(std::uint32_t binding, VkImageView view, VkSampler sampler,
                                        VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                        std::uint32_t element = 0);
  DescriptorSet& sampler(std::uint32_t binding, VkSampler sampler, std::uint32_t element = 0);
  DescriptorSet& storage_image(std::uint32_t binding, VkImageView view, VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL,
                               std::uint32_t element = 0);

 private:
  void check(std::uint32_t binding, VkDescriptorType type, std::uint32_t element) const;
  void write_buffer(std::uint32_t binding, VkDescriptorType type, const Buffer& buffer, VkDeviceSize offset,
                    VkDeviceSize range, std::uint32_t element);
  void write_texel(std::uint32_t binding, VkDescriptorType type, const BufferView& view, std::uint32_t element);
  void write_image(std::uint32_t binding, VkDescriptorType type, VkImageView view, VkSampler sampler,
                   VkImageLayout layout, std::uint32_t element);

  VkDevice device_ = VK_NULL_HANDLE;
  VkDeviceSize max_storage_range_ = 0;
  VkDeviceSize max_uniform_range_ = 0;
  VkDeviceSize storage_alignment_ = 1;
  VkDeviceSize uniform_alignment_ = 1;
  UniqueDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  std::vector<DescriptorBinding> bindings_;
};

}  // namespace vkbtf::gpu
