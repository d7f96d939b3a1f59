// GPU core: image upload/readback round trips, mip generation by blits (constants stay constant,
// checkers average), and sampling / storage-image writes from a compute shader.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "core/error.hpp"
#include "gpu/buffer.hpp"
#include "gpu/image.hpp"
#include "gpu/pipeline.hpp"
#include "gpu_test_context.hpp"
#include "gpu_test_interface.h"
#include "vkbtf_test_shaders.hpp"

using namespace vkbtf::gpu;

namespace {

std::vector<float> constant_rgba(std::size_t texels, float v) {
  std::vector<float> out(texels * 4, v);
  for (std::size_t i = 0; i < texels; ++i) out[i * 4 + 3] = 1.0f;
  return out;
}

}  // namespace

TEST_CASE("gpu image: upload and readback round-trip every layer exactly", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(-4.0f, 4.0f);
  for (VkFormat format : {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R8G8B8A8_UNORM}) {
    ImageDesc desc;
    desc.width = 13;
    desc.height = 7;
    desc.layers = 3;
    desc.format = format;
    desc.debug_name = "round trip";
    Image2D image(ctx, desc);
    const std::size_t layer_bytes = 13 * 7 * format_texel_size(format);
    std::vector<float> rgba(13 * 7 * 4 * 3);
    for (float& f : rgba) f = format == VK_FORMAT_R8G8B8A8_UNORM ? (value(rng) + 4.0f) / 8.0f : value(rng);
    const std::vector<std::byte> data = encode_rgba(format, rgba);
    REQUIRE(data.size() == layer_bytes * 3);
    upload_image(ctx, image, data.data(), 2 * layer_bytes, 0, 2);                // layers 0 and 1 at once
    upload_image(ctx, image, data.data() + 2 * layer_bytes, layer_bytes, 2, 1);  // then layer 2
    CHECK(image.layout() == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    for (std::uint32_t layer = 0; layer < 3; ++layer) {
      const auto back = readback_image(ctx, image, layer, 0);
      REQUIRE(back.size() == layer_bytes);
      REQUIRE(std::equal(back.begin(), back.end(), data.begin() + static_cast<std::ptrdiff_t>(layer * layer_bytes)));
    }
    CHECK(image.layout() == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);  // readback restores the layout
    CHECK_THROWS_WITH(upload_image(ctx, image, data.data(), layer_bytes, 3, 1), Catch::Contains("outside"));
    CHECK_THROWS_WITH(upload_image(ctx, image, data.data(), layer_bytes - 1, 0, 1), Catch::Contains("need"));
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu image: an upload of many layers goes through the staging buffer in pieces", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  const vkbtf::test::StagingChunkGuard restore_chunk;
  set_staging_chunk_bytes(2 * 8 * 8 * 16);  // two 8x8 RGBA32F layers per piece
  ImageDesc desc;
  desc.width = 8;
  desc.height = 8;
  desc.layers = 5;
  desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
  Image2D image(ctx, desc);
  std::vector<float> rgba(8 * 8 * 4 * 5);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<float>(i);
  upload_image(ctx, image, rgba.data(), rgba.size() * sizeof(float), 0, 5);
  for (std::uint32_t layer = 0; layer < 5; ++layer) {
    const auto back = decode_rgba(desc.format, readback_image(ctx, image, layer, 0));
    REQUIRE(std::equal(back.begin(), back.end(), rgba.begin() + layer * 8 * 8 * 4));
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu image: mip generation keeps a constant image constant at every level", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  for (VkFormat format : {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R8G8B8A8_UNORM}) {
    ImageDesc desc;
    desc.width = 37;  // not a power of two: levels 37x20, 18x10, 9x5, 4x2, 2x1, 1x1
    desc.height = 20;
    desc.layers = 2;
    desc.mip_levels = 0;
    desc.format = format;
    desc.debug_name = "constant mips";
    Image2D image(ctx, desc);
    REQUIRE(image.mip_levels() == 6);
    const float constants[2] = {0.375f, 0.8125f};
    for (std::uint32_t layer = 0; layer < 2; ++layer) {
      const auto texels = encode_rgba(format, constant_rgba(37 * 20, constants[layer]));
      upload_image(ctx, image, texels.data(), texels.size(), layer, 1);
    }
    generate_mipmaps(ctx, image);
    for (std::uint32_t layer = 0; layer < 2; ++layer) {
      const float expected = decode_rgba(format, encode_rgba(format, constant_rgba(1, constants[layer])))[0];
      for (std::uint32_t level = 0; level < image.mip_levels(); ++level) {
        const auto rgba = decode_rgba(format, readback_image(ctx, image, layer, level));
        REQUIRE(rgba.size() == std::size_t{image.level_width(level)} * image.level_height(level) * 4);
        for (std::size_t i = 0; i < rgba.size(); ++i) REQUIRE(rgba[i] == (i % 4 == 3 ? 1.0f : expected));
      }
    }
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu image: mip generation averages a checker", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  ImageDesc desc;
  desc.width = 4;
  desc.height = 4;
  desc.mip_levels = 0;
  desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  Image2D image(ctx, desc);
  std::vector<float> rgba(16 * 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const float c = (x + y) % 2 == 0 ? 1.0f : 0.0f;  // one-texel checker
      float* t = &rgba[static_cast<std::size_t>(y * 4 + x) * 4];
      t[0] = c;
      t[1] = 1.0f - c;
      t[2] = c * 0.25f;
      t[3] = 1.0f;
    }
  const auto texels = encode_rgba(desc.format, rgba);
  upload_image(ctx, image, texels.data(), texels.size());
  generate_mipmaps(ctx, image);
  for (std::uint32_t level = 1; level < 3; ++level) {
    const auto out = decode_rgba(desc.format, readback_image(ctx, image, 0, level));
    for (std::size_t t = 0; t < out.size() / 4; ++t) {
      REQUIRE(out[t * 4 + 0] == 0.5f);
      REQUIRE(out[t * 4 + 1] == 0.5f);
      REQUIRE(out[t * 4 + 2] == 0.125f);
      REQUIRE(out[t * 4 + 3] == 1.0f);
    }
  }
  // Four different texels average to their mean.
  ImageDesc small = desc;
  small.width = small.height = 2;
  Image2D quad(ctx, small);
  const std::vector<float> four = {0.0f, 1, 0, 1, 0.25f, 1, 0, 1, 0.5f, 1, 0, 1, 1.0f, 1, 0, 1};
  const auto four_texels = encode_rgba(small.format, four);
  upload_image(ctx, quad, four_texels.data(), four_texels.size());
  generate_mipmaps(ctx, quad);
  const auto mean = decode_rgba(small.format, readback_image(ctx, quad, 0, 1));
  REQUIRE(mean.size() == 4);
  CHECK(mean[0] == 0.4375f);
  CHECK(mean[1] == 1.0f);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu image: a compute shader samples a mip level and writes a storage image", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  ImageDesc desc;
  desc.width = 32;
  desc.height = 16;
  desc.layers = 2;
  desc.mip_levels = 0;
  desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  desc.debug_name = "sampled";
  Image2D texture(ctx, desc);
  const float constants[2] = {0.25f, 0.625f};
  for (std::uint32_t layer = 0; layer < 2; ++layer) {
    const auto texels = encode_rgba(desc.format, constant_rgba(32 * 16, constants[layer]));
    upload_image(ctx, texture, texels.data(), texels.size(), layer, 1);
  }
  generate_mipmaps(ctx, texture);
  Sampler sampler(ctx, SamplerDesc{}, "linear mips");

  const std::uint32_t w = 10, h = 6;
  ImageDesc target_desc;
  target_desc.width = w;
  target_desc.height = h;
  target_desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
  target_desc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
  target_desc.debug_name = "storage target";
  Image2D target(ctx, target_desc);
  Buffer out(ctx, w * h * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "samples");

  ComputePipeline pipeline(ctx, vkbtf::shaders::gpu_test_sample_comp,
                           {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                            {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                            {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                           sizeof(vkbtf::gpu_interface::GpuTestSamplePush), "sample test");
  DescriptorSet set = pipeline.make_descriptor_set(ctx);
  set.combined_image_sampler(0, texture.view(), sampler.handle())
      .storage_buffer(1, out)
      .storage_image(2, target.view());
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    pipeline.bind(cmd, set);
    pipeline.push(cmd, vkbtf::gpu_interface::GpuTestSamplePush{w, h, 1.0f, 2.0f});
    vkCmdDispatch(cmd, (w + 7) / 8, (h + 7) / 8, 1);
  });
  const auto samples = readback_vector<float>(ctx, out, w * h * 4);
  for (std::size_t t = 0; t < w * h; ++t) {
    REQUIRE(samples[t * 4] == Approx(constants[1]).margin(1e-6));
    REQUIRE(samples[t * 4 + 3] == Approx(1.0f).margin(1e-6));
  }
  const auto written = decode_rgba(target_desc.format, readback_image(ctx, target, 0, 0));
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const float* t = &written[(y * w + x) * 4];
      REQUIRE(t[0] == static_cast<float>(x));
      REQUIRE(t[1] == static_cast<float>(y));
      REQUIRE(t[2] == 7.0f);
    }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu image: BC-compressed blocks upload and read back bit for bit", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  CHECK(level_byte_size(VK_FORMAT_BC1_RGB_UNORM_BLOCK, 8, 8) == 4 * 8);
  CHECK(level_byte_size(VK_FORMAT_BC7_UNORM_BLOCK, 12, 5) == 3 * 2 * 16);  // partial blocks count whole
  CHECK(level_byte_size(VK_FORMAT_R16G16B16A16_SFLOAT, 3, 2) == 48);
  if (!ctx.enabled_features().textureCompressionBC) {
    WARN("BC texture compression unsupported on " << ctx.device_name() << ": upload not exercised");
    REQUIRE_NO_VALIDATION_MESSAGES(ctx);
    return;
  }
  std::mt19937 rng(3);
  for (VkFormat format : {VK_FORMAT_BC1_RGB_UNORM_BLOCK, VK_FORMAT_BC7_UNORM_BLOCK}) {
    ImageDesc desc;
    desc.width = 12;
    desc.height = 8;
    desc.layers = 2;
    desc.format = format;
    desc.debug_name = "bc";
    Image2D image(ctx, desc);
    const VkDeviceSize layer_bytes = level_byte_size(format, 12, 8);
    std::vector<std::byte> blocks(layer_bytes * 2);
    for (std::byte& b : blocks) b = static_cast<std::byte>(rng() & 0xff);
    upload_image(ctx, image, blocks.data(), blocks.size(), 0, 2);
    for (std::uint32_t layer = 0; layer < 2; ++layer) {
      const auto back = readback_image(ctx, image, layer, 0);
      REQUIRE(back.size() == layer_bytes);
      REQUIRE(std::equal(back.begin(), back.end(), blocks.begin() + static_cast<std::ptrdiff_t>(layer * layer_bytes)));
    }
  }
  // Precomputed mips: each level uploaded on its own (8x8, 4x4, 2x2 and 1x1 are 4, 1, 1, 1 blocks).
  ImageDesc desc;
  desc.width = desc.height = 8;
  desc.mip_levels = 0;
  desc.format = VK_FORMAT_BC1_RGB_UNORM_BLOCK;
  Image2D mipped(ctx, desc);
  std::vector<std::vector<std::byte>> levels;
  for (std::uint32_t level = 0; level < mipped.mip_levels(); ++level) {
    std::vector<std::byte> data(level_byte_size(desc.format, mipped.level_width(level), mipped.level_height(level)));
    for (std::byte& b : data) b = static_cast<std::byte>(rng() & 0xff);
    upload_image_level(ctx, mipped, level, data.data(), data.size());
    levels.push_back(std::move(data));
  }
  REQUIRE(levels.size() == 4);
  CHECK(levels[1].size() == 8);
  for (std::uint32_t level = 0; level < mipped.mip_levels(); ++level)
    REQUIRE(readback_image(ctx, mipped, 0, level) == levels[level]);
  CHECK_THROWS_WITH(upload_image_level(ctx, mipped, 4, levels[0].data(), 8), Catch::Contains("no mip level 4"));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu image: bad sizes and formats are clear errors", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  ImageDesc desc;
  desc.width = 8;
  desc.height = 8;
  desc.mip_levels = 5;
  desc.debug_name = "too many levels";
  CHECK_THROWS_WITH(Image2D(ctx, desc), Catch::Contains("image 'too many levels'") && Catch::Contains("at most 4"));
  desc.mip_levels = 1;
  desc.layers = ctx.limits().maxImageArrayLayers + 1;
  desc.debug_name = "too many layers";
  CHECK_THROWS_WITH(Image2D(ctx, desc), Catch::Contains("maxImageArrayLayers"));
  CHECK(full_mip_count(1, 1) == 1);
  CHECK(full_mip_count(256, 64) == 9);
  CHECK(full_mip_count(37, 20) == 6);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
