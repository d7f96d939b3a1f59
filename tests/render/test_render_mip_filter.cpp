// RendererOptions::nearest_mip_level: where the material is magnified both mip filters read level
// 0 only, so the images are identical; where it is minified the nearest level differs from the
// blend of two levels, but only by the blend (a small mean difference).
#include <catch2/catch.hpp>

#include "gpu/gpu_test_context.hpp"
#include "io/mesh.hpp"
#include "render/headless.hpp"
#include "render/material_gpu.hpp"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

SceneParams plane_scene(double elevation, double distance, float uv_scale) {
  SceneParams s;
  s.width = 64;
  s.height = 64;
  s.camera = {-90, elevation, distance, 40, false, 1};
  s.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(30, 60), glm::vec3(1.0f)}};
  s.uv_scale = uv_scale;
  return s;
}

double mean_abs_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
  return sum / static_cast<double>(a.rgb.size());
}

}  // namespace

TEST_CASE(
    "render mip filter: the nearest level equals trilinear when magnified and differs only a little when minified",
    "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_mip");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 3, Storage::Half);
  const CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const Mesh plane = load_mesh("builtin:plane");

  SECTION("magnified: identical") {
    SceneParams s = plane_scene(75, 2.5, 1);
    const Image blended = render_mesh_image(ctx, material, plane, s);
    s.nearest_mip_level = true;
    const Image nearest = render_mesh_image(ctx, material, plane, s);
    REQUIRE(test::mean_value(blended) > 1e-3);
    CHECK(test::max_abs_difference(blended, nearest) == 0.0);
  }
  SECTION("minified: different, by little") {
    SceneParams s = plane_scene(30, 6, 16);
    const Image blended = render_mesh_image(ctx, material, plane, s);
    s.nearest_mip_level = true;
    const Image nearest = render_mesh_image(ctx, material, plane, s);
    const double mean = test::mean_value(blended);
    REQUIRE(mean > 1e-3);
    const double diff = mean_abs_difference(blended, nearest);
    INFO("mean |difference| " << diff << " of a mean value " << mean);
    CHECK(diff > 0.0);
    CHECK(diff < 0.1 * mean);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
