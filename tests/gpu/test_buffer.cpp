// GPU core: buffers, staging upload/readback, texel buffers, compute pipelines, descriptor checks
// and dispatches over 2D grids of work groups.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "fill_interface.h"
#include "gpu/barriers.hpp"
#include "gpu/buffer.hpp"
#include "gpu/pipeline.hpp"
#include "gpu_test_context.hpp"
#include "gpu_test_interface.h"
#include "vkbtf_test_shaders.hpp"

using namespace vkbtf::gpu;

TEST_CASE("gpu buffer: fill.comp writes value + index into a device-local buffer", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  const std::uint32_t count = 1000;  // not a multiple of the 64-wide work group
  const std::uint32_t spare = 40;
  Buffer out(ctx, (count + spare) * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "fill out");
  CHECK_FALSE(out.host_visible());
  const std::vector<float> sentinel(count + spare, -7.0f);
  upload_to_buffer(ctx, out, std::span<const float>(sentinel));

  ComputePipeline fill(ctx, vkbtf::shaders::fill_comp, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                       sizeof(vkbtf::gpu_interface::FillPush), "fill");
  DescriptorSet set = fill.make_descriptor_set(ctx);
  set.storage_buffer(0, out);
  const vkbtf::gpu_interface::FillPush push{count, 0.25f};
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    fill.bind(cmd, set);
    fill.push(cmd, push);
    dispatch_items(cmd, count, 64);
  });
  const auto values = readback_vector<float>(ctx, out, count + spare);
  for (std::uint32_t i = 0; i < count; ++i) REQUIRE(values[i] == 0.25f + static_cast<float>(i));
  for (std::uint32_t i = count; i < count + spare; ++i) REQUIRE(values[i] == -7.0f);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu buffer: upload and readback round-trip random bytes at offsets", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  const VkDeviceSize size = 70001;
  std::vector<unsigned char> data(size);
  for (auto& b : data) b = static_cast<unsigned char>(byte(rng));
  for (MemoryUse use : {MemoryUse::GpuOnly, MemoryUse::Upload, MemoryUse::Readback}) {
    Buffer buffer(ctx, size + 13, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, use, "round trip");
    CHECK(buffer.host_visible() == (use != MemoryUse::GpuOnly));
    upload_to_buffer(ctx, buffer, data.data(), size, 13);
    std::vector<unsigned char> back(size);
    readback_buffer(ctx, buffer, back.data(), size, 13);
    REQUIRE(back == data);
    std::vector<unsigned char> middle(1000);
    readback_buffer(ctx, buffer, middle.data(), middle.size(), 13 + 5000);
    REQUIRE(std::equal(middle.begin(), middle.end(), data.begin() + 5000));
  }
  Buffer small(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  CHECK_THROWS_WITH(upload_to_buffer(ctx, small, data.data(), 17, 0), Catch::Contains("outside"));
  CHECK_THROWS_WITH(Buffer(ctx, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "empty"),
                    Catch::Contains("buffer 'empty': size is zero"));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu buffer: transfers larger than the staging chunk go in pieces", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  const vkbtf::test::StagingChunkGuard restore_chunk;
  set_staging_chunk_bytes(4096);
  const std::size_t count = 10000;  // 40000 bytes: ten pieces, the last one partial
  std::vector<std::uint32_t> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = static_cast<std::uint32_t>(i * 2654435761u);
  Buffer buffer(ctx, count * 4 + 8, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "chunked");
  upload_to_buffer(ctx, buffer, std::span<const std::uint32_t>(values), 8);
  const auto back = readback_vector<std::uint32_t>(ctx, buffer, count, 8);
  REQUIRE(back == values);
  CHECK_THROWS_AS(set_staging_chunk_bytes(10), vkbtf::Error);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu memory: flush ranges are widened to the non-coherent atom", "[gpu]") {
  // Pure arithmetic: the atom on lavapipe is 1 and its memory coherent, so pin the rounding here.
  auto r = atom_aligned_range(70, 20, 64, 1024);
  CHECK(r.offset == 64);
  CHECK(r.size == 64);  // [64, 128) covers [70, 90)
  r = atom_aligned_range(130, 100, 64, 1024);
  CHECK(r.offset == 128);
  CHECK(r.size == 128);  // [128, 256) covers [130, 230)
  r = atom_aligned_range(1000, 20, 64, 1020);
  CHECK(r.offset == 960);
  CHECK(r.size == VK_WHOLE_SIZE);  // the rounded end passes the allocation's end
  r = atom_aligned_range(0, VK_WHOLE_SIZE, 64, 1024);
  CHECK(r.offset == 0);
  CHECK(r.size == VK_WHOLE_SIZE);
  REQUIRE_NO_VALIDATION_MESSAGES(vkbtf::test::gpu_context());
}

TEST_CASE("gpu buffer: a compute shader reads an RGBA32F texel buffer", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  const std::uint32_t count = 300;
  std::vector<float> texels(count * 4);
  for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<float>(i % 97) * 0.5f - 11.0f;
  Buffer input =
      create_buffer_with_data(ctx, std::span<const float>(texels), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, "texels");
  BufferView view(ctx, input, VK_FORMAT_R32G32B32A32_SFLOAT, 0, VK_WHOLE_SIZE, "texels view");
  CHECK(view.elements() == count);
  Buffer out(ctx, count * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "texel out");

  ComputePipeline pipeline(ctx, vkbtf::shaders::gpu_test_texel_comp,
                           {{0, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                           sizeof(vkbtf::gpu_interface::GpuTestTexelPush), "texel test");
  DescriptorSet set = pipeline.make_descriptor_set(ctx);
  set.uniform_texel_buffer(0, view).storage_buffer(1, out);
  CHECK_THROWS_WITH(set.storage_buffer(0, out), Catch::Contains("binding 0 is a uniform texel buffer"));
  CHECK_THROWS_WITH(set.storage_buffer(5, out), Catch::Contains("no binding 5"));
  const vkbtf::gpu_interface::GpuTestTexelPush push{count, 2.0f};
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    pipeline.bind(cmd, set);
    pipeline.push(cmd, push);
    dispatch_items(cmd, count, 32);
  });
  const auto values = readback_vector<float>(ctx, out, count * 4);
  for (std::uint32_t i = 0; i < count * 4; ++i) REQUIRE(values[i] == texels[i] * 2.0f + static_cast<float>(i / 4));
  // A storage buffer without a texel usage cannot get a texel view.
  CHECK_THROWS_WITH(BufferView(ctx, out, VK_FORMAT_R32G32B32A32_SFLOAT), Catch::Contains("texel-buffer usage"));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu descriptors: buffer ranges and offsets are checked against the device limits", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  DescriptorSetLayout layout(ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}},
                             VK_SHADER_STAGE_COMPUTE_BIT);
  DescriptorSet set(ctx, layout);
  const VkDeviceSize too_big = VkDeviceSize{ctx.limits().maxUniformBufferRange} + 256;
  Buffer big(ctx, too_big, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  CHECK_THROWS_WITH(set.uniform_buffer(0, big), Catch::Contains("maxUniformBufferRange"));
  set.uniform_buffer(0, big, 256);  // the rest after an aligned offset fits
  CHECK_THROWS_WITH(set.storage_buffer(1, big, 0, too_big + 4), Catch::Contains("past the end"));
  CHECK_THROWS_WITH(set.storage_buffer(1, big, 0, VK_WHOLE_SIZE, 2), Catch::Contains("has 2 elements"));
  set.storage_buffer(1, big, 0, VK_WHOLE_SIZE, 1);
  const VkDeviceSize align = ctx.limits().minStorageBufferOffsetAlignment;
  if (align > 1) CHECK_THROWS_WITH(set.storage_buffer(1, big, align / 2), Catch::Contains("not a multiple"));
  CHECK_THROWS_WITH(
      DescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}},
                          VK_SHADER_STAGE_COMPUTE_BIT),
      Catch::Contains("binding 0 is listed twice"));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu dispatch: group grids stay within 65535 per dimension and cover every group", "[gpu]") {
  CHECK(group_grid(1).x == 1);
  CHECK(group_grid(65535).x == 65535);
  CHECK(group_grid(65535).y == 1);
  const GroupGrid g = group_grid(200000);
  CHECK(g.x <= 65535);
  CHECK(g.y == 4);
  CHECK(std::uint64_t{g.x} * g.y >= 200000);
  CHECK(std::uint64_t{g.x} * g.y < 200000 + g.y);  // the spare is less than one row per row
  CHECK(groups_for(1000, 64) == 16);
  CHECK(groups_for(1024, 64) == 16);
  CHECK_THROWS_AS(group_grid(std::uint64_t{65536} * 65536), vkbtf::Error);

  Context& ctx = vkbtf::test::gpu_context();
  const std::uint32_t groups = 70001;  // needs two rows of groups
  Buffer out(ctx, groups * sizeof(std::uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "grid out");
  ComputePipeline pipeline(ctx, vkbtf::shaders::gpu_test_grid_comp, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                           sizeof(vkbtf::gpu_interface::GpuTestGridPush), "grid test");
  DescriptorSet set = pipeline.make_descriptor_set(ctx);
  set.storage_buffer(0, out);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, out.handle(), 0, VK_WHOLE_SIZE, 0);
    memory_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT);
    pipeline.bind(cmd, set);
    pipeline.push(cmd, vkbtf::gpu_interface::GpuTestGridPush{groups});
    dispatch_groups(cmd, groups);
  });
  const auto ids = readback_vector<std::uint32_t>(ctx, out, groups);
  for (std::uint32_t i = 0; i < groups; ++i) REQUIRE(ids[i] == 3 * i + 1);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
