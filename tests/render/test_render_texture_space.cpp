// Renderer exactness: the texture-space pass at sampled directions reproduces the decompressed
// image (CompressedBtf::reconstruct) within the half storage rounding (layers and weights are
// halves on the GPU), and a flat quad seen
// straight down by an orthographic camera, lit by a directional light at sampled directions,
// renders it within a stated rasterisation + filtering tolerance.
#include <catch2/catch.hpp>

#include <cmath>

#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/mesh_builtin.hpp"
#include "render/direction_lookup.hpp"
#include "render/headless.hpp"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

using test::kHalfUnit;
using test::stored_magnitude;

TEST_CASE("render texture space: sampled directions reproduce the decompressed image", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_ts");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 6, Storage::Half);
  CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const auto& views = file.info().views;
  const auto& lights = file.info().lights;
  double worst_ratio = 0;
  for (const auto& [v, l] :
       std::vector<std::pair<std::size_t, std::size_t>>{{0, 0}, {0, 7}, {3, 12}, {8, 2}, {12, 9}, {5, 5}}) {
    const Image got = render_texture_space_image(ctx, material, views[v], lights[l]);
    const Image want = file.reconstruct(v, l);
    const Image mag = stored_magnitude(file, v, l);
    REQUIRE(got.width == want.width);
    REQUIRE(got.height == want.height);
    for (std::size_t i = 0; i < want.rgb.size(); ++i) {
      const double d = std::abs(double(got.rgb[i]) - double(want.rgb[i]));
      const double bound = kHalfUnit * mag.rgb[i] + 1e-6;
      worst_ratio = std::max(worst_ratio, d / bound);
      INFO("view " << v << " light " << l << " value " << i << ": " << got.rgb[i] << " vs " << want.rgb[i]);
      REQUIRE(d <= bound);
    }
    CHECK(test::mean_value(want) > 1e-3);  // a lit image, not a trivially equal black one
  }
  WARN("texture space: worst |render - reconstruct| = " << worst_ratio << " of the half rounding bound");
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render mesh: an orthographic top view of a flat quad renders the decompressed image", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_quad");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 6, Storage::Half);
  CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const Mesh plane = make_builtin_mesh("plane");
  SceneParams scene;
  scene.width = scene.height = 32;  // one pixel per texel: the plane spans [-1, 1]²
  scene.camera.elevation_deg = 90.0;
  scene.camera.azimuth_deg = 0.0;
  scene.camera.distance = 3.0;
  scene.camera.orthographic = true;
  scene.camera.ortho_half_height = 1.0;
  const auto& lights = file.info().lights;
  double worst = 0;
  for (const std::size_t l : {0u, 4u, 9u}) {
    // View 0 of test13 is straight down (θ = 0).
    REQUIRE(file.info().views[0].theta_deg == 0.0);
    scene.lights = {Light{LightType::Directional,
                          direction_from_azimuth_elevation(lights[l].phi_deg, 90.0 - lights[l].theta_deg),
                          glm::vec3(1.0f)}};
    const Image got = render_mesh_image(ctx, material, plane, scene);
    const Image want = file.reconstruct(0, l);
    const double mean = test::mean_value(want);
    REQUIRE(mean > 1e-3);
    // Tolerance: 0.5 % of the mean radiance plus the half rounding (sample positions from
    // interpolated uvs and the level of detail are exact only to float rounding).
    const Image mag = stored_magnitude(file, 0, l);
    for (std::size_t i = 0; i < want.rgb.size(); ++i) {
      const double d = std::abs(double(got.rgb[i]) - double(want.rgb[i]));
      worst = std::max(worst, d / mean);
      INFO("light " << l << " value " << i << " (pixel " << i / 3 % 32 << ", " << i / 96 << "): " << got.rgb[i]
                    << " vs " << want.rgb[i]);
      REQUIRE(d <= 5e-3 * mean + kHalfUnit * mag.rgb[i]);
    }
  }
  WARN("orthographic quad: worst |render - reconstruct| = " << worst * 100 << " % of the mean radiance");
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render texture space: between samples the render equals the CPU blend of 3 x 3 images", "[render][gpu]") {
  // Both light blends: the cosine blend weighs light j by w_j · cos θ / cos θ_j (the reflectance
  // blended, the true cosine applied), the paper's by w_j.
  const LightBlend blend = GENERATE(LightBlend::Cosine, LightBlend::Paper);
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_ts_blend");
  const auto path = test::make_compressed_material(dir / "m.exr", "weave", 16, test13(), 4, Storage::Half);
  CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const DirectionLookup& views = *material.view_directions().lookup;
  const DirectionLookup& lights = *material.light_directions().lookup;
  const std::vector<std::pair<Direction, Direction>> pairs = {
      {{0.09, 90}, {0.0, 0}},  {{0.0, 0}, {0.09, 90}}, {{0.09, 270}, {0.05, 180}}, {{12, 33}, {47, 201}},
      {{29.9, 0}, {30.1, 60}}, {{44, 359}, {59, 118}}, {{65, 10}, {80, 200}},      {{1, 45}, {89, 300}}};
  for (const auto& [v, l] : pairs) {
    const auto wv = views.locate(glm::dvec3(local_direction(v)));
    const auto wl = lights.locate(glm::dvec3(local_direction(l)));
    const double cos_light = std::max(0.0, double(local_direction(l).z));
    Image want(16, 16), mag(16, 16);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const auto vi = static_cast<std::size_t>(wv.vertex[i]), lj = static_cast<std::size_t>(wl.vertex[j]);
        const double w =
            wv.weight[i] * wl.weight[j] *
            (blend == LightBlend::Cosine ? cos_light / light_blend_cosine(material.light_directions().set[lj]) : 1.0);
        if (w == 0) continue;
        const Image img = file.reconstruct(vi, lj);
        const Image m = stored_magnitude(file, vi, lj);
        for (std::size_t k = 0; k < img.rgb.size(); ++k) {
          want.rgb[k] += static_cast<float>(w * img.rgb[k]);
          mag.rgb[k] += static_cast<float>(w * m.rgb[k]);
        }
      }
    const Image got = render_texture_space_image(ctx, material, v, l, 1.0f, blend);
    // The half storage rounding of the blended terms (layers and weights are halves on the GPU),
    // and 1e-4 of the mean for the blend weights computed in float on the GPU, in double here.
    const double mean = test::mean_value(want);
    INFO("view " << v.theta_deg << ", " << v.phi_deg << " light " << l.theta_deg << ", " << l.phi_deg << ": max |diff| "
                 << test::max_abs_difference(got, want) << ", mean " << mean);
    for (std::size_t k = 0; k < want.rgb.size(); ++k) {
      const double d = std::abs(double(got.rgb[k]) - double(want.rgb[k]));
      INFO("value " << k << ": " << got.rgb[k] << " vs " << want.rgb[k]);
      REQUIRE(d <= kHalfUnit * mag.rgb[k] + 1e-4 * mean + 1e-6);
    }
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
