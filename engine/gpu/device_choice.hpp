// Choosing the physical device: discrete, then integrated, then virtual, then CPU (lavapipe),
// among devices with Vulkan 1.3 and a graphics+compute queue; or the one VKBTF_DEVICE names.
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vkbtf::gpu {

struct DeviceCandidate {
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  std::uint32_t api_version = 0;
  bool graphics_compute_queue = false;
};

// The index of the device to use. `override_text` empty: the best usable one by type (first of
// equals); all digits: that index; otherwise the first whose name contains it, ignoring case.
// Throws vkbtf::Error naming the override and listing every candidate when nothing fits.
[[nodiscard]] std::size_t choose_device(const std::vector<DeviceCandidate>& candidates,
                                        const std::string& override_text);

}  // namespace vkbtf::gpu
