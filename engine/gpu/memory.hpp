// Device memory: memory-type selection by intended use, and Allocation, one VkDeviceMemory with a
// persistent mapping when host-visible and correct flush/invalidate for non-coherent memory; a
// process-wide count of the live allocations (for leak and soak checks).
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "gpu/handle.hpp"

namespace vkbtf::gpu {

class Context;

enum class MemoryUse {
  GpuOnly,   // device-local preferred, never mapped (so uploads always take the staging path)
  Upload,    // host writes, device reads: host-visible, coherent preferred
  Readback,  // device writes, host reads: host-visible, cached preferred
};

// The index of a memory type allowed by type_bits that has all `required` flags: first one that also
// has `preferred` and none of `avoided`, then one with `preferred`, then any. Throws vkbtf::Error if none.
[[nodiscard]] std::uint32_t find_memory_type(const VkPhysicalDeviceMemoryProperties& props, std::uint32_t type_bits,
                                             VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                             VkMemoryPropertyFlags avoided = 0);
[[nodiscard]] std::uint32_t select_memory_type(const Context& ctx, std::uint32_t type_bits, MemoryUse use);

// The range to flush or invalidate for bytes [offset, offset+size) of an allocation of
// allocation_size bytes: offset rounded down and end rounded up to `atom`; VK_WHOLE_SIZE when the
// rounded end reaches the end of the allocation. size may be VK_WHOLE_SIZE.
struct MappedRange {
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
};
[[nodiscard]] MappedRange atom_aligned_range(VkDeviceSize offset, VkDeviceSize size, VkDeviceSize atom,
                                             VkDeviceSize allocation_size);

// The largest staging buffer the upload/readback functions allocate at once (default 64 MiB); larger
// transfers go in pieces. Process-wide; lower it on memory-tight devices.
[[nodiscard]] VkDeviceSize staging_chunk_bytes();
void set_staging_chunk_bytes(VkDeviceSize bytes);

// The VkDeviceMemory objects made by Allocation that are alive now, in this process (all contexts).
struct LiveAllocations {
  std::uint64_t count = 0;
  std::uint64_t bytes = 0;
};
[[nodiscard]] LiveAllocations live_allocations();

class Allocation {
 public:
  Allocation() = default;
  // `what` names the owner in error messages and debug names.
  Allocation(const Context& ctx, const VkMemoryRequirements& requirements, MemoryUse use, const std::string& what);
  Allocation(Allocation&& other) noexcept;
  Allocation& operator=(Allocation&& other) noexcept;
  ~Allocation();

  [[nodiscard]] VkDeviceMemory memory() const { return memory_.get(); }
  [[nodiscard]] VkDeviceSize size() const { return size_; }
  [[nodiscard]] VkMemoryPropertyFlags flags() const { return flags_; }
  [[nodiscard]] bool host_visible() const { return mapped_ != nullptr; }  // mapped (never for GpuOnly)
  [[nodiscard]] bool host_coherent() const { return (flags_ & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0; }
  [[nodiscard]] void* mapped() const { return mapped_; }

  // Make host writes visible to the device / device writes visible to the host; no-ops when coherent.
  // Ranges are widened to nonCoherentAtomSize as Vulkan requires.
  void flush(VkDeviceSize offset, VkDeviceSize size) const;
  void invalidate(VkDeviceSize offset, VkDeviceSize size) const;

 private:
  [[nodiscard]] VkMappedMemoryRange vk_range(VkDeviceSize offset, VkDeviceSize size) const;
  UniqueMemory memory_;
  void* mapped_ = nullptr;
  VkMemoryPropertyFlags flags_ = 0;
  VkDeviceSize size_ = 0;
  VkDeviceSize atom_ = 1;
};

}  // namespace vkbtf::gpu
