// Memory-type selection and Allocation.
#include "gpu/memory.hpp"

#include <algorithm>
#include <atomic>
#include <utility>

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {
namespace {
std::atomic<VkDeviceSize> g_staging_chunk{VkDeviceSize{64} << 20};
std::atomic<std::uint64_t> g_live_count{0};
std::atomic<std::uint64_t> g_live_bytes{0};

void count_freed(const UniqueMemory& memory, VkDeviceSize size) {
  if (!memory) return;
  g_live_count.fetch_sub(1);
  g_live_bytes.fetch_sub(size);
}
}  // namespace

LiveAllocations live_allocations() { return {g_live_count.load(), g_live_bytes.load()}; }

VkDeviceSize staging_chunk_bytes() { return g_staging_chunk.load(); }

void set_staging_chunk_bytes(VkDeviceSize bytes) {
  VKBTF_CHECK(bytes >= 256, "staging chunk of " << bytes << " bytes is too small (at least 256)");
  g_staging_chunk.store(bytes);
}

std::uint32_t find_memory_type(const VkPhysicalDeviceMemoryProperties& props, std::uint32_t type_bits,
                               VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                               VkMemoryPropertyFlags avoided) {
  auto search = [&](VkMemoryPropertyFlags need, VkMemoryPropertyFlags avoid) -> int {
    for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i) {
      const VkMemoryPropertyFlags f = props.memoryTypes[i].propertyFlags;
      if ((type_bits & (1u << i)) && (f & need) == need && (f & avoid) == 0) return static_cast<int>(i);
    }
    return -1;
  };
  int found = search(required | preferred, avoided);
  if (found < 0) found = search(required | preferred, 0);
  if (found < 0) found = search(required, 0);
  VKBTF_CHECK(found >= 0,
              "Vulkan: no memory type with flags 0x" << std::hex << required << " among types 0x" << type_bits);
  return static_cast<std::uint32_t>(found);
}

std::uint32_t select_memory_type(const Context& ctx, std::uint32_t type_bits, MemoryUse use) {
  const auto& props = ctx.memory_properties();
  switch (use) {
    case MemoryUse::GpuOnly:
      return find_memory_type(props, type_bits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    case MemoryUse::Upload:
      return find_memory_type(props, type_bits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                              VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    case MemoryUse::Readback:
      return find_memory_type(props, type_bits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                              VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  }
  return find_memory_type(props, type_bits, 0, 0);
}

Allocation::Allocation(const Context& ctx, const VkMemoryRequirements& requirements, MemoryUse use,
                       const std::string& what) {
  VKBTF_CHECK(requirements.size <= ctx.properties11().maxMemoryAllocationSize,
              what << ": " << requirements.size << " bytes exceed the device's maxMemoryAllocationSize ("
                   << ctx.properties11().maxMemoryAllocationSize << ")");
  const std::uint32_t type = select_memory_type(ctx, requirements.memoryTypeBits, use);
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkAllocateMemory(ctx.device(), &info, nullptr, &memory),
                 what << ": cannot allocate " << requirements.size << " bytes of GPU memory");
  memory_ = UniqueMemory(ctx.device(), memory);
  size_ = requirements.size;
  flags_ = ctx.memory_properties().memoryTypes[type].propertyFlags;
  atom_ = std::max<VkDeviceSize>(1, ctx.limits().nonCoherentAtomSize);
  if (use != MemoryUse::GpuOnly && (flags_ & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT))
    VKBTF_VK_CHECK(vkMapMemory(ctx.device(), memory, 0, VK_WHOLE_SIZE, 0, &mapped_), what << ": cannot map memory");
  ctx.set_debug_name(memory, VK_OBJECT_TYPE_DEVICE_MEMORY, what);
  g_live_count.fetch_add(1);  // last: a throw above frees the memory through memory_ uncounted
  g_live_bytes.fetch_add(size_);
}

Allocation::~Allocation() { count_freed(memory_, size_); }

Allocation::Allocation(Allocation&& other) noexcept
    : memory_(std::move(other.memory_)),
      mapped_(std::exchange(other.mapped_, nullptr)),
      flags_(other.flags_),
      size_(std::exchange(other.size_, 0)),
      atom_(other.atom_) {}

Allocation& Allocation::operator=(Allocation&& other) noexcept {
  if (this != &other) {
    count_freed(memory_, size_);
    memory_ = std::move(other.memory_);  // freeing mapped memory unmaps it
    mapped_ = std::exchange(other.mapped_, nullptr);
    flags_ = other.flags_;
    size_ = std::exchange(other.size_, 0);
    atom_ = other.atom_;
  }
  return *this;
}

MappedRange atom_aligned_range(VkDeviceSize offset, VkDeviceSize size, VkDeviceSize atom,
                               VkDeviceSize allocation_size) {
  const VkDeviceSize end = size == VK_WHOLE_SIZE ? allocation_size : std::min(allocation_size, offset + size);
  MappedRange r;
  r.offset = offset / atom * atom;
  const VkDeviceSize rounded_end = (end + atom - 1) / atom * atom;
  r.size = rounded_end >= allocation_size ? VK_WHOLE_SIZE : rounded_end - r.offset;
  return r;
}

VkMappedMemoryRange Allocation::vk_range(VkDeviceSize offset, VkDeviceSize size) const {
  const MappedRange r = atom_aligned_range(offset, size, atom_, size_);
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_.get();
  range.offset = r.offset;
  range.size = r.size;
  return range;
}

void Allocation::flush(VkDeviceSize offset, VkDeviceSize size) const {
  if (mapped_ == nullptr || host_coherent()) return;
  const VkMappedMemoryRange range = vk_range(offset, size);
  VKBTF_VK_CHECK(vkFlushMappedMemoryRanges(memory_.device(), 1, &range), "Vulkan: flushing mapped memory failed");
}

void Allocation::invalidate(VkDeviceSize offset, VkDeviceSize size) const {
  if (mapped_ == nullptr || host_coherent()) return;
  const VkMappedMemoryRange range = vk_range(offset, size);
  VKBTF_VK_CHECK(vkInvalidateMappedMemoryRanges(memory_.device(), 1, &range),
                 "Vulkan: invalidating mapped memory failed");
}

}  // namespace vkbtf::gpu
