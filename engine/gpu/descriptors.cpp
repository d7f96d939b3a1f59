// Descriptor-set layouts, per-set pools and checked descriptor writes.
#include "gpu/descriptors.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "core/error.hpp"
#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {
namespace {

const char* type_name(VkDescriptorType type) {
  switch (type) {
    case VK_DESCRIPTOR_TYPE_SAMPLER: return "sampler";
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER: return "combined image sampler";
    case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE: return "sampled image";
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE: return "storage image";
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER: return "uniform texel buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER: return "storage texel buffer";
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER: return "uniform buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER: return "storage buffer";
    default: return "other descriptor";
  }
}

}  // namespace

DescriptorSetLayout::DescriptorSetLayout(const Context& ctx, std::vector<DescriptorBinding> bindings,
                                         VkShaderStageFlags stages)
    : bindings_(std::move(bindings)) {
  std::vector<VkDescriptorSetLayoutBinding> vk;
  for (const DescriptorBinding& b : bindings_) {
    VKBTF_CHECK(b.count > 0, "descriptor binding " << b.binding << ": count is zero");
    VKBTF_CHECK(std::count_if(bindings_.begin(), bindings_.end(),
                              [&](const DescriptorBinding& o) { return o.binding == b.binding; }) == 1,
                "descriptor binding " << b.binding << " is listed twice");
    VkDescriptorSetLayoutBinding l{};
    l.binding = b.binding;
    l.descriptorType = b.type;
    l.descriptorCount = b.count;
    l.stageFlags = stages;
    vk.push_back(l);
  }
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = static_cast<std::uint32_t>(vk.size());
  info.pBindings = vk.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device(), &info, nullptr, &layout),
                 "Vulkan: cannot create a descriptor set layout");
  layout_ = UniqueDescriptorSetLayout(ctx.device(), layout);
}

DescriptorSet::DescriptorSet(const Context& ctx, const DescriptorSetLayout& layout)
    : device_(ctx.device()),
      max_storage_range_(ctx.limits().maxStorageBufferRange),
      max_uniform_range_(ctx.limits().maxUniformBufferRange),
      storage_alignment_(std::max<VkDeviceSize>(1, ctx.limits().minStorageBufferOffsetAlignment)),
      uniform_alignment_(std::max<VkDeviceSize>(1, ctx.limits().minUniformBufferOffsetAlignment)),
      bindings_(layout.bindings()) {
  VKBTF_CHECK(!bindings_.empty(), "descriptor set: the layout has no bindings");
  std::map<VkDescriptorType, std::uint32_t> per_type;
  for (const DescriptorBinding& b : bindings_) per_type[b.type] += b.count;
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, count] : per_type) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  pool_info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool),
                 "Vulkan: cannot create a descriptor pool");
  pool_ = UniqueDescriptorPool(device_, pool);
  const VkDescriptorSetLayout set_layout = layout.handle();
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &set_layout;
  VKBTF_VK_CHECK(vkAllocateDescriptorSets(device_, &alloc, &set_), "Vulkan: cannot allocate a descriptor set");
}

DescriptorSet::DescriptorSet(DescriptorSet&& other) noexcept
    : device_(other.device_),
      max_storage_range_(other.max_storage_range_),
      max_uniform_range_(other.max_uniform_range_),
      storage_alignment_(other.storage_alignment_),
      uniform_alignment_(other.uniform_alignment_),
      pool_(std::move(other.pool_)),
      set_(std::exchange(other.set_, VK_NULL_HANDLE)),
      bindings_(std::move(other.bindings_)) {}

DescriptorSet& DescriptorSet::operator=(DescriptorSet&& other) noexcept {
  if (this != &other) {
    device_ = other.device_;
    pool_ = std::move(other.pool_);  // destroying the old pool frees the old set
    set_ = std::exchange(other.set_, VK_NULL_HANDLE);
    max_storage_range_ = other.max_storage_range_;
    max_uniform_range_ = other.max_uniform_range_;
    storage_alignment_ = other.storage_alignment_;
    uniform_alignment_ = other.uniform_alignment_;
    bindings_ = std::move(other.bindings_);
  }
  return *this;
}

void DescriptorSet::check(std::uint32_t binding, VkDescriptorType type, std::uint32_t element) const {
  VKBTF_CHECK(set_ != VK_NULL_HANDLE, "descriptor set: written before it was created");
  auto it = std::find_if(bindings_.begin(), bindings_.end(),
                         [&](const DescriptorBinding& b) { return b.binding == binding; });
  VKBTF_CHECK(it != bindings_.end(), "descriptor set: no binding " << binding);
  VKBTF_CHECK(it->type == type, "descriptor set: binding " << binding << " is a " << type_name(it->type) << ", not a "
                                                           << type_name(type));
  VKBTF_CHECK(element < it->count, "descriptor set: binding " << binding << " has " << it->count
                                                              << " elements, element " << element << " asked for");
}

void DescriptorSet::write_buffer(std::uint32_t binding, VkDescriptorType type, const Buffer& buffer,
                                 VkDeviceSize offset, VkDeviceSize range, std::uint32_t element) {
  check(binding, type, element);
  const bool storage = type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  const VkDeviceSize align = storage ? storage_alignment_ : uniform_alignment_;
  const VkDeviceSize limit = storage ? max_storage_range_ : max_uniform_range_;
  VKBTF_CHECK(offset % align == 0 && offset < buffer.size(),
              "descriptor set: binding " << binding << ": offset " << offset << " is not a multiple of " << align
                                         << " inside the " << buffer.size() << "-byte buffer");
  const VkDeviceSize bytes = range == VK_WHOLE_SIZE ? buffer.size() - offset : range;
  VKBTF_CHECK(bytes <= buffer.size() - offset,
              "descriptor set: binding " << binding << ": range " << bytes << " runs past the end of the buffer");
  VKBTF_CHECK(bytes <= limit, "descriptor set: binding " << binding << ": " << bytes << " bytes exceed the device's max"
                                                         << (storage ? "Storage" : "Uniform") << "BufferRange ("
                                                         << limit << "); bind it in pieces or use a texel buffer");
  VkDescriptorBufferInfo info{buffer.handle(), offset, range};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.dstArrayElement = element;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pBufferInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &w, 0, nullptr);
}

void DescriptorSet::write_texel(std::uint32_t binding, VkDescriptorType type, const BufferView& view,
                                std::uint32_t element) {
  check(binding, type, element);
  const VkBufferView handle = view.handle();
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.dstArrayElement = element;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pTexelBufferView = &handle;
  vkUpdateDescriptorSets(device_, 1, &w, 0, nullptr);
}

void DescriptorSet::write_image(std::uint32_t binding, VkDescriptorType type, VkImageView view, VkSampler sampler,
                                VkImageLayout layout, std::uint32_t element) {
  check(binding, type, element);
  VkDescriptorImageInfo info{sampler, view, layout};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.dstArrayElement = element;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pImageInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &w, 0, nullptr);
}

DescriptorSet& DescriptorSet::storage_buffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset,
                                             VkDeviceSize range, std::uint32_t element) {
  write_buffer(binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer, offset, range, element);
  return *this;
}
DescriptorSet& DescriptorSet::uniform_buffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset,
                                             VkDeviceSize range, std::uint32_t element) {
  write_buffer(binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer, offset, range, element);
  return *this;
}
DescriptorSet& DescriptorSet::uniform_texel_buffer(std::uint32_t binding, const BufferView& view,
                                                   std::uint32_t element) {
  write_texel(binding, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, view, element);
  return *this;
}
DescriptorSet& DescriptorSet::storage_texel_buffer(std::uint32_t binding, const BufferView& view,
                                                   std::uint32_t element) {
  write_texel(binding, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, view, element);
  return *this;
}
DescriptorSet& DescriptorSet::sampled_image(std::uint32_t binding, VkImageView view, VkImageLayout layout,
                                            std::uint32_t element) {
  write_image(binding, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, view, VK_NULL_HANDLE, layout, element);
  return *this;
}
DescriptorSet& DescriptorSet::combined_image_sampler(std::uint32_t binding, VkImageView view, VkSampler sampler,
                                                     VkImageLayout layout, std::uint32_t element) {
  write_image(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, view, sampler, layout, element);
  return *this;
}
DescriptorSet& DescriptorSet::sampler(std::uint32_t binding, VkSampler sampler, std::uint32_t element) {
  write_image(binding, VK_DESCRIPTOR_TYPE_SAMPLER, VK_NULL_HANDLE, sampler, VK_IMAGE_LAYOUT_UNDEFINED, element);
  return *this;
}
DescriptorSet& DescriptorSet::storage_image(std::uint32_t binding, VkImageView view, VkImageLayout layout,
                                            std::uint32_t element) {
  write_image(binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, view, VK_NULL_HANDLE, layout, element);
  return *this;
}

}  // namespace vkbtf::gpu
