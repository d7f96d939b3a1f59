// GPU core: context creation with validation, device choice and override, the device report,
// and proof that the validation-message capture really catches a wrong call.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/device_choice.hpp"
#include "gpu_test_context.hpp"
#include "support.hpp"

using vkbtf::gpu::Context;
using vkbtf::gpu::ContextOptions;

TEST_CASE("gpu context: validation on, Vulkan 1.3 device, queue and features", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  CHECK(ctx.validation_enabled());
  CHECK(ctx.device() != VK_NULL_HANDLE);
  CHECK(ctx.queue() != VK_NULL_HANDLE);
  CHECK(ctx.properties().apiVersion >= VK_API_VERSION_1_3);
  CHECK(ctx.enabled_features13().dynamicRendering == VK_TRUE);
  CHECK(ctx.enabled_features13().synchronization2 == VK_TRUE);
  CHECK(ctx.enabled_features13().maintenance4 == VK_TRUE);
  CHECK(std::string(ctx.driver_properties().driverName).size() > 0);
  CHECK(ctx.properties11().subgroupSize >= 1);
  // An empty submission completes and the context stays usable.
  int recorded = 0;
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { recorded += cmd != VK_NULL_HANDLE ? 1 : 0; });
  CHECK(recorded == 1);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu context: device report names the device and the engine's limits", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  const std::string report = ctx.device_report();
  CHECK(report.find(ctx.device_name()) != std::string::npos);
  for (const char* key : {"maxImageArrayLayers", "maxImageDimension2D", "maxTexelBufferElements",
                          "maxStorageBufferRange", "maxComputeSharedMemorySize", "maxComputeWorkGroupCount",
                          "maxComputeWorkGroupInvocations", "maxPushConstantsSize", "subgroupSize", "timestampPeriod",
                          "maxMemoryAllocationSize", "heap 0", "driverID", "apiVersion: 1.3"})
    CHECK(report.find(key) != std::string::npos);
  CHECK(report.find("maxImageArrayLayers: " + std::to_string(ctx.limits().maxImageArrayLayers)) != std::string::npos);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu context: VKBTF_DEVICE picks a device by name substring or index", "[gpu]") {
  ContextOptions by_name;
  by_name.validation = true;
  by_name.device_override = "LLVMpipe";  // case-insensitive substring of lavapipe's name
  auto named = Context::create(by_name);
  CHECK(named->device_name().find("llvmpipe") != std::string::npos);
  CHECK(named->properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU);

  ContextOptions by_index;
  by_index.validation = true;
  by_index.device_override = "0";
  auto indexed = Context::create(by_index);
  CHECK(indexed->device_name() == named->device_name());  // lavapipe is the only device under the tests
  REQUIRE_NO_VALIDATION_MESSAGES(*named);
  REQUIRE_NO_VALIDATION_MESSAGES(*indexed);
}

TEST_CASE("gpu context: an override matching no device is a clear error", "[gpu]") {
  ContextOptions options;
  options.device_override = "no-such-gpu-xyz";
  try {
    (void)Context::create(options);
    FAIL("Context::create accepted a nonsense device override");
  } catch (const vkbtf::Error& e) {
    const std::string what = e.what();
    CHECK(what.find("VKBTF_DEVICE=no-such-gpu-xyz") != std::string::npos);
    CHECK(what.find("llvmpipe") != std::string::npos);  // lists the devices there are
  }
  options.device_override = "97";
  CHECK_THROWS_WITH(Context::create(options), Catch::Contains("no device with that index"));
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

TEST_CASE("gpu context: from_env reads VKBTF_VALIDATION and VKBTF_DEVICE", "[gpu]") {
  // The test runner sets VKBTF_VALIDATION=1 unless the caller chose otherwise.
  const char* v = std::getenv("VKBTF_VALIDATION");
  CHECK(ContextOptions::from_env().validation == (v != nullptr && std::string(v) == "1"));
  const char* d = std::getenv("VKBTF_DEVICE");
  CHECK(ContextOptions::from_env().device_override == (d != nullptr ? std::string(d) : std::string()));
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

TEST_CASE("gpu context: the validation capture reports a wrong call", "[gpu]") {
  ContextOptions options;
  options.validation = true;
  options.echo_validation = false;
  std::shared_ptr<const vkbtf::gpu::ValidationLog> log;
  const std::size_t process_before = vkbtf::gpu::ValidationLog::process_count();
  {
    auto ctx = Context::create(options);
    REQUIRE(ctx->validation_message_count() == 0);
    // A buffer of size 0 breaks a valid-usage rule of VkBufferCreateInfo.
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    const VkResult result = vkCreateBuffer(ctx->device(), &info, nullptr, &buffer);
    if (result == VK_SUCCESS && buffer != VK_NULL_HANDLE) vkDestroyBuffer(ctx->device(), buffer, nullptr);
    CHECK(ctx->validation_message_count() > 0);
    const auto messages = ctx->validation_messages();
    REQUIRE(!messages.empty());
    CHECK(messages.front().find("VUID-VkBufferCreateInfo-size") != std::string::npos);
    log = ctx->validation_log();
  }
  // The log outlives the context that fed it, and the shared context saw none of it.
  CHECK(log->count() > 0);
  // The process-wide count (what `vkbtf` checks before it exits, exit code 3) saw every message.
  CHECK(vkbtf::gpu::ValidationLog::process_count() - process_before == log->count());
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

TEST_CASE("gpu device choice: discrete before integrated before CPU, overrides by index and name", "[gpu]") {
  using vkbtf::gpu::choose_device;
  using vkbtf::gpu::DeviceCandidate;
  const std::uint32_t v13 = VK_API_VERSION_1_3, v12 = VK_API_VERSION_1_2;
  const std::vector<DeviceCandidate> devices = {
      {"llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, v13, true},
      {"Intel(R) UHD Graphics 620", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, v13, true},
      {"NVIDIA GeForce RTX 3070", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, v13, true},
      {"Old Discrete", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, v12, true},
      {"Compute Only Discrete", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, v13, false}};
  CHECK(choose_device(devices, "") == 2);
  CHECK(choose_device({devices[0], devices[1]}, "") == 1);
  CHECK(choose_device({devices[0], devices[3], devices[4]}, "") == 0);  // unusable discrete GPUs are passed over
  CHECK(choose_device(devices, "llvmpipe") == 0);
  CHECK(choose_device(devices, "uhd") == 1);  // case-insensitive
  CHECK(choose_device(devices, "1") == 1);
  CHECK_THROWS_WITH(choose_device(devices, "5"), Catch::Contains("VKBTF_DEVICE=5: no device with that index"));
  CHECK_THROWS_WITH(choose_device(devices, "99999999999999999999"), Catch::Contains("no device with that index"));
  CHECK_THROWS_WITH(choose_device(devices, "old"),
                    Catch::Contains("Old Discrete cannot be used") && Catch::Contains("too old"));
  CHECK_THROWS_WITH(choose_device(devices, "radeon"),
                    Catch::Contains("VKBTF_DEVICE=radeon: no device name contains it") && Catch::Contains("RTX 3070"));
  CHECK_THROWS_WITH(choose_device({devices[3]}, ""), Catch::Contains("Vulkan 1.3 is required"));
  CHECK_THROWS_WITH(choose_device({}, ""), Catch::Contains("no device found"));
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

namespace {

// Sets an environment variable for one scope and restores the old state after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      old_ = old;
      had_ = true;
    }
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_) ::setenv(name_.c_str(), old_.c_str(), 1);
    else ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_, old_;
  bool had_ = false;
};

}  // namespace

TEST_CASE("gpu context: environment variables set the options", "[gpu]") {
  {
    ScopedEnv validation("VKBTF_VALIDATION", "0");
    ScopedEnv device("VKBTF_DEVICE", "llvm");
    ScopedEnv echo("VKBTF_VALIDATION_ECHO", "0");
    const ContextOptions o = ContextOptions::from_env();
    CHECK_FALSE(o.validation);
    CHECK(o.device_override == "llvm");
    CHECK_FALSE(o.echo_validation);
    auto ctx = Context::create(o);
    CHECK_FALSE(ctx->validation_enabled());
    CHECK(ctx->device_name().find("llvmpipe") != std::string::npos);
    ctx->submit_and_wait([](VkCommandBuffer) {});
  }
  {
    ScopedEnv validation("VKBTF_VALIDATION", "1");
    CHECK(ContextOptions::from_env().validation);
    CHECK(ContextOptions::from_env().echo_validation);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

TEST_CASE("gpu context: validation asked for without the layer installed is a clear error", "[gpu]") {
  // The loader looks for explicit layers only in VK_LAYER_PATH when it is set: point it at nothing.
  const vkbtf::test::ScratchDir empty("no-layers");
  ContextOptions options;
  options.validation = true;
  {
    ScopedEnv layers("VK_LAYER_PATH", empty.path().c_str());
    CHECK_THROWS_WITH(Context::create(options), Catch::Contains("VK_LAYER_KHRONOS_validation is not installed") &&
                                                    Catch::Contains("vulkan-validationlayers"));
    options.validation = false;
    CHECK_NOTHROW(Context::create(options));
  }
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}
