// Context creation: instance (with optional validation and message capture), device choice,
// logical device with the engine's features, queue, one-shot submits.
#include "gpu/context.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "gpu/device_choice.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr std::size_t kStoredMessages = 256;
std::atomic<std::size_t> g_process_messages{0};  // ValidationLog::process_count

bool env_is(const char* name, const char* value) {
  const char* v = std::getenv(name);
  return v != nullptr && std::strcmp(v, value) == 0;
}

std::vector<VkExtensionProperties> instance_extensions(const char* layer) {
  std::uint32_t n = 0;
  vkEnumerateInstanceExtensionProperties(layer, &n, nullptr);
  std::vector<VkExtensionProperties> out(n);
  vkEnumerateInstanceExtensionProperties(layer, &n, out.data());
  out.resize(n);
  return out;
}

bool has_extension(const std::vector<VkExtensionProperties>& list, const char* name) {
  return std::any_of(list.begin(), list.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

bool layer_installed(const char* name) {
  std::uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  layers.resize(n);
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT types,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  std::ostringstream text;
  text << ((severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning");
  if (types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) text << " [validation]";
  if (types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) text << " [performance]";
  if (data->pMessageIdName != nullptr) text << " " << data->pMessageIdName;
  text << ": " << (data->pMessage != nullptr ? data->pMessage : "");
  static_cast<ValidationLog*>(user)->add(text.str());
  return VK_FALSE;
}

// The first queue family with graphics and compute (and passing `filter`, if any), or -1.
int graphics_compute_family(VkInstance instance, VkPhysicalDevice pd,
                            const std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t)>& filter) {
  std::uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (std::uint32_t i = 0; i < n; ++i)
    if ((families[i].queueFlags & need) == need && (!filter || filter(instance, pd, i))) return static_cast<int>(i);
  return -1;
}

}  // namespace

ContextOptions ContextOptions::from_env() {
  ContextOptions o;
  o.validation = env_is("VKBTF_VALIDATION", "1");
  if (const char* d = std::getenv("VKBTF_DEVICE")) o.device_override = d;
  o.echo_validation = !env_is("VKBTF_VALIDATION_ECHO", "0");
  return o;
}

void ValidationLog::add(std::string message) {
  if (echo) std::fprintf(stderr, "vkbtf: vulkan %s\n", message.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  if (messages_.size() < kStoredMessages) messages_.push_back(std::move(message));
  count_.fetch_add(1);
  g_process_messages.fetch_add(1);
}

std::size_t ValidationLog::process_count() { return g_process_messages.load(); }

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

std::unique_ptr<Context> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context());
  ctx->log_->echo = options.echo_validation;
  ctx->create_instance(options);
  ctx->pick_physical_device(options);
  ctx->query_device();
  ctx->create_device(options);
  ctx->create_submit_objects();
  return ctx;
}

Context::~Context() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device_, fence_, nullptr);
    if (command_pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, command_pool_, nullptr);
    if (owns_device_) vkDestroyDevice(device_, nullptr);
  }
  if (!owns_device_) return;
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy != nullptr) destroy(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

void Context::create_instance(const ContextOptions& options) {
  std::uint32_t loader_version = 0;
  VKBTF_VK_CHECK(vkEnumerateInstanceVersion(&loader_version), "Vulkan: cannot query the loader version");
  VKBTF_CHECK(loader_version >= VK_API_VERSION_1_3, "Vulkan 1.3 is required, but the Vulkan loader offers only "
                                                        << VK_API_VERSION_MAJOR(loader_version) << "."
                                                        << VK_API_VERSION_MINOR(loader_version));

  const auto available = instance_extensions(nullptr);
  std::vector<const char*> extensions;
  std::vector<const char*> layers;
  bool debug_utils = has_extension(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  bool validation_features = false;
  if (options.validation) {
    VKBTF_CHECK(layer_installed(kValidationLayer),
                "Vulkan validation was requested (VKBTF_VALIDATION=1) but "
                    << kValidationLayer << " is not installed (Debian package: vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    const auto layer_exts = instance_extensions(kValidationLayer);
    debug_utils = debug_utils || has_extension(layer_exts, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    validation_features = has_extension(layer_exts, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    VKBTF_CHECK(debug_utils, "Vulkan validation was requested but VK_EXT_debug_utils is not available");
    if (validation_features) extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  }
  if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  for (const std::string& e : options.instance_extensions) {
    VKBTF_CHECK(has_extension(available, e.c_str()), "Vulkan: the instance extension " << e << " is not available");
    extensions.push_back(e.c_str());
  }
  VkInstanceCreateFlags flags = 0;
  if (has_extension(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vkbtf";
  app.pEngineName = "vkbtf";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = on_debug_message;
  messenger_info.pUserData = log_.get();

  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.flags = flags;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  if (options.validation) {
    // The messenger in the chain also catches messages of instance creation and destruction.
    if (validation_features) messenger_info.pNext = &features;
    info.pNext = &messenger_info;
  }
  VKBTF_VK_CHECK(vkCreateInstance(&info, nullptr, &instance_), "Vulkan: cannot create a 1.3 instance");

  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    VKBTF_CHECK(create != nullptr, "Vulkan: vkCreateDebugUtilsMessengerEXT is missing");
    messenger_info.pNext = nullptr;
    VKBTF_VK_CHECK(create(instance_, &messenger_info, nullptr, &messenger_),
                   "Vulkan: cannot create the validation messenger");
  }
  if (debug_utils)
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
}

void Context::pick_physical_device(const ContextOptions& options) {
  std::uint32_t n = 0;
  VKBTF_VK_CHECK(vkEnumeratePhysicalDevices(instance_, &n, nullptr), "Vulkan: cannot list devices");
  std::vector<VkPhysicalDevice> devices(n);
  VKBTF_VK_CHECK(vkEnumeratePhysicalDevices(instance_, &n, devices.data()), "Vulkan: cannot list devices");
  devices.resize(n);
  std::vector<DeviceCandidate> candidates;
  for (VkPhysicalDevice pd : devices) {
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(pd, &p);
    candidates.push_back({p.deviceName, p.deviceType, p.apiVersion,
                          graphics_compute_family(instance_, pd, options.queue_family_filter) >= 0});
  }
  physical_device_ = devices[choose_device(candidates, options.device_override)];
  queue_family_ =
      static_cast<std::uint32_t>(graphics_compute_family(instance_, physical_device_, options.queue_family_filter));
}

void Context::query_device() {
  // Properties: core, 1.1 (subgroups, max allocation), 1.2 (driver), 1.3 (subgroup range, max buffer).
  VkPhysicalDeviceVulkan12Properties props12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
  props11_ = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  props13_ = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES};
  props11_.pNext = &props12;
  props12.pNext = &props13_;
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &props11_};
  vkGetPhysicalDeviceProperties2(physical_device_, &props2);
  properties_ = props2.properties;
  props11_.pNext = nullptr;
  props13_.pNext = nullptr;
  driver_ = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  driver_.driverID = props12.driverID;
  std::memcpy(driver_.driverName, props12.driverName, sizeof driver_.driverName);
  std::memcpy(driver_.driverInfo, props12.driverInfo, sizeof driver_.driverInfo);
  driver_.conformanceVersion = props12.conformanceVersion;
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_);

  std::uint32_t nf = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &nf, nullptr);
  std::vector<VkQueueFamilyProperties> families(nf);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &nf, families.data());
  timestamp_valid_bits_ = families[queue_family_].timestampValidBits;
}

void Context::create_device(const ContextOptions& options) {
  // Features: enable what the engine may use, where the device has it.
  VkPhysicalDeviceVulkan11Features have11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features have12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features have13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  have11.pNext = &have12;
  have12.pNext = &have13;
  VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &have11};
  vkGetPhysicalDeviceFeatures2(physical_device_, &have);
  VKBTF_CHECK(have13.dynamicRendering && have13.synchronization2 && have13.maintenance4,
              properties_.deviceName << ": lacks dynamicRendering, synchronization2 or maintenance4 (Vulkan 1.3)");

  const VkPhysicalDeviceFeatures& h = have.features;
  features10_ = {};
  features10_.samplerAnisotropy = h.samplerAnisotropy;
  features10_.textureCompressionBC = h.textureCompressionBC;
  features10_.shaderInt16 = h.shaderInt16;
  features10_.shaderInt64 = h.shaderInt64;
  features10_.shaderFloat64 = h.shaderFloat64;
  features10_.fragmentStoresAndAtomics = h.fragmentStoresAndAtomics;
  features10_.vertexPipelineStoresAndAtomics = h.vertexPipelineStoresAndAtomics;
  features10_.shaderStorageImageReadWithoutFormat = h.shaderStorageImageReadWithoutFormat;
  features10_.shaderStorageImageWriteWithoutFormat = h.shaderStorageImageWriteWithoutFormat;
  features10_.fillModeNonSolid = h.fillModeNonSolid;
  features10_.independentBlend = h.independentBlend;
  features10_.imageCubeArray = h.imageCubeArray;
  VkPhysicalDeviceVulkan11Features want11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  want11.storageBuffer16BitAccess = have11.storageBuffer16BitAccess;
  want11.uniformAndStorageBuffer16BitAccess = have11.uniformAndStorageBuffer16BitAccess;
  want11.shaderDrawParameters = have11.shaderDrawParameters;
  features12_ = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  features12_.shaderFloat16 = have12.shaderFloat16;
  features12_.shaderInt8 = have12.shaderInt8;
  features12_.storageBuffer8BitAccess = have12.storageBuffer8BitAccess;
  features12_.scalarBlockLayout = have12.scalarBlockLayout;
  features12_.uniformBufferStandardLayout = have12.uniformBufferStandardLayout;
  features12_.hostQueryReset = have12.hostQueryReset;
  features12_.timelineSemaphore = have12.timelineSemaphore;
  features12_.subgroupBroadcastDynamicId = have12.subgroupBroadcastDynamicId;
  features12_.shaderSubgroupExtendedTypes = have12.shaderSubgroupExtendedTypes;
  features13_ = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13_.dynamicRendering = VK_TRUE;
  features13_.synchronization2 = VK_TRUE;
  features13_.maintenance4 = VK_TRUE;
  features13_.shaderDemoteToHelperInvocation = have13.shaderDemoteToHelperInvocation;
  features13_.subgroupSizeControl = have13.subgroupSizeControl;
  features13_.computeFullSubgroups = have13.computeFullSubgroups;
  want11.pNext = &features12_;
  features12_.pNext = &features13_;
  VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &want11};
  want.features = features10_;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &want};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  std::uint32_t ne = 0;
  vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &ne, nullptr);
  std::vector<VkExtensionProperties> device_available(ne);
  vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &ne, device_available.data());
  device_available.resize(ne);
  std::vector<const char*> device_extensions;
  for (const std::string& e : options.device_extensions) {
    VKBTF_CHECK(has_extension(device_available, e.c_str()),
                properties_.deviceName << ": the device extension " << e << " is not available");
    device_extensions.push_back(e.c_str());
  }
  info.enabledExtensionCount = static_cast<std::uint32_t>(device_extensions.size());
  info.ppEnabledExtensionNames = device_extensions.data();
  VKBTF_VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device_),
                 properties_.deviceName << ": cannot create the Vulkan device");
  features12_.pNext = nullptr;
  features13_.pNext = nullptr;
}

void Context::create_submit_objects() {
  vkGetDeviceQueue(device_, queue_family_, queue_index_, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT | VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VKBTF_VK_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_),
                 "Vulkan: cannot create a command pool");
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VKBTF_VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence_), "Vulkan: cannot create a fence");
  // One command buffer for every submission, reset each time: with a command buffer allocated and
  // freed per submission the validation layer (1.3.239) kept about 3 KiB of each, so a long run
  // grew by that much a frame (docs/reliability.md, Soak).
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = command_pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VKBTF_VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &command_buffer_),
                 "Vulkan: cannot allocate a command buffer");
  set_debug_name(queue_, VK_OBJECT_TYPE_QUEUE, "vkbtf queue");
  set_debug_name(command_pool_, VK_OBJECT_TYPE_COMMAND_POOL, "vkbtf one-shot pool");
  set_debug_name(command_buffer_, VK_OBJECT_TYPE_COMMAND_BUFFER, "vkbtf one-shot commands");
}

void Context::set_debug_name(std::uint64_t handle, VkObjectType type, const std::string& name) const {
  if (set_object_name_ == nullptr || handle == 0 || name.empty()) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  set_object_name_(device_, &info);
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
  std::lock_guard<std::mutex> lock(submit_mutex_);
  const VkCommandBuffer cmd = command_buffer_;
  // Not pending here (every submission is waited for); a recording left open by a throwing
  // `record` is discarded by the reset too.
  VKBTF_VK_CHECK(vkResetCommandBuffer(cmd, 0), "Vulkan: cannot reset the command buffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VKBTF_VK_CHECK(vkBeginCommandBuffer(cmd, &begin), "Vulkan: cannot begin a command buffer");
  record(cmd);
  VKBTF_VK_CHECK(vkEndCommandBuffer(cmd), "Vulkan: cannot record the command buffer");

  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  VKBTF_VK_CHECK(vkQueueSubmit2(queue_, 1, &submit, fence_), "Vulkan: queue submission failed");
  const VkResult waited = vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX);
  vkResetFences(device_, 1, &fence_);
  VKBTF_VK_CHECK(waited, "Vulkan: waiting for the GPU failed");
}

}  // namespace vkbtf::gpu
