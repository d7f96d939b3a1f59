// Renderer material upload: packed layer count and sizes, the device-limit checks (clear errors
// before any upload), the uploaded layers and weights read back, and the GLSL tiling hash against
// engine/synth/tiling.cpp bit for bit.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include "compress/compressed_file.hpp"
#include "core/error.hpp"
#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/pipeline.hpp"
#include "gpu/gpu_test_context.hpp"
#include "render/material_gpu.hpp"
#include "render_interface.h"
#include "render_test_interface.h"
#include "render_test_support.hpp"
#include "support.hpp"
#include "synth/atlas.hpp"
#include "synth/tiling.hpp"
#include "vkbtf_test_shaders.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

TEST_CASE("render material: layers per view and sizes", "[render]") {
  CHECK(layers_per_view(1) == 2);  // 6 scalars
  CHECK(layers_per_view(5) == 5);  // 18 scalars: 5 layers instead of 6
  CHECK(layers_per_view(16) == 13);
  CHECK(weight_texels_per_pair(3) == 1);  // mean + 3 weights, 8 halves a texel
  CHECK(weight_texels_per_pair(7) == 1);
  CHECK(weight_texels_per_pair(8) == 2);
  CHECK(weight_texels_per_pair(64) == 9);
  const MaterialGpuSize s = material_gpu_size(64, 32, 81, 81, 5, 1000);
  CHECK(s.layers == 81 * 5);
  CHECK(s.mip_levels == 7);
  // 64x32 + 32x16 + ... + 1x1 texels, 8 bytes each, per layer.
  const std::uint64_t texels = 2048 + 512 + 128 + 32 + 8 + 2 + 1;
  CHECK(s.layer_bytes == texels * 8 * 81 * 5);
  // C = 5: 6 halves in one RGBA32UI texel per (view, light), one table per light blend.
  CHECK(s.weight_bytes == kLightBlendTables * 81u * 81u * 1u * 16u);
  CHECK(s.total_bytes() == s.layer_bytes + s.weight_bytes + 1000);
  // A materialised 1024² BTF at 81 views and C = 5 is ≈ 3.8 GiB... of layers (docs/design.md §6 names
  // the 81 × 81-image case; here the per-view PCA layers of a 1024² material are 4.2 GiB with mips).
  const MaterialGpuSize big = material_gpu_size(1024, 1024, 81, 81, 5);
  CHECK(big.layer_bytes > (std::uint64_t(4) << 30));
}

TEST_CASE("render material: sizes beyond the device's limits are clear errors", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  const auto& lim = ctx.limits();
  const std::uint32_t A = lim.maxImageArrayLayers;
  // More views than one image's layers: not even one layer of every view fits an image.
  MaterialGpuSize layers = material_gpu_size(8, 8, A + 1, 3, 1, 0, A);
  CHECK_THROWS_WITH(check_material_fits(ctx, layers, 1, "m.exr"),
                    Catch::StartsWith("m.exr: ") && Catch::Contains("maxImageArrayLayers"));
  // A views at C = 30 (24 layers a view): one layer of each view an image, 24 images > 16.
  MaterialGpuSize images = material_gpu_size(8, 8, A, 3, 30, 0, A);
  REQUIRE(images.split.images == 24);
  CHECK_THROWS_WITH(check_material_fits(ctx, images, 30, "m.exr"),
                    Catch::StartsWith("m.exr: ") && Catch::Contains("24 array images") &&
                        Catch::Contains("at most " + std::to_string(VKBTF_RENDER_MAX_LAYER_IMAGES)));
  // Views × layers past maxImageArrayLayers but within 16 images fits (ubo151 at C = 24).
  CHECK_NOTHROW(check_material_fits(ctx, material_gpu_size(8, 8, 151, 151, 24, 0, A), 24, "m.exr"));
  MaterialGpuSize wide = material_gpu_size(lim.maxImageDimension2D + 1, 8, 1, 3, 1, 0, A);
  CHECK_THROWS_WITH(check_material_fits(ctx, wide, 1, "m.exr"), Catch::Contains("maxImageDimension2D"));
  // 200 views x 5 layers of 8192²: far too big for memory, named with what it needs.
  MaterialGpuSize heavy = material_gpu_size(8192, 8192, 200, 3, 5, 0, A);
  CHECK_THROWS_WITH(check_material_fits(ctx, heavy, 5, "m.exr"),
                    Catch::Contains("maxMemoryAllocationSize") || Catch::Contains("heap"));
  MaterialGpuSize ok = material_gpu_size(32, 32, 13, 13, 4, 0, A);
  CHECK_NOTHROW(check_material_fits(ctx, ok, 4, "m.exr"));
  CHECK_THROWS_WITH(check_material_fits(ctx, ok, 0, "m.exr"), Catch::Contains("components"));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render material: uploaded layers hold mean and eigen-textures packed, weights in order", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_material");
  const auto path = test::make_compressed_material(dir / "m.exr", "knit", 16, test13(), 5, Storage::Half);
  CompressedBtf file(path);
  MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  REQUIRE(material.size().layers == 13 * 5);
  REQUIRE(material.layers().mip_levels() == 5);
  const std::size_t view = 7;
  const CompressedBtf::ViewBasis basis = file.read_view(view);
  // Scalar s of the view is layer s / 4, channel s % 4 (mean RGB, e1 RGB, ...): exact in half.
  gpu::Image2D& layers = const_cast<gpu::Image2D&>(material.layers());
  for (std::uint32_t layer = 0; layer < 5; ++layer) {
    const auto texels =
        gpu::decode_rgba(VK_FORMAT_R16G16B16A16_SFLOAT, gpu::readback_image(ctx, layers, 7 * 5 + layer, 0));
    for (std::uint32_t c = 0; c < 4; ++c) {
      const std::uint32_t s = 4 * layer + c;
      for (std::size_t t = 0; t < 256; t += 37) {
        const float expected =
            s >= 18 ? 0.0f : (s < 3 ? basis.mean.rgb[t * 3 + s] : basis.eigen[s / 3 - 1].rgb[t * 3 + s % 3]);
        INFO("layer " << layer << " channel " << c << " texel " << t);
        REQUIRE(texels[t * 4 + c] == expected);
      }
    }
  }
  // Level 1 of the mean is the 2x2 box average of level 0 (a linear blit of an even size).
  const auto l0 = gpu::decode_rgba(VK_FORMAT_R16G16B16A16_SFLOAT, gpu::readback_image(ctx, layers, 35, 0));
  const auto l1 = gpu::decode_rgba(VK_FORMAT_R16G16B16A16_SFLOAT, gpu::readback_image(ctx, layers, 35, 1));
  const float avg = 0.25f * (l0[0] + l0[4] + l0[16 * 4] + l0[17 * 4]);
  CHECK(std::abs(l1[0] - avg) <= 2e-3f * std::abs(avg) + 1e-6f);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render tiling hash: GLSL equals engine/synth/tiling.cpp on many coordinates", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::int32_t> any(INT32_MIN, INT32_MAX), small(-300, 300);
  const std::size_t n = 20000;
  std::vector<std::int32_t> coords(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool near = i % 2 == 0;
    coords[2 * i] = near ? small(rng) : any(rng);
    coords[2 * i + 1] = near ? small(rng) : any(rng);
  }
  for (const std::uint64_t seed : {std::uint64_t(0), std::uint64_t(1), std::uint64_t(0x123456789abcdefull)}) {
    const auto seed32 = static_cast<std::uint32_t>(seed) ^ static_cast<std::uint32_t>(seed >> 32);
    gpu::Buffer in = gpu::create_buffer_with_data(ctx, std::span<const std::int32_t>(coords),
                                                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "hash coords");
    gpu::Buffer out(ctx, n * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::GpuOnly, "hash out");
    gpu::ComputePipeline pipe(ctx, shaders::render_test_hash_comp,
                              {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                              sizeof(gpu_interface::RenderTestHashPush), "hash");
    auto set = pipe.make_descriptor_set(ctx);
    set.storage_buffer(0, in).storage_buffer(1, out);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      pipe.bind(cmd, set);
      pipe.push(cmd, gpu_interface::RenderTestHashPush{static_cast<std::uint32_t>(n), seed32});
      gpu::dispatch_items(cmd, n, 64);
    });
    const auto got = gpu::readback_vector<std::int32_t>(ctx, out, 4 * n);
    std::size_t ones = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t x = coords[2 * i], y = coords[2 * i + 1];
      INFO("seed " << seed << " coordinate " << x << ", " << y);
      REQUIRE(got[4 * i] == synth::hashed_horizontal_edge(x, y, seed));
      REQUIRE(got[4 * i + 1] == synth::hashed_vertical_edge(x, y, seed));
      const synth::Texel cell = synth::atlas_cell(synth::hashed_tile(x, y, seed));
      REQUIRE(got[4 * i + 2] == cell.x);
      REQUIRE(got[4 * i + 3] == cell.y);
      ones += static_cast<std::size_t>(got[4 * i]);
    }
    CHECK(ones > n / 3);  // both colours occur
    CHECK(ones < 2 * n / 3);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
