// The sample host's own Vulkan objects, made without vkbtf: instance (with the validation layer
// and a message counter when VKBTF_VALIDATION=1), the first Vulkan 1.3 device with a
// graphics+compute queue, a logical device with the features vkbtf needs, and images with memory.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>

namespace host {

class HostDevice {
 public:
  // Validation messages (also those of device and instance destruction) are counted in `messages`,
  // which must outlive the HostDevice. Throws std::runtime_error.
  explicit HostDevice(std::atomic<std::uint64_t>& messages);
  ~HostDevice();
  HostDevice(const HostDevice&) = delete;
  HostDevice& operator=(const HostDevice&) = delete;

  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  bool validation = false;
  bool debug_utils = false;
  VkPhysicalDeviceVulkan12Features enabled12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features enabled13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};

 private:
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

// An image and its memory (device-local) and a view.
struct HostImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  void destroy(VkDevice device);
};
HostImage create_host_image(const HostDevice& d, std::uint32_t width, std::uint32_t height, VkFormat format,
                            VkImageUsageFlags usage, VkImageAspectFlags aspect);

// A host-visible, coherent buffer for reading an image back.
struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  void destroy(VkDevice device);
};
HostBuffer create_readback_buffer(const HostDevice& d, VkDeviceSize size);

void check(VkResult result, const char* what);  // throws std::runtime_error naming `what`

}  // namespace host
