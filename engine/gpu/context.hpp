// Context: the Vulkan 1.3 instance, device and queue the engine runs on, either its own (device
// choice by VKBTF_DEVICE, validation-message capture by VKBTF_VALIDATION, optional extra
// extensions and a queue-family condition for a window system) or a host's adopted device;
// debug names, one-shot submits and the device report printed by `vkbtf info --device`.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

namespace vkbtf::gpu {

struct ContextOptions {
  bool validation = false;      // VK_LAYER_KHRONOS_validation + synchronization validation
  std::string device_override;  // a device index ("1") or a name substring ("llvmpipe"); empty: auto
  bool echo_validation = true;  // also print each captured message to stderr
  // Extra instance and device extensions (e.g. a surface and VK_KHR_swapchain for a window);
  // creation fails with a vkbtf::Error naming any that is missing.
  std::vector<std::string> instance_extensions;
  std::vector<std::string> device_extensions;
  // An extra condition on the graphics+compute queue family (e.g. presentation support); a
  // device without such a family is not chosen.
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t family)> queue_family_filter;

  // validation from VKBTF_VALIDATION=1, device_override from VKBTF_DEVICE,
  // echo_validation off when VKBTF_VALIDATION_ECHO=0.
  static ContextOptions from_env();
};

// Warning and error messages of the validation layer, collected by the messenger callback.
// Thread-safe; shared so it can be read after the Context that fed it is gone.
class ValidationLog {
 public:
  void add(std::string message);
  [[nodiscard]] std::size_t count() const { return count_.load(); }
  [[nodiscard]] std::vector<std::string> messages() const;  // at most the first 256 texts
  // Messages captured by every log of this process so far: what a program checks before it exits
  // (docs/design.md §2, exit code 3), whichever contexts it created and destroyed on the way.
  [[nodiscard]] static std::size_t process_count();
  bool echo = true;

 private:
  std::atomic<std::size_t> count_{0};
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

// A device the host created and keeps owning (Context::adopt). The Context uses `queue` for its
// uploads (`submit_and_wait`), so the host must not submit to that queue concurrently.
struct ExternalDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family_index = 0;  // a family with graphics and compute
  std::uint32_t queue_index = 0;
  // The features the host enabled at vkCreateDevice (the engine uses only what is enabled).
  VkPhysicalDeviceFeatures enabled_features{};
  VkPhysicalDeviceVulkan12Features enabled_features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features enabled_features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  bool debug_utils_enabled = false;  // VK_EXT_debug_utils enabled on the instance: objects get names
};

class Context {
 public:
  // Throws vkbtf::Error when there is no Vulkan 1.3 device, the override matches none, or
  // validation was asked for and the layer is not installed.
  static std::unique_ptr<Context> create(const ContextOptions& options = ContextOptions::from_env());
  // Wraps a host's device without taking ownership: the destructor frees only the Context's own
  // command pool and fence. vkbtf::Error when the device lacks Vulkan 1.3, the queue family has
  // no graphics+compute, or dynamicRendering, synchronization2 or maintenance4 were not enabled.
  // Validation messages go to the host's messenger (validation_message_count() stays 0).
  static std::unique_ptr<Context> adopt(const ExternalDevice& device);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  [[nodiscard]] VkInstance instance() const { return instance_; }
  [[nodiscard]] VkPhysicalDevice physical_device() const { return physical_device_; }
  [[nodiscard]] VkDevice device() const { return device_; }
  [[nodiscard]] VkQueue queue() const { return queue_; }
  [[nodiscard]] std::uint32_t queue_family_index() const { return queue_family_; }
  [[nodiscard]] std::uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }

  [[nodiscard]] const VkPhysicalDeviceProperties& properties() const { return properties_; }
  [[nodiscard]] const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
  [[nodiscard]] const VkPhysicalDeviceDriverProperties& driver_properties() const { return driver_; }
  [[nodiscard]] const VkPhysicalDeviceVulkan11Properties& properties11() const { return props11_; }
  [[nodiscard]] const VkPhysicalDeviceVulkan13Properties& properties13() const { return props13_; }
  [[nodiscard]] const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
  [[nodiscard]] const VkPhysicalDeviceFeatures& enabled_features() const { return features10_; }
  [[nodiscard]] const VkPhysicalDeviceVulkan12Features& enabled_features12() const { return features12_; }
  [[nodiscard]] const VkPhysicalDeviceVulkan13Features& enabled_features13() const { return features13_; }
  [[nodiscard]] std::string device_name() const { return properties_.deviceName; }

  [[nodiscard]] bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
  [[nodiscard]] std::size_t validation_message_count() const { return log_->count(); }
  [[nodiscard]] std::vector<std::string> validation_messages() const { return log_->messages(); }
  [[nodiscard]] std::shared_ptr<const ValidationLog> validation_log() const { return log_; }

  // Names an object for the validation layer and debuggers; a no-op without VK_EXT_debug_utils.
  void set_debug_name(std::uint64_t handle, VkObjectType type, const std::string& name) const;
  template <typename Handle>
  requires std::is_pointer_v<Handle>
  void set_debug_name(Handle handle, VkObjectType type, const std::string& name) const {
    set_debug_name(reinterpret_cast<std::uint64_t>(handle), type, name);
  }

  // Records commands into the context's primary command buffer (reset first), submits it and waits
  // for it to finish.
  // Thread-safe (submissions are serialised).
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

  // Device, driver, API version, the limits the engine relies on, and the memory heaps.
  [[nodiscard]] std::string device_report() const;

 private:
  Context() = default;
  void create_instance(const ContextOptions& options);
  void pick_physical_device(const ContextOptions& options);
  void query_device();  // properties, limits, memory, timestamp bits of physical_device_
  void create_device(const ContextOptions& options);
  void create_submit_objects();  // queue, one-shot command pool, its command buffer and fence

  std::shared_ptr<ValidationLog> log_ = std::make_shared<ValidationLog>();
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  bool owns_device_ = true;  // false when adopted: the host destroys device and instance
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  std::uint32_t queue_index_ = 0;
  std::uint32_t timestamp_valid_bits_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkCommandBuffer command_buffer_ = VK_NULL_HANDLE;  // reused by every submit_and_wait
  VkFence fence_ = VK_NULL_HANDLE;
  mutable std::mutex submit_mutex_;

  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceDriverProperties driver_{};
  VkPhysicalDeviceVulkan11Properties props11_{};
  VkPhysicalDeviceVulkan13Properties props13_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkPhysicalDeviceFeatures features10_{};
  VkPhysicalDeviceVulkan12Features features12_{};
  VkPhysicalDeviceVulkan13Features features13_{};
};

}  // namespace vkbtf::gpu
