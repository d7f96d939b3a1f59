// The backend choice (docs/design.md §7): what was asked for, or under `auto` the compute shaders
// on a hardware GPU and the CPU kernels where the device is a software implementation (a CPU
// device such as lavapipe runs the shaders on the same cores, slower than the CPU kernels).
#include "gpu/compute_backend.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace vkbtf::gpu {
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

std::string to_string(ComputeBackend backend) {
  switch (backend) {
    case ComputeBackend::Gpu: return "gpu";
    case ComputeBackend::Cpu: return "cpu";
    default: return "auto";
  }
}

ComputeBackend compute_backend_from_string(const std::string& name) {
  if (name == "gpu") return ComputeBackend::Gpu;
  if (name == "cpu") return ComputeBackend::Cpu;
  if (name == "auto") return ComputeBackend::Auto;
  throw Error("backend must be auto, gpu or cpu, not '" + name + "'");
}

BackendChoice choose_backend(ComputeBackend requested, const Context* device, const std::string& device_error) {
  if (requested == ComputeBackend::Cpu) return {ComputeBackend::Cpu, "requested (--backend cpu)"};
  if (requested == ComputeBackend::Gpu) {
    VKBTF_CHECK(device, "the GPU backend needs a Vulkan device: " << device_error);
    return {ComputeBackend::Gpu, "requested (--backend gpu) on '" + device->device_name() + "'"};
  }
  if (!device) return {ComputeBackend::Cpu, "auto: no Vulkan device could be opened (" + device_error + ")"};
  const VkPhysicalDeviceType type = device->properties().deviceType;
  const std::string what = "auto: '" + device->device_name() + "' is " + device_type_name(type);
  if (type == VK_PHYSICAL_DEVICE_TYPE_CPU) return {ComputeBackend::Cpu, what + ", so the CPU kernels run"};
  return {ComputeBackend::Gpu, what + ", so the compute shaders run"};
}

ResolvedBackend::ResolvedBackend() = default;
ResolvedBackend::ResolvedBackend(ResolvedBackend&&) noexcept = default;
ResolvedBackend& ResolvedBackend::operator=(ResolvedBackend&&) noexcept = default;
ResolvedBackend::~ResolvedBackend() = default;

ResolvedBackend resolve(ComputeBackend requested, Context* device) {
  ResolvedBackend r;
  r.device = device;
  std::string error;
  if (requested != ComputeBackend::Cpu && !device) {
    try {
      r.owned = Context::create();
      r.device = r.owned.get();
    } catch (const Error& e) {
      error = e.what();
    }
  }
  r.choice = choose_backend(requested, r.device, error);
  return r;
}

}  // namespace vkbtf::gpu
