// Renderer lights: several lights add up, a light below the horizon gives 0, a point light falls
// off as 1/r² (at the pixel straight below it, it equals a directional light of intensity I/r²
// from straight up), and intensity scales linearly.
#include <catch2/catch.hpp>

#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/mesh_builtin.hpp"
#include "render/headless.hpp"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

TEST_CASE("render lights: sums, horizon, point-light falloff", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_lights");
  const auto path = test::make_compressed_material(dir / "m.exr", "weave", 16, test13(), 4, Storage::Half);
  const CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const Mesh plane = make_builtin_mesh("plane");
  SceneParams scene;
  scene.width = scene.height = 32;
  scene.camera = {-90.0, 60.0, 3.0, 40.0, false, 1.0};
  auto render = [&](std::vector<Light> lights) {
    scene.lights = std::move(lights);
    return render_mesh_image(ctx, material, plane, scene);
  };
  const Light a{LightType::Directional, direction_from_azimuth_elevation(30, 50), glm::vec3(1.0f)};
  const Light b{LightType::Directional, direction_from_azimuth_elevation(200, 35), glm::vec3(0.5f, 1.0f, 2.0f)};
  const Image ia = render({a}), ib = render({b}), iab = render({a, b});
  REQUIRE(test::mean_value(ia) > 1e-3);
  double worst = 0;
  for (std::size_t i = 0; i < iab.rgb.size(); ++i)
    worst = std::max(worst, std::abs(double(iab.rgb[i]) - double(ia.rgb[i]) - double(ib.rgb[i])));
  CHECK(worst <= 1e-5 * (1.0 + test::mean_value(iab)));

  Light doubled = a;
  doubled.radiance = glm::vec3(2.0f);
  const Image i2 = render({doubled});
  for (std::size_t i = 0; i < i2.rgb.size(); ++i)
    REQUIRE(std::abs(i2.rgb[i] - 2.0f * ia.rgb[i]) <= 1e-6f + 1e-6f * ia.rgb[i]);

  const Image below =
      render({Light{LightType::Directional, direction_from_azimuth_elevation(30, -10), glm::vec3(1.0f)}});
  for (float v : below.rgb) REQUIRE(v == 0.0f);

  // Straight down view of the plane's centre: the point light at height 200 above it against a
  // directional light from straight up with intensity 1/200². Orthographic so the centre pixel sees
  // the same texel with the same view direction in both.
  scene.camera = {0.0, 90.0, 3.0, 40.0, true, 1.0};
  const Image point = render({Light{LightType::Point, glm::vec3(0.0f, 200.0f, 0.0f), glm::vec3(1.0f)}});
  const Image up =
      render({Light{LightType::Directional, direction_from_azimuth_elevation(0, 90), glm::vec3(1.0f / 40000.0f)}});
  for (int y = 15; y <= 16; ++y)
    for (int x = 15; x <= 16; ++x)
      for (int c = 0; c < 3; ++c) {
        // The pixel centres lie 0.03 from the plane's centre: the light's direction there is
        // within 0.01° of straight up (the barycentric weights move by < 1e-3 from the sample).
        const float want = up.at(x, y)[c];
        INFO("pixel " << x << ", " << y << " channel " << c << ": point " << point.at(x, y)[c] << " directional "
                      << want);
        CHECK(std::abs(point.at(x, y)[c] - want) <= 0.01f * want + 1e-10f);
      }
  CHECK(test::mean_value(up) > 1e-7);  // lit (the material is about 0.2 at intensity 1)
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
