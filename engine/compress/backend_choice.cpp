// The backend of the PCA (docs/design.md §4): what was asked for, or under `auto` the compute
// shaders on a hardware GPU and the CPU kernels where the device is a software implementation (a
// CPU device such as lavapipe runs the shaders on the same cores, slower than the CPU kernels).
#include "compress/pca_kernels.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"

namespace vkbtf {
namespace {

const char* device_type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "an integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "a discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "a virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "a software implementation on the CPU (VK_PHYSICAL_DEVICE_TYPE_CPU)";
    default: return "a device of another type";
  }
}

}  // namespace

BackendChoice choose_backend(Backend requested, const gpu::Context* device, const std::string& device_error) {
  if (requested == Backend::Cpu) return {Backend::Cpu, "requested (--backend cpu)"};
  if (requested == Backend::Gpu) {
    VKBTF_CHECK(device, "the GPU backend needs a Vulkan device: " << device_error);
    return {Backend::Gpu, "requested (--backend gpu) on '" + device->device_name() + "'"};
  }
  if (!device) return {Backend::Cpu, "auto: no Vulkan device could be opened (" + device_error + ")"};
  const VkPhysicalDeviceType type = device->properties().deviceType;
  const std::string what = "auto: '" + device->device_name() + "' is " + device_type_name(type);
  if (type == VK_PHYSICAL_DEVICE_TYPE_CPU) return {Backend::Cpu, what + ", so the CPU kernels run"};
  return {Backend::Gpu, what + ", so the compute shaders run"};
}

}  // namespace vkbtf

namespace vkbtf::pca_detail {

BackendChoice resolve_backend(const CompressOptions& options, std::unique_ptr<gpu::Context>& owned,
                              gpu::Context*& device) {
  device = options.gpu_context;
  std::string error;
  if (options.backend != Backend::Cpu && !device) {
    try {
      owned = gpu::Context::create();
      device = owned.get();
    } catch (const Error& e) {
      error = e.what();
    }
  }
  return choose_backend(options.backend, device, error);
}

}  // namespace vkbtf::pca_detail
