// Context::adopt: the engine on a device it does not own. Adopting the test context's own device
// (as a host would pass its device) gives a working Context whose destruction leaves the device
// alive; missing handles, features the host did not enable, or a bad queue are clear errors.
#include <catch2/catch.hpp>

#include <numeric>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/gpu_test_context.hpp"

using namespace vkbtf;

namespace {

gpu::ExternalDevice external_of(const gpu::Context& ctx) {
  gpu::ExternalDevice e;
  e.instance = ctx.instance();
  e.physical_device = ctx.physical_device();
  e.device = ctx.device();
  e.queue_family_index = ctx.queue_family_index();
  e.enabled_features = ctx.enabled_features();
  e.enabled_features12 = ctx.enabled_features12();
  e.enabled_features13 = ctx.enabled_features13();
  return e;
}

}  // namespace

TEST_CASE("gpu context adopt: a host's device is used and not destroyed, bad hand-overs are errors", "[gpu]") {
  gpu::Context& ctx = test::gpu_context();
  std::vector<std::uint32_t> values(1000);
  std::iota(values.begin(), values.end(), 7u);
  {
    const std::unique_ptr<gpu::Context> adopted = gpu::Context::adopt(external_of(ctx));
    CHECK(adopted->device() == ctx.device());
    CHECK(adopted->device_name() == ctx.device_name());
    CHECK(adopted->limits().maxImageDimension2D == ctx.limits().maxImageDimension2D);
    CHECK(adopted->enabled_features13().dynamicRendering);
    const gpu::Buffer b = gpu::create_buffer_with_data(*adopted, std::span<const std::uint32_t>(values),
                                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "adopted");
    CHECK(gpu::readback_vector<std::uint32_t>(*adopted, b, values.size()) == values);
  }
  // The device outlived the adopted Context: the owner still works on it.
  const gpu::Buffer b = gpu::create_buffer_with_data(ctx, std::span<const std::uint32_t>(values),
                                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "after adopt");
  CHECK(gpu::readback_vector<std::uint32_t>(ctx, b, values.size()) == values);

  gpu::ExternalDevice none = external_of(ctx);
  none.device = VK_NULL_HANDLE;
  CHECK_THROWS_WITH(gpu::Context::adopt(none),
                    Catch::Contains("instance, physical device and device must all be given"));
  gpu::ExternalDevice no_rendering = external_of(ctx);
  no_rendering.enabled_features13.dynamicRendering = VK_FALSE;
  CHECK_THROWS_WITH(gpu::Context::adopt(no_rendering), Catch::Contains("must enable dynamicRendering"));
  gpu::ExternalDevice bad_queue = external_of(ctx);
  bad_queue.queue_index = 99;
  CHECK_THROWS_WITH(gpu::Context::adopt(bad_queue), Catch::Contains("is not a graphics+compute queue"));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
