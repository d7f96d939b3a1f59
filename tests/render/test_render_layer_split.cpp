// Material layers split over several array images (docs/rendering.md, "Layer images"): the
// split's arithmetic; a small material split by a lowered per-image limit reads back in the split
// layout and renders exactly as in one image on every path (texture space, deferred, forward,
// tile set, to float rounding) and as the CPU decompression; materials past maxImageArrayLayers at the device's own
// limit (ubo151 at C = 24, bonn81 at C = 48 and 80, 8² texels) render the decompression too.
#include <catch2/catch.hpp>

#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/mesh_builtin.hpp"
#include "render/headless.hpp"
#include "render/material_gpu.hpp"
#include "render_interface.h"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

// Texture-space renders at sampled (view, light) pairs equal CompressedBtf::reconstruct within
// the half rounding of the stored terms (as in test_render_texture_space.cpp).
void check_sampled_directions(gpu::Context& ctx, const MaterialGpu& material, const CompressedBtf& file,
                              const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  const auto& views = file.info().views;
  const auto& lights = file.info().lights;
  for (const auto& [v, l] : pairs) {
    const Image got = render_texture_space_image(ctx, material, views[v], lights[l]);
    const Image want = file.reconstruct(v, l);
    const Image mag = test::stored_magnitude(file, v, l);
    REQUIRE(got.rgb.size() == want.rgb.size());
    for (std::size_t i = 0; i < want.rgb.size(); ++i) {
      INFO("view " << v << " light " << l << " value " << i << ": " << got.rgb[i] << " vs " << want.rgb[i]);
      REQUIRE(std::abs(double(got.rgb[i]) - double(want.rgb[i])) <= test::kHalfUnit * mag.rgb[i] + 1e-6);
    }
    CHECK(test::mean_value(want) > 1e-4);  // a lit image, not a trivially equal black one
  }
}

}  // namespace

TEST_CASE("render layer split: images and layers per image", "[render]") {
  // One image while V · n fits: the layout of before the split.
  CHECK(split_layers(81, 5, 2048).images == 1);
  CHECK(split_layers(81, 5, 2048).per_image == 5);
  CHECK(split_layers(81, 5, 0).per_image == 5);  // no limit
  // ubo151 at C = 24: 19 layers a view, 2869 in all; 13 of each view fit one image: 2 images of 10.
  CHECK(split_layers(151, 19, 2048).images == 2);
  CHECK(split_layers(151, 19, 2048).per_image == 10);
  CHECK(split_layers(151, 114, 2048).images == 9);  // C = 150 = L − 1
  CHECK(split_layers(151, 114, 2048).per_image == 13);
  CHECK(split_layers(81, 37, 2048).images == 2);  // bonn81, C = 48
  CHECK(split_layers(81, 37, 2048).per_image == 19);
  CHECK(split_layers(81, 61, 2048).images == 3);  // bonn81, C = 80
  CHECK(split_layers(81, 61, 2048).per_image == 21);
  CHECK(split_layers(2049, 1, 2048).images == 0);  // not one layer of every view fits
  // In general: every image within the limit, the fewest images, every layer placed, and fewer
  // padding layers a view than images.
  for (const std::size_t V : {1u, 13u, 81u, 151u})
    for (const std::uint32_t A : {std::uint32_t(V), std::uint32_t(2 * V + 1), 700u, 2048u})
      for (std::uint32_t n = 1; n <= 120; ++n) {
        const LayerSplit s = split_layers(V, n, A);
        const std::uint32_t most = std::min<std::uint32_t>(n, A / static_cast<std::uint32_t>(V));
        INFO("V " << V << " n " << n << " A " << A);
        REQUIRE(s.per_image * V <= A);
        REQUIRE(s.images == (n + most - 1) / most);
        REQUIRE(s.images * s.per_image >= n);
        REQUIRE(s.images * s.per_image - n < s.images);
        if (V * n <= A) REQUIRE((s.images == 1 && s.per_image == n));
      }
  const MaterialGpuSize size = material_gpu_size(8, 8, 151, 151, 24, 0, 2048);
  CHECK(size.layers == 2869);
  CHECK(size.split.images == 2);
  CHECK(size.image_layers == 1510);
  const std::uint64_t texels = 64 + 16 + 4 + 1;
  CHECK(size.image_bytes == texels * 8 * 1510);
  CHECK(size.layer_bytes == 2 * size.image_bytes);
}

TEST_CASE("render layer split: a material over 4 images renders as in one, on every path", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_layer_split");
  // test13, C = 12: 10 layers a view; at most 39 layers an image: 3 of each view, 4 images.
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 8, test13(), 12, Storage::Half);
  CompressedBtf file(path);
  MaterialSource source = MaterialGpu::source_of(file);
  const MaterialGpu one(ctx, source);
  source.max_layers_per_image = 39;
  const MaterialGpu split(ctx, source);
  REQUIRE(one.layer_image_count() == 1);
  REQUIRE(one.size().split.per_image == 10);
  REQUIRE(split.layer_image_count() == 4);
  REQUIRE(split.size().split.per_image == 3);
  REQUIRE(split.layers(3).layers() == 39);

  // View v's layer k is layer 3v + k % 3 of image k / 3, at every level; the last image's padding
  // layers (k = 10, 11: 4 · 3 places for 10 layers) hold zeros.
  for (const std::uint32_t v : {0u, 7u, 12u})
    for (std::uint32_t k = 0; k < 12; ++k)
      for (const std::uint32_t level : {0u, 2u}) {
        auto& image = const_cast<gpu::Image2D&>(split.layers(k / 3));
        const auto got = gpu::readback_image(ctx, image, 3 * v + k % 3, level);
        INFO("view " << v << " layer " << k << " level " << level);
        if (k < 10) {
          const auto want = gpu::readback_image(ctx, const_cast<gpu::Image2D&>(one.layers()), 10 * v + k, level);
          REQUIRE((got == want));
        } else {
          for (const float x : gpu::decode_rgba(VK_FORMAT_R16G16B16A16_SFLOAT, got)) REQUIRE(x == 0.0f);
        }
      }

  const std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 0}, {3, 12}, {8, 2}, {12, 9}};
  check_sampled_directions(ctx, split, file, pairs);
  // The same texels fetched and summed in the same order: equal up to the rounding of another
  // compiled pipeline (the split one picks each layer's image in a branch).
  constexpr double kSame = 1e-5;
  for (const auto& [v, l] : pairs) {
    const auto& d = file.info();
    CHECK(test::max_abs_difference(render_texture_space_image(ctx, split, d.views[v], d.lights[l]),
                                   render_texture_space_image(ctx, one, d.views[v], d.lights[l])) <= kSame);
  }
  // A sphere: the fragments of one draw locate many different views, the image index stays the
  // layer's. Deferred and forward, compressed and tile set: the same image.
  SceneParams scene;
  scene.width = scene.height = 48;
  scene.uv_scale = 3.0f;
  scene.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(40, 50), glm::vec3(1.0f)},
                  Light{LightType::Point, glm::vec3(2.0f, 2.0f, 1.0f), glm::vec3(6.0f)}};
  const Mesh sphere = make_builtin_mesh("sphere");
  MaterialSource tiles = MaterialGpu::source_of(file);
  tiles.kind = MaterialKind::TileSet;
  tiles.tile_size = 2;  // the 8 x 8 layers as a 4T x 4T atlas
  tiles.seed32 = 77;
  const MaterialGpu tiles_one(ctx, tiles);
  tiles.max_layers_per_image = 39;
  const MaterialGpu tiles_split(ctx, tiles);
  REQUIRE(tiles_split.layer_image_count() == 4);
  for (const auto shading : {SceneParams::Shading::Deferred, SceneParams::Shading::Forward}) {
    scene.shading = shading;
    INFO((shading == SceneParams::Shading::Deferred ? "deferred" : "forward"));
    const Image a = render_mesh_image(ctx, one, sphere, scene);
    CHECK(test::mean_value(a) > 1e-3);
    CHECK(test::max_abs_difference(render_mesh_image(ctx, split, sphere, scene), a) <= kSame);
    const Image t = render_mesh_image(ctx, tiles_one, sphere, scene);
    CHECK(test::mean_value(t) > 1e-3);
    CHECK(test::max_abs_difference(render_mesh_image(ctx, tiles_split, sphere, scene), t) <= kSame);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render layer split: ubo151 at C = 24 and bonn81 at C = 48 and 80 render the decompression",
          "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_layer_split_large");
  const std::uint32_t A = ctx.limits().maxImageArrayLayers;
  struct Case {
    const char* name;
    DirectionSet dirs;
    int components;
  };
  for (const Case& c : {Case{"ubo151", ubo151(), 24}, Case{"bonn81", bonn81(), 48}, Case{"bonn81", bonn81(), 80}}) {
    INFO(c.name << " C = " << c.components);
    const auto path =
        test::make_compressed_material(dir / (std::string(c.name) + "_" + std::to_string(c.components) + ".exr"),
                                       "knit", 8, c.dirs, c.components, Storage::Half);
    CompressedBtf file(path);
    const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
    const std::size_t V = c.dirs.size();
    const std::uint32_t n = layers_per_view(c.components);
    CHECK(material.size().layers == V * n);
    CHECK(material.layer_image_count() == split_layers(V, n, A).images);
    if (A <= 2048) CHECK(material.layer_image_count() >= 2);  // past one image's layers on such a device
    const std::size_t last = V - 1;
    check_sampled_directions(ctx, material, file, {{0, 0}, {last, last / 2}, {V / 2, 3}, {V / 3, last}});
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
