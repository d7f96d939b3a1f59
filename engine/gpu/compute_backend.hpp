// The choice between a stage's compute shaders and its CPU kernels (docs/design.md §7): one enum
// for every stage that has both (compression, synthesis, the generator) and one meaning of `auto`.
#pragma once
#include <memory>
#include <string>

namespace vkbtf::gpu {

class Context;

// Auto: the compute shaders on a hardware GPU, the CPU kernels where the device is a software
// implementation (VkPhysicalDeviceType CPU, such as lavapipe: it runs the shaders on the same
// cores, slower than the CPU kernels) or no Vulkan device opens.
enum class ComputeBackend { Auto, Gpu, Cpu };

[[nodiscard]] std::string to_string(ComputeBackend backend);  // "auto" | "gpu" | "cpu"
// vkbtf::Error for any other name.
[[nodiscard]] ComputeBackend compute_backend_from_string(const std::string& name);

// The backend a stage runs on and why (the reports carry both).
struct BackendChoice {
  ComputeBackend backend = ComputeBackend::Cpu;  // Gpu or Cpu, never Auto
  std::string reason;
};

// The choice for `requested` on `device` (null: no Vulkan device could be opened; `device_error`
// says why). Auto picks Gpu on any device that is not VK_PHYSICAL_DEVICE_TYPE_CPU. Gpu without a
// device is a vkbtf::Error.
[[nodiscard]] BackendChoice choose_backend(ComputeBackend requested, const Context* device,
                                           const std::string& device_error = "");

// A backend resolved with its device.
struct ResolvedBackend {
  ResolvedBackend();
  ResolvedBackend(ResolvedBackend&&) noexcept;
  ResolvedBackend& operator=(ResolvedBackend&&) noexcept;
  ~ResolvedBackend();

  BackendChoice choice;
  Context* device = nullptr;       // the device given or opened; null for the CPU when none was given
  std::unique_ptr<Context> owned;  // the device when it was opened here
};

// choose_backend for `requested` on `device`; for gpu or auto without a device, a context from
// the environment (Context::create) is tried first. Gpu with no device opening is a vkbtf::Error
// "the GPU backend needs a Vulkan device: WHY".
[[nodiscard]] ResolvedBackend resolve(ComputeBackend requested, Context* device);

}  // namespace vkbtf::gpu
