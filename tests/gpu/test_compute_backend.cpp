// The one backend choice every stage with compute shaders and CPU kernels shares
// (gpu/compute_backend.hpp): names, the rule of `auto`, and resolve() with and without a device.
#include <catch2/catch.hpp>

#include <string>

#include "core/error.hpp"
#include "gpu/compute_backend.hpp"
#include "gpu/context.hpp"
#include "gpu_test_context.hpp"

using namespace vkbtf;
using gpu::ComputeBackend;

TEST_CASE("gpu compute backend: names, the choice without a device, and what is asked for", "[backend]") {
  for (const ComputeBackend b : {ComputeBackend::Auto, ComputeBackend::Gpu, ComputeBackend::Cpu})
    CHECK(gpu::compute_backend_from_string(to_string(b)) == b);
  CHECK(to_string(ComputeBackend::Auto) == "auto");
  CHECK_THROWS_WITH(gpu::compute_backend_from_string("fast"),
                    Catch::Contains("backend must be auto, gpu or cpu, not 'fast'"));
  const gpu::BackendChoice none = gpu::choose_backend(ComputeBackend::Auto, nullptr, "no driver");
  CHECK(none.backend == ComputeBackend::Cpu);
  CHECK(none.reason.find("no Vulkan device") != std::string::npos);
  CHECK(none.reason.find("no driver") != std::string::npos);
  CHECK(gpu::choose_backend(ComputeBackend::Cpu, nullptr).backend == ComputeBackend::Cpu);
  CHECK_THROWS_WITH(gpu::choose_backend(ComputeBackend::Gpu, nullptr, "no driver"),
                    Catch::Contains("the GPU backend needs a Vulkan device: no driver"));
  // The CPU opens no device.
  const gpu::ResolvedBackend cpu = gpu::resolve(ComputeBackend::Cpu, nullptr);
  CHECK(cpu.choice.backend == ComputeBackend::Cpu);
  CHECK(cpu.device == nullptr);
  CHECK(cpu.owned == nullptr);
}

TEST_CASE("gpu compute backend: auto picks by the device's type, and a given device is used, not opened again",
          "[gpu]") {
  gpu::Context& ctx = test::gpu_context();
  const bool software = ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  for (const ComputeBackend requested : {ComputeBackend::Auto, ComputeBackend::Gpu}) {
    const gpu::ResolvedBackend r = gpu::resolve(requested, &ctx);
    CHECK(r.device == &ctx);
    CHECK(r.owned == nullptr);
    CHECK(r.choice.reason.find(ctx.device_name()) != std::string::npos);
    if (requested == ComputeBackend::Gpu) CHECK(r.choice.backend == ComputeBackend::Gpu);
    else CHECK(r.choice.backend == (software ? ComputeBackend::Cpu : ComputeBackend::Gpu));
  }
  if (software) CHECK(gpu::choose_backend(ComputeBackend::Auto, &ctx).reason.find("software") != std::string::npos);
  // Without a device, resolve opens one from the environment and keeps it.
  const gpu::ResolvedBackend opened = gpu::resolve(ComputeBackend::Gpu, nullptr);
  REQUIRE(opened.owned != nullptr);
  CHECK(opened.device == opened.owned.get());
  CHECK(opened.choice.backend == ComputeBackend::Gpu);
  REQUIRE_NO_VALIDATION_MESSAGES(*opened.owned);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
