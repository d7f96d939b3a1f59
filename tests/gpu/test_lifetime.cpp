// GPU core: the owners destroy what they create (the validation layer reports any object still
// alive when the device is destroyed), moves hand ownership over, and specialisation constants.
#include <catch2/catch.hpp>

#include <utility>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/graphics.hpp"
#include "gpu/image.hpp"
#include "gpu/pipeline.hpp"
#include "gpu/timestamps.hpp"
#include "gpu_test_context.hpp"
#include "gpu_test_interface.h"
#include "vkbtf_test_shaders.hpp"

using namespace vkbtf::gpu;

namespace {

ContextOptions quiet_validation() {
  ContextOptions options;
  options.validation = true;
  options.echo_validation = false;
  return options;
}

}  // namespace

TEST_CASE("gpu lifetime: every owner destroys its objects before the device goes", "[gpu]") {
  std::shared_ptr<const ValidationLog> log;
  {
    auto ctx = Context::create(quiet_validation());
    log = ctx->validation_log();
    Buffer texels(*ctx, 256, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, MemoryUse::GpuOnly, "texels");
    BufferView view(*ctx, texels, VK_FORMAT_R32G32B32A32_SFLOAT);
    Buffer moved_into(*ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload, "replaced");
    moved_into = Buffer(*ctx, 128, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback, "replacement");
    CHECK(moved_into.size() == 128);
    CHECK(moved_into.host_visible());
    Buffer taken = std::move(moved_into);
    CHECK(taken.handle() != VK_NULL_HANDLE);
    ImageDesc desc;
    desc.width = desc.height = 8;
    desc.mip_levels = 0;
    Image2D image(*ctx, desc);
    image = Image2D(*ctx, desc);
    Sampler sampler(*ctx);
    ComputePipeline fill(*ctx, vkbtf::shaders::fill_comp, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, 8, "fill");
    DescriptorSet set = fill.make_descriptor_set(*ctx);
    set.storage_buffer(0, taken);
    DescriptorSet set2 = fill.make_descriptor_set(*ctx);
    set2 = std::move(set);
    CHECK(set.handle() == VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move): the moved-from state is pinned
    CHECK(set2.handle() != VK_NULL_HANDLE);
    CHECK_THROWS_WITH(set.storage_buffer(0, taken), Catch::Contains("written before it was created"));
    GraphicsPipelineDesc gdesc;
    gdesc.vertex_spirv = vkbtf::shaders::gpu_test_triangle_vert;
    gdesc.fragment_spirv = vkbtf::shaders::gpu_test_triangle_frag;
    gdesc.push_constant_size = sizeof(vkbtf::gpu_interface::GpuTestTrianglePush);
    gdesc.vertex_input.bindings = {{0, 8, VK_VERTEX_INPUT_RATE_VERTEX}};
    gdesc.vertex_input.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}};
    GraphicsPipeline triangle(*ctx, gdesc);
    RenderTarget target(*ctx, 16, 16);
    GpuTimestamps timer(*ctx, 2);
    CHECK(log->count() == 0);
  }
  INFO("messages: " << (log->messages().empty() ? std::string() : log->messages().front()));
  CHECK(log->count() == 0);
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

TEST_CASE("gpu lifetime: an object left alive at device destruction is reported", "[gpu]") {
  // Shows the lifetime test above can fail: the layer's object tracking reaches the log.
  std::shared_ptr<const ValidationLog> log;
  {
    auto ctx = Context::create(quiet_validation());
    log = ctx->validation_log();
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    VkSampler leaked = VK_NULL_HANDLE;
    REQUIRE(vkCreateSampler(ctx->device(), &info, nullptr, &leaked) == VK_SUCCESS);
    CHECK(log->count() == 0);
  }
  CHECK(log->count() > 0);
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

TEST_CASE("gpu pipeline: specialisation constants reach the shader", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  const std::uint32_t groups = 100;
  Buffer out(ctx, groups * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "spec out");
  for (std::uint32_t scale : {3u, 5u}) {
    const std::vector<SpecializationConstant> constants =
        scale == 3 ? std::vector<SpecializationConstant>{} : std::vector<SpecializationConstant>{{0, scale}};
    ComputePipeline pipeline(ctx, vkbtf::shaders::gpu_test_grid_comp, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                             sizeof(vkbtf::gpu_interface::GpuTestGridPush), "spec", constants);
    DescriptorSet set = pipeline.make_descriptor_set(ctx);
    set.storage_buffer(0, out);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      pipeline.bind(cmd, set);
      pipeline.push(cmd, vkbtf::gpu_interface::GpuTestGridPush{groups});
      dispatch_groups(cmd, groups);
    });
    const auto ids = readback_vector<std::uint32_t>(ctx, out, groups);
    for (std::uint32_t i = 0; i < groups; ++i) REQUIRE(ids[i] == scale * i + 1);  // 3 is the shader's default
    const std::uint64_t wrong_size = 0;  // 8 bytes where the layout has 4: refused before any Vulkan call
    CHECK_THROWS_WITH(pipeline.push(VK_NULL_HANDLE, wrong_size), Catch::Contains("pushed 8 bytes"));
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
