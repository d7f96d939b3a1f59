// Context::device_report: the text of `vkbtf info --device`.
#include <sstream>

#include "gpu/context.hpp"

namespace vkbtf::gpu {
namespace {

const char* type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

const char* driver_id_name(VkDriverId id) {
  switch (id) {
    case VK_DRIVER_ID_AMD_PROPRIETARY: return "AMD proprietary";
    case VK_DRIVER_ID_AMD_OPEN_SOURCE: return "AMD open source";
    case VK_DRIVER_ID_MESA_RADV: return "Mesa RADV";
    case VK_DRIVER_ID_NVIDIA_PROPRIETARY: return "NVIDIA proprietary";
    case VK_DRIVER_ID_INTEL_PROPRIETARY_WINDOWS: return "Intel proprietary";
    case VK_DRIVER_ID_INTEL_OPEN_SOURCE_MESA: return "Mesa Intel";
    case VK_DRIVER_ID_MESA_LLVMPIPE: return "Mesa llvmpipe (lavapipe)";
    case VK_DRIVER_ID_MOLTENVK: return "MoltenVK";
    case VK_DRIVER_ID_MESA_TURNIP: return "Mesa Turnip";
    case VK_DRIVER_ID_MESA_NVK: return "Mesa NVK";
    default: return "other";
  }
}

std::string version_text(std::uint32_t v) {
  std::ostringstream s;
  s << VK_API_VERSION_MAJOR(v) << "." << VK_API_VERSION_MINOR(v) << "." << VK_API_VERSION_PATCH(v);
  return s.str();
}

std::string mib(VkDeviceSize bytes) {
  std::ostringstream s;
  s << bytes / (1024 * 1024) << " MiB";
  return s.str();
}

}  // namespace

std::string Context::device_report() const {
  const VkPhysicalDeviceLimits& l = properties_.limits;
  std::ostringstream r;
  r << "device: " << properties_.deviceName << " (" << type_name(properties_.deviceType) << ")\n"
    << "vendorID: 0x" << std::hex << properties_.vendorID << "  deviceID: 0x" << properties_.deviceID << std::dec
    << "\n"
    << "driver: " << driver_.driverName << " (" << driver_.driverInfo << ")\n"
    << "driverID: " << static_cast<int>(driver_.driverID) << " (" << driver_id_name(driver_.driverID) << ")\n"
    << "driverVersion: " << properties_.driverVersion << "\n"
    << "apiVersion: " << version_text(properties_.apiVersion) << "\n"
    << "validation: " << (validation_enabled() ? "on" : "off") << "\n"
    << "limits:\n"
    << "  maxImageArrayLayers: " << l.maxImageArrayLayers << "\n"
    << "  maxImageDimension2D: " << l.maxImageDimension2D << "\n"
    << "  maxTexelBufferElements: " << l.maxTexelBufferElements << "\n"
    << "  maxStorageBufferRange: " << l.maxStorageBufferRange << "\n"
    << "  maxUniformBufferRange: " << l.maxUniformBufferRange << "\n"
    << "  maxComputeSharedMemorySize: " << l.maxComputeSharedMemorySize << "\n"
    << "  maxComputeWorkGroupCount: " << l.maxComputeWorkGroupCount[0] << " x " << l.maxComputeWorkGroupCount[1]
    << " x " << l.maxComputeWorkGroupCount[2] << "\n"
    << "  maxComputeWorkGroupInvocations: " << l.maxComputeWorkGroupInvocations << "\n"
    << "  maxComputeWorkGroupSize: " << l.maxComputeWorkGroupSize[0] << " x " << l.maxComputeWorkGroupSize[1] << " x "
    << l.maxComputeWorkGroupSize[2] << "\n"
    << "  maxPushConstantsSize: " << l.maxPushConstantsSize << "\n"
    << "  maxBoundDescriptorSets: " << l.maxBoundDescriptorSets << "\n"
    << "  subgroupSize: " << props11_.subgroupSize << " (min " << props13_.minSubgroupSize << ", max "
    << props13_.maxSubgroupSize << ")\n"
    << "  timestampPeriod: " << l.timestampPeriod << " ns\n"
    << "  timestampValidBits: " << timestamp_valid_bits_ << "\n"
    << "  timestampComputeAndGraphics: " << (l.timestampComputeAndGraphics ? "yes" : "no") << "\n"
    << "  maxMemoryAllocationSize: " << props11_.maxMemoryAllocationSize << " ("
    << mib(props11_.maxMemoryAllocationSize) << ")\n"
    << "  maxBufferSize: " << props13_.maxBufferSize << "\n"
    << "  maxMemoryAllocationCount: " << l.maxMemoryAllocationCount << "\n"
    << "memory heaps:\n";
  for (std::uint32_t i = 0; i < memory_.memoryHeapCount; ++i) {
    const VkMemoryHeap& heap = memory_.memoryHeaps[i];
    r << "  heap " << i << ": " << mib(heap.size)
      << ((heap.flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) ? " device-local" : " host") << "\n";
  }
  r << "memory types:\n";
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags f = memory_.memoryTypes[i].propertyFlags;
    r << "  type " << i << ": heap " << memory_.memoryTypes[i].heapIndex
      << ((f & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) ? " device-local" : "")
      << ((f & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) ? " host-visible" : "")
      << ((f & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) ? " host-coherent" : "")
      << ((f & VK_MEMORY_PROPERTY_HOST_CACHED_BIT) ? " host-cached" : "")
      << ((f & VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT) ? " lazily-allocated" : "") << "\n";
  }
  return r.str();
}

}  // namespace vkbtf::gpu
