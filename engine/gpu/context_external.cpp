// Context::adopt: the engine on a device the host created and keeps owning (the embedding case).
#include <cstring>

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace vkbtf::gpu {

std::unique_ptr<Context> Context::adopt(const ExternalDevice& host) {
  VKBTF_CHECK(
      host.instance != VK_NULL_HANDLE && host.physical_device != VK_NULL_HANDLE && host.device != VK_NULL_HANDLE,
      "Context::adopt: the host's instance, physical device and device must all be given");
  std::unique_ptr<Context> ctx(new Context());
  ctx->owns_device_ = false;
  ctx->instance_ = host.instance;
  ctx->physical_device_ = host.physical_device;
  ctx->device_ = host.device;
  ctx->queue_family_ = host.queue_family_index;
  ctx->queue_index_ = host.queue_index;

  VkPhysicalDeviceProperties p{};
  vkGetPhysicalDeviceProperties(host.physical_device, &p);
  VKBTF_CHECK(p.apiVersion >= VK_API_VERSION_1_3, p.deviceName << ": the host's device offers no Vulkan 1.3");
  std::uint32_t nf = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(host.physical_device, &nf, nullptr);
  std::vector<VkQueueFamilyProperties> families(nf);
  vkGetPhysicalDeviceQueueFamilyProperties(host.physical_device, &nf, families.data());
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  VKBTF_CHECK(host.queue_family_index < nf && (families[host.queue_family_index].queueFlags & need) == need &&
                  host.queue_index < families[host.queue_family_index].queueCount,
              p.deviceName << ": queue " << host.queue_index << " of family " << host.queue_family_index
                           << " is not a graphics+compute queue");
  const VkPhysicalDeviceVulkan13Features& f13 = host.enabled_features13;
  VKBTF_CHECK(
      f13.dynamicRendering && f13.synchronization2 && f13.maintenance4,
      p.deviceName << ": the host must enable dynamicRendering, synchronization2 and maintenance4 (Vulkan 1.3)");

  ctx->query_device();
  ctx->features10_ = host.enabled_features;
  ctx->features12_ = host.enabled_features12;
  ctx->features12_.pNext = nullptr;
  ctx->features13_ = f13;
  ctx->features13_.pNext = nullptr;
  if (host.debug_utils_enabled)
    ctx->set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(host.instance, "vkSetDebugUtilsObjectNameEXT"));
  ctx->create_submit_objects();
  return ctx;
}

}  // namespace vkbtf::gpu
