// GPU core: a triangle drawn with dynamic rendering into an offscreen target covers exactly the
// pixels whose centres lie inside it (colour and depth read back), and GPU timestamps.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

#include "gpu/barriers.hpp"
#include "gpu/buffer.hpp"
#include "gpu/graphics.hpp"
#include "gpu/pipeline.hpp"
#include "gpu/timestamps.hpp"
#include "gpu_test_context.hpp"
#include "gpu_test_interface.h"
#include "vkbtf_test_shaders.hpp"

using namespace vkbtf::gpu;

namespace {

// Signed twice-area of (a, b, p): positive on one side of the edge a->b.
float edge(const float* a, const float* b, float px, float py) {
  return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
}

}  // namespace

TEST_CASE("gpu graphics: a triangle covers the pixels inside it, colour and depth", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  const std::uint32_t w = 64, h = 48;
  // Clip space: y = -0.6 is near the top of the image (Vulkan's y points down).
  const std::vector<float> vertices = {-0.7f, -0.6f, 0.5f, -0.6f, 0.1f, 0.8f};
  Buffer vertex_buffer = create_buffer_with_data(ctx, std::span<const float>(vertices),
                                                 VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "triangle vertices");
  RenderTarget target(ctx, w, h, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, "triangle");

  GraphicsPipelineDesc desc;
  desc.vertex_spirv = vkbtf::shaders::gpu_test_triangle_vert;
  desc.fragment_spirv = vkbtf::shaders::gpu_test_triangle_frag;
  desc.push_constant_size = sizeof(vkbtf::gpu_interface::GpuTestTrianglePush);
  desc.vertex_input.bindings = {{0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertex_input.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}};
  desc.color_format = VK_FORMAT_R8G8B8A8_UNORM;
  desc.depth_format = VK_FORMAT_D32_SFLOAT;
  desc.debug_name = "triangle";
  GraphicsPipeline pipeline(ctx, desc);

  vkbtf::gpu_interface::GpuTestTrianglePush push{};
  push.color = {1.0f, 0.2f, 0.6f, 1.0f};
  push.depth = 0.25f;
  GpuTimestamps timer(ctx, 4);
  const auto submitted = std::chrono::steady_clock::now();
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.begin(cmd, "triangle");
    target.begin(cmd, {0.4f, 0.0f, 0.0f, 1.0f}, 1.0f);
    pipeline.bind(cmd);
    pipeline.push(cmd, push);
    const VkBuffer vb = vertex_buffer.handle();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    target.end(cmd);
    timer.end(cmd);
  });
  const double submit_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted).count();

  const auto color = target.readback_color(ctx);
  const auto depth_bytes = target.readback_depth(ctx);
  REQUIRE(color.size() == w * h * 4);
  REQUIRE(depth_bytes.size() == w * h * 4);
  std::vector<float> depth(w * h);
  std::memcpy(depth.data(), depth_bytes.data(), depth_bytes.size());
  const float* a = &vertices[0];
  const float* b = &vertices[2];
  const float* c = &vertices[4];
  int inside_count = 0, checked = 0;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const float px = (static_cast<float>(x) + 0.5f) / w * 2.0f - 1.0f;
      const float py = (static_cast<float>(y) + 0.5f) / h * 2.0f - 1.0f;
      const float e0 = edge(a, b, px, py), e1 = edge(b, c, px, py), e2 = edge(c, a, px, py);
      const float margin = 1e-3f;
      const bool inside = e0 > margin && e1 > margin && e2 > margin;
      const bool outside = e0 < -margin || e1 < -margin || e2 < -margin;
      if (!inside && !outside) continue;  // a centre on an edge: the tie-break rule decides
      ++checked;
      const std::byte* t = &color[(y * w + x) * 4];
      INFO("pixel " << x << ", " << y << (inside ? " inside" : " outside"));
      if (inside) {
        ++inside_count;
        REQUIRE(std::to_integer<int>(t[0]) == 255);
        REQUIRE(std::to_integer<int>(t[1]) == 51);
        REQUIRE(std::to_integer<int>(t[2]) == 153);
        REQUIRE(depth[y * w + x] == 0.25f);
      } else {
        REQUIRE(std::to_integer<int>(t[0]) == 102);
        REQUIRE(std::to_integer<int>(t[1]) == 0);
        REQUIRE(std::to_integer<int>(t[2]) == 0);
        REQUIRE(depth[y * w + x] == 1.0f);
      }
      REQUIRE(std::to_integer<int>(t[3]) == 255);
    }
  CHECK(checked > static_cast<int>(w * h) - 200);
  // The triangle's area is 0.84 of the 4-unit clip square: about 21 % of the pixels.
  CHECK(std::abs(inside_count - 0.21 * w * h) < 0.02 * w * h);
  // Orientation: the apex (y = +0.8) is near the bottom row, the base near the top.
  CHECK(std::to_integer<int>(color[((h - 10) * w + 35) * 4 + 1]) == 51);
  CHECK(std::to_integer<int>(color[(2 * w + 35) * 4 + 1]) == 0);

  const auto times = timer.results();
  if (timer.supported()) {
    REQUIRE(times.size() == 1);
    CHECK(times[0].name == "triangle");
    // The timed pass ran inside the submission: a wrong tick period or a reversed pair fails this.
    CHECK(times[0].ms >= 0.0);
    CHECK(times[0].ms <= submit_ms);
  } else {
    CHECK(times.empty());
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu graphics: a fragment shader samples a texture with uv (0,0) at the top-left", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  // 2x2 texture, row 0 on top: red, green / blue, white.
  const std::vector<float> texels = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
  ImageDesc desc;
  desc.width = desc.height = 2;
  desc.format = VK_FORMAT_R8G8B8A8_UNORM;
  desc.debug_name = "quadrants";
  Image2D texture(ctx, desc);
  const auto bytes = encode_rgba(desc.format, texels);
  upload_image(ctx, texture, bytes.data(), bytes.size());
  SamplerDesc nearest;
  nearest.filter = VK_FILTER_NEAREST;
  nearest.mipmaps = false;
  Sampler sampler(ctx, nearest, "nearest");

  GraphicsPipelineDesc pdesc;
  pdesc.vertex_spirv = vkbtf::shaders::gpu_test_fullscreen_vert;
  pdesc.fragment_spirv = vkbtf::shaders::gpu_test_textured_frag;
  pdesc.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}};
  pdesc.color_format = VK_FORMAT_R8G8B8A8_UNORM;
  pdesc.debug_name = "textured";
  GraphicsPipeline pipeline(ctx, pdesc);
  DescriptorSet set = pipeline.make_descriptor_set(ctx);
  set.combined_image_sampler(0, texture.view(), sampler.handle());

  const std::uint32_t size = 8;
  RenderTarget target(ctx, size, size, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, "textured");
  CHECK_FALSE(target.has_depth());
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    target.begin(cmd, {0.0f, 0.0f, 0.0f, 0.0f});
    pipeline.bind(cmd, set);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    target.end(cmd);
  });
  const auto pixels = target.readback_color(ctx);
  REQUIRE(pixels.size() == size * size * 4);
  for (std::uint32_t y = 0; y < size; ++y)
    for (std::uint32_t x = 0; x < size; ++x) {
      const std::size_t texel = (y < size / 2 ? 0 : 2) + (x < size / 2 ? 0 : 1);
      INFO("pixel " << x << ", " << y);
      for (int ch = 0; ch < 4; ++ch)
        REQUIRE(std::to_integer<int>(pixels[(y * size + x) * 4 + ch]) == (texels[texel * 4 + ch] > 0 ? 255 : 0));
    }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("gpu timestamps: passes are timed in order, inside the submission's wall time", "[gpu]") {
  Context& ctx = vkbtf::test::gpu_context();
  GpuTimestamps timer(ctx, 3);
  CHECK(timer.supported() == (ctx.timestamp_valid_bits() > 0));
  Buffer buffer(ctx, 1 << 20, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly, "timed");
  const auto submitted = std::chrono::steady_clock::now();
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.begin(cmd, "fill");
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 7u);
    timer.end(cmd);
    barrier_all(cmd);
    timer.begin(cmd, "fill again");
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 9u);
    timer.end(cmd);
    CHECK_THROWS_WITH(timer.end(cmd), Catch::Contains("without begin"));
  });
  const double submit_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted).count();
  const auto times = timer.results();
  if (timer.supported()) {
    REQUIRE(times.size() == 2);
    CHECK(times[0].name == "fill");
    CHECK(times[1].name == "fill again");
    // Both passes ran, one after the other, inside the submission.
    CHECK(times[0].ms >= 0.0);
    CHECK(times[1].ms >= 0.0);
    CHECK(times[0].ms + times[1].ms <= submit_ms);
  }
  CHECK(readback_vector<std::uint32_t>(ctx, buffer, 4) == std::vector<std::uint32_t>(4, 9u));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
