// One pass over the light list (render_shading.h, docs/rendering.md "Shading"): a draw of many
// lights equals the sum of draws of one light each (texture space, forward and deferred on a
// mesh, point lights among them), the deferred resolve equals the forward pass with a long list,
// so does the resolve specialised for 1 to 4 lights, a tile set under one light (the pipelines
// built for one) equals it among dark lights, a light list beyond kMaxDrawLights is refused, and the embeddable renderer's
// environment (DrawParams::environment) is exactly its light set turned and scaled.
#include <catch2/catch.hpp>

#include <cmath>
#include <span>

#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/mesh_builtin.hpp"
#include "render/environment.hpp"
#include "render/environment_lights.hpp"
#include "render/headless.hpp"
#include "render_interface.h"
#include "render_test_support.hpp"
#include "small_tile_set.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

// `n` lights spread over the sphere of directions (a golden-angle spiral, some below every
// horizon), coloured, every fourth one a point light.
std::vector<Light> many_lights(int n) {
  std::vector<Light> lights;
  for (int i = 0; i < n; ++i) {
    const double el = std::asin(1.0 - 2.0 * (i + 0.5) / n) * 180.0 / 3.14159265358979323846;
    const double az = std::fmod(137.50776 * i, 360.0);
    const glm::vec3 colour(0.3f + 0.02f * float(i % 7), 0.25f + 0.03f * float(i % 5), 0.2f + 0.05f * float(i % 3));
    if (i % 4 == 3)
      lights.push_back({LightType::Point, 2.5f * direction_from_azimuth_elevation(az, el), 4.0f * colour});
    else lights.push_back({LightType::Directional, direction_from_azimuth_elevation(az, el), colour});
  }
  return lights;
}

// A 16² generated material `name` at C = `components`, compressed into `dir` and uploaded.
MaterialGpu upload_material(const gpu::Context& ctx, const test::ScratchDir& dir, const std::string& name,
                            int components) {
  const CompressedBtf file(
      test::make_compressed_material(dir / "m.exr", name, 16, test13(), components, Storage::Half));
  return MaterialGpu::from_compressed(ctx, file);
}

Image sum_of(const std::vector<Image>& images) {
  Image sum = images.front();
  for (std::size_t k = 1; k < images.size(); ++k)
    for (std::size_t i = 0; i < sum.rgb.size(); ++i) sum.rgb[i] += images[k].rgb[i];
  return sum;
}

}  // namespace

TEST_CASE("render light list: one draw of 40 lights equals the sum of 40 draws of one light", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_light_list");
  const MaterialGpu material = upload_material(ctx, dir, "leather", 5);
  const std::vector<Light> lights = many_lights(40);

  SECTION("texture space, local directional lights") {
    std::vector<Light> local;
    for (const Light& l : lights)
      if (l.type == LightType::Directional) local.push_back(l);
    const Direction view{30, 60};
    const Image one_pass = render_texture_space_image(ctx, material, view, local);
    std::vector<Image> each;
    for (const Light& l : local)
      each.push_back(render_texture_space_image(ctx, material, view, std::span<const Light>(&l, 1)));
    const Image sum = sum_of(each);
    REQUIRE(test::mean_value(sum) > 1e-3);
    INFO("max |one pass - sum| / mean " << test::max_abs_difference(one_pass, sum) / test::mean_value(sum));
    CHECK(test::max_abs_difference(one_pass, sum) <= 1e-5 * test::mean_value(sum));
  }
  SECTION("a mesh, forward and deferred") {
    const Mesh sphere = make_builtin_mesh("sphere", 48);
    for (const SceneParams::Shading shading : {SceneParams::Shading::Forward, SceneParams::Shading::Deferred}) {
      SceneParams scene;
      scene.width = scene.height = 48;
      scene.camera = {30.0, 35.0, 3.2, 40.0, false, 1.0};
      scene.uv_scale = 2.0f;
      scene.shading = shading;
      scene.background = {0.0f, 0.0f, 0.0f, 0.0f};
      scene.lights = lights;
      const Image one_pass = render_mesh_image(ctx, material, sphere, scene);
      std::vector<Image> each;
      for (const Light& l : lights) {
        scene.lights = {l};
        each.push_back(render_mesh_image(ctx, material, sphere, scene));
      }
      const Image sum = sum_of(each);
      INFO((shading == SceneParams::Shading::Forward ? "forward" : "deferred"));
      REQUIRE(test::mean_value(sum) > 1e-3);
      INFO("max |one pass - sum| / mean " << test::max_abs_difference(one_pass, sum) / test::mean_value(sum));
      CHECK(test::max_abs_difference(one_pass, sum) <= 1e-5 * test::mean_value(sum));
    }
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render light list: the deferred resolve of 64 lights equals the forward pass", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_light_list_deferred");
  const MaterialGpu material = upload_material(ctx, dir, "knit", 5);
  // A compressed material magnified on a plane (no uv seam): level 0 both ways, so the images
  // differ by float rounding only. (Where a compressed material is minified, at a torus's uv seam
  // for one, the forward pass's implicit derivatives pick another mip blend than the stored
  // level: test_render_deferred.cpp bounds that.)
  const Mesh plane = make_builtin_mesh("plane");
  SceneParams scene;
  scene.width = scene.height = 48;
  scene.camera = {-90.0, 70.0, 2.5, 40.0, false, 1.0};
  scene.lights = many_lights(64);
  scene.uv_scale = 0.5f;
  scene.shading = SceneParams::Shading::Forward;
  const Image forward = render_mesh_image(ctx, material, plane, scene);
  scene.shading = SceneParams::Shading::Deferred;
  const Image deferred = render_mesh_image(ctx, material, plane, scene);
  const double mean = test::mean_value(forward);
  REQUIRE(mean > 1e-3);
  INFO("max |deferred - forward| / mean " << test::max_abs_difference(deferred, forward) / mean);
  CHECK(test::max_abs_difference(deferred, forward) <= 1e-5 * mean);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render light list: the deferred resolve built for 1 to 4 lights equals the forward pass", "[render][gpu]") {
  // With a small light count the resolve is specialised for it (render_shading.h, "kept lights":
  // each view combines its own coefficients); the forward pass takes the general one-pass order.
  // C = 5 (one weight texel per direction) and C = 12 (two, four coefficient groups).
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_light_list_kept");
  const std::vector<Light> lights = many_lights(8);
  for (const int components : {5, 12}) {
    const MaterialGpu material = upload_material(ctx, dir, "knit", components);
    for (int n = 1; n <= int(VKBTF_RENDER_MAX_SPECIALISED_LIGHTS); ++n) {
      SceneParams scene;
      scene.width = scene.height = 40;
      scene.camera = {-90.0, 70.0, 2.5, 40.0, false, 1.0};  // magnified on a plane: level 0 both ways
      scene.uv_scale = 0.5f;
      // Lights 0, 1, 3, 5 of the spiral: 3 is a point light low above the plane's horizon, 5 lies
      // below it (its blocks skip it).
      for (const int i : {0, 1, 3, 5}) {
        if (int(scene.lights.size()) < n) scene.lights.push_back(lights[static_cast<std::size_t>(i)]);
      }
      scene.shading = SceneParams::Shading::Forward;
      const Image forward = render_mesh_image(ctx, material, make_builtin_mesh("plane"), scene);
      scene.shading = SceneParams::Shading::Deferred;
      const Image deferred = render_mesh_image(ctx, material, make_builtin_mesh("plane"), scene);
      const double mean = test::mean_value(forward);
      INFO("C = " << components << ", " << n << " lights: max |deferred - forward| / mean "
                  << test::max_abs_difference(deferred, forward) / mean);
      REQUIRE(mean > 1e-3);
      CHECK(test::max_abs_difference(deferred, forward) <= 1e-5 * mean);
    }
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render light list: a tile set under one light equals that light among dark ones, both paths",
          "[render][gpu]") {
  // One light draws with the pipelines built for one light (the kept lights: the deferred resolve
  // and the embeddable renderer's forward tile-set pipeline); the same light followed by dark
  // lights (intensity 0, nothing added) draws with the general one-pass order (2 lights: the
  // forward pass; 5: both). The images agree up to float rounding.
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_light_list_tile_set");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 5, Storage::Half);
  const synth::TileSet tiles = test::make_small_tile_set(path, dir / "t.exr");
  const MaterialGpu tile_set = MaterialGpu::from_tile_set(ctx, tiles);
  const Mesh torus = make_builtin_mesh("torus");
  const Light key{LightType::Directional, direction_from_azimuth_elevation(40, 50), glm::vec3(1.0f, 0.9f, 0.8f)};
  const Light dark{LightType::Directional, direction_from_azimuth_elevation(200, 30), glm::vec3(0.0f)};
  for (const SceneParams::Shading shading : {SceneParams::Shading::Forward, SceneParams::Shading::Deferred})
    for (const int dark_lights : {1, 4}) {
      SceneParams scene;
      scene.width = 96;
      scene.height = 64;
      scene.camera = {30.0, 35.0, 3.2, 40.0, false, 1.0};
      scene.uv_scale = 4.0f;
      scene.shading = shading;
      scene.lights = {key};
      const Image one = render_mesh_image(ctx, tile_set, torus, scene);
      for (int i = 0; i < dark_lights; ++i) scene.lights.push_back(dark);
      const Image among_dark = render_mesh_image(ctx, tile_set, torus, scene);
      const double mean = test::mean_value(one);
      INFO((shading == SceneParams::Shading::Forward ? "forward" : "deferred")
           << ", " << dark_lights << " dark lights: max |one - among dark| / mean "
           << test::max_abs_difference(one, among_dark) / mean);
      REQUIRE(mean > 1e-3);
      CHECK(test::max_abs_difference(one, among_dark) <= 1e-5 * mean);
    }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render light list: more lights than kMaxDrawLights are refused", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_light_list_limit");
  const MaterialGpu material = upload_material(ctx, dir, "weave", 2);
  const std::string limit = "at most " + std::to_string(kMaxDrawLights);
  const std::vector<Light> too_many = many_lights(int(kMaxDrawLights) + 1);
  CHECK_THROWS_WITH(render_texture_space_image(ctx, material, Direction{0, 0}, too_many), Catch::Contains(limit));
  SceneParams scene;
  scene.width = scene.height = 16;
  scene.lights = too_many;
  CHECK_THROWS_WITH(render_mesh_image(ctx, material, make_builtin_mesh("plane"), scene), Catch::Contains(limit));
  // The environment's lights count too.
  scene.lights = many_lights(int(kMaxDrawLights));
  scene.environment.lights = {EnvironmentLight{}};
  CHECK_THROWS_WITH(render_mesh_image(ctx, material, make_builtin_mesh("plane"), scene), Catch::Contains(limit));
  // Exactly the maximum renders.
  scene.environment.lights.clear();
  CHECK(test::mean_value(render_mesh_image(ctx, material, make_builtin_mesh("plane"), scene)) > 0.0);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render environment API: DrawParams::environment is its light set turned about up and scaled",
          "[render][gpu][environment]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_environment_api");
  const MaterialGpu material = upload_material(ctx, dir, "leather", 4);
  const Mesh sphere = make_builtin_mesh("sphere", 48);
  const std::vector<EnvironmentLight> sky = environment_lights(generate_sky(64), {});
  REQUIRE(sky.size() > 16);

  // environment_draw_lights: directions turned by the rotation (azimuth + DEG), intensities scaled.
  const std::vector<Light> turned = environment_draw_lights({sky, 90.0, 2.0});
  REQUIRE(turned.size() == sky.size());
  for (std::size_t i = 0; i < sky.size(); ++i) {
    const glm::dvec3 d = sky[i].direction;
    CHECK(turned[i].vector.x == Approx(d.z).margin(1e-6));  // +X turned by 90° is −Z: (x, y, z) → (z, y, −x)
    CHECK(turned[i].vector.y == Approx(d.y).margin(1e-6));
    CHECK(turned[i].vector.z == Approx(-d.x).margin(1e-6));
    CHECK(turned[i].radiance.r == Approx(2.0 * sky[i].intensity.r));
  }

  SceneParams scene;
  scene.width = scene.height = 48;
  scene.camera = {30.0, 35.0, 3.2, 40.0, false, 1.0};
  scene.uv_scale = 2.0f;
  const Light key{LightType::Directional, direction_from_azimuth_elevation(40, 50), glm::vec3(0.5f)};
  for (const SceneParams::Shading shading : {SceneParams::Shading::Forward, SceneParams::Shading::Deferred}) {
    scene.shading = shading;
    scene.lights = {key};
    scene.environment = {sky, 90.0, 2.0};
    const Image with_environment = render_mesh_image(ctx, material, sphere, scene);
    scene.environment = {};
    scene.lights.insert(scene.lights.end(), turned.begin(), turned.end());
    const Image as_lights = render_mesh_image(ctx, material, sphere, scene);
    INFO((shading == SceneParams::Shading::Forward ? "forward" : "deferred"));
    REQUIRE(test::mean_value(as_lights) > 1e-3);
    CHECK(with_environment.rgb == as_lights.rgb);  // the same light list, the same draw
    // Turning the environment changes the image (the sun moves).
    scene.lights = {key};
    scene.environment = {sky, 0.0, 2.0};
    CHECK(test::max_abs_difference(render_mesh_image(ctx, material, sphere, scene), as_lights) >
          0.05 * test::mean_value(as_lights));
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
