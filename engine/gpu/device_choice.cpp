// Device choice by type preference or by the VKBTF_DEVICE override.
#include "gpu/device_choice.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "core/error.hpp"

namespace vkbtf::gpu {
namespace {

const char* type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

bool usable(const DeviceCandidate& c) { return c.api_version >= VK_API_VERSION_1_3 && c.graphics_compute_queue; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string listing(const std::vector<DeviceCandidate>& candidates) {
  std::ostringstream s;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const DeviceCandidate& c = candidates[i];
    s << (i ? "; " : "") << i << ": " << c.name << " (" << type_name(c.type) << ", Vulkan "
      << VK_API_VERSION_MAJOR(c.api_version) << "." << VK_API_VERSION_MINOR(c.api_version);
    if (c.api_version < VK_API_VERSION_1_3) s << ", too old";
    if (!c.graphics_compute_queue) s << ", no graphics+compute queue";
    s << ")";
  }
  return s.str();
}

}  // namespace

std::size_t choose_device(const std::vector<DeviceCandidate>& candidates, const std::string& override_text) {
  VKBTF_CHECK(!candidates.empty(), "Vulkan: no device found (is a Vulkan driver installed?)");
  if (override_text.empty()) {
    std::size_t best = candidates.size();
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (usable(candidates[i]) &&
          (best == candidates.size() || type_rank(candidates[i].type) < type_rank(candidates[best].type)))
        best = i;
    VKBTF_CHECK(best < candidates.size(),
                "Vulkan 1.3 is required, but no device offers it with a graphics+compute queue"
                    << " (devices: " << listing(candidates) << ")");
    return best;
  }
  std::size_t chosen = candidates.size();
  const bool is_index = std::all_of(override_text.begin(), override_text.end(),
                                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
  if (is_index) {
    const std::size_t index = override_text.size() > 9 ? candidates.size() : std::stoul(override_text);
    VKBTF_CHECK(index < candidates.size(), "VKBTF_DEVICE=" << override_text << ": no device with that index (devices: "
                                                           << listing(candidates) << ")");
    chosen = index;
  } else {
    const std::string want = lower(override_text);
    for (std::size_t i = 0; i < candidates.size() && chosen == candidates.size(); ++i)
      if (lower(candidates[i].name).find(want) != std::string::npos) chosen = i;
    VKBTF_CHECK(
        chosen < candidates.size(),
        "VKBTF_DEVICE=" << override_text << ": no device name contains it (devices: " << listing(candidates) << ")");
  }
  VKBTF_CHECK(usable(candidates[chosen]), "VKBTF_DEVICE=" << override_text << ": " << candidates[chosen].name
                                                          << " cannot be used (devices: " << listing(candidates)
                                                          << ")");
  return chosen;
}

}  // namespace vkbtf::gpu
