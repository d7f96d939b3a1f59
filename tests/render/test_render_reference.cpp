// Renderer reference images (lavapipe): small scenes of a generated compressed BTF and a
// tile set synthesized from it on a torus, and the sphere under the procedural sky (the
// environment's light set, render/environment_render.hpp), compared
// with PNGs in assets_fixtures/render as 8-bit sRGB codes. Tolerance: mean |difference| ≤ 1.0 code
// and at most 1 % of the values more than 8 codes apart (rasterisation and filtering differ
// slightly between devices and drivers). On failure the actual image and a difference image
// (|a − b| × 16) are written to render-reference-output/ in the working folder. The references
// are rewritten only when VKBTF_UPDATE_REFERENCES=1.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/image_io.hpp"
#include "io/mesh.hpp"
#include "io/srgb.hpp"
#include "render/environment.hpp"
#include "render/environment_render.hpp"
#include "render/headless.hpp"
#include "render_test_support.hpp"
#include "small_tile_set.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using namespace vkbtf::render;

namespace {

struct Scene {
  std::string name, mesh;
  SceneParams params;
  bool tile_set = false;
  std::vector<EnvironmentLight> environment;  // lights cut from an environment map, added to params.lights
};

SceneParams scene(std::uint32_t w, std::uint32_t h, CameraParams cam, std::vector<Light> lights, float uv_scale,
                  float uv_rotate) {
  SceneParams s;
  s.width = w;
  s.height = h;
  s.camera = cam;
  s.lights = std::move(lights);
  s.uv_scale = uv_scale;
  s.uv_rotate_deg = uv_rotate;
  return s;
}

Light directional(double az, double el, float intensity = 1.0f) {
  return {LightType::Directional, direction_from_azimuth_elevation(az, el), glm::vec3(intensity)};
}

// Compares as 8-bit sRGB codes; returns an empty string when within tolerance, else a description.
std::string compare(const Image& actual, const Image& reference, Image& diff) {
  if (actual.width != reference.width || actual.height != reference.height)
    return "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " vs reference " +
           std::to_string(reference.width) + "x" + std::to_string(reference.height);
  diff = Image(actual.width, actual.height);
  double sum = 0;
  std::size_t far = 0;
  for (std::size_t i = 0; i < actual.rgb.size(); ++i) {
    const int d = std::abs(int(linear_to_srgb8(actual.rgb[i])) - int(linear_to_srgb8(reference.rgb[i])));
    sum += d;
    far += d > 8 ? 1 : 0;
    diff.rgb[i] = srgb8_to_linear(static_cast<std::uint8_t>(std::min(255, 16 * d)));
  }
  const double mean = sum / static_cast<double>(actual.rgb.size());
  const double far_fraction = static_cast<double>(far) / static_cast<double>(actual.rgb.size());
  if (mean <= 1.0 && far_fraction <= 0.01) return {};
  return "mean |difference| " + std::to_string(mean) + " codes, " + std::to_string(100 * far_fraction) +
         " % of values more than 8 codes apart";
}

}  // namespace

TEST_CASE("render reference images: sphere, grazing light, minified plane, rotated torus, tile set, sky",
          "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_ref");
  const auto path = test::make_compressed_material(dir / "m.exr", "knit", 32, test13(), 5, Storage::Half);
  const CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  // A tile set of that material (CPU backend, fixed seed: the same file on every device).
  const synth::TileSet tiles = test::make_small_tile_set(path, dir / "tiles.exr", 16);
  const MaterialGpu tile_material = MaterialGpu::from_tile_set(ctx, tiles);
  const std::vector<Scene> scenes = {
      {"sphere_two_lights", "builtin:sphere",
       scene(96, 96, {30, 35, 3.2, 40, false, 1},
             {directional(40, 50), Light{LightType::Point, glm::vec3(-2, 1.5f, 2), glm::vec3(4.0f)}}, 2, 0)},
      {"plane_grazing_light", "builtin:plane",
       scene(96, 96, {-90, 45, 3.5, 40, false, 1}, {directional(0, 8, 3)}, 2, 0)},
      {"plane_minified_far", "builtin:plane", scene(64, 64, {-90, 30, 6, 40, false, 1}, {directional(30, 60)}, 16, 0)},
      {"torus_rotated_uv", "builtin:torus:60",
       scene(128, 96, {20, 40, 3.2, 40, false, 1}, {directional(60, 45), directional(200, 30, 0.5f)}, 1, 30)},
      {"torus_tile_set", "builtin:torus:60", scene(128, 96, {20, 40, 3.2, 40, false, 1}, {directional(60, 45)}, 2, 0),
       true},
      {"sphere_sky", "builtin:sphere", scene(96, 96, {30, 35, 3.2, 40, false, 1}, {}, 2, 0), false,
       environment_lights(generate_sky(128), EnvironmentLightOptions{32, 0.3, 0.0, false})},
  };
  const bool update =
      std::getenv("VKBTF_UPDATE_REFERENCES") && std::string(std::getenv("VKBTF_UPDATE_REFERENCES")) == "1";
  const fs::path refs = fs::path(VKBTF_FIXTURES_DIR) / "render";
  const fs::path out = fs::current_path() / "render-reference-output";
  for (const Scene& s : scenes) {
    const Image actual =
        render_mesh_image_lit(ctx, s.tile_set ? tile_material : material, load_mesh(s.mesh), s.params, s.environment);
    CHECK(test::mean_value(actual) > 1e-3);  // something is lit
    const fs::path ref = refs / (s.name + ".png");
    if (update) {
      fs::create_directories(refs);
      write_png(ref, actual, 8, 9);
      WARN("reference updated: " << ref.string());
      continue;
    }
    INFO("scene " << s.name << " (reference " << ref.string() << ")");
    REQUIRE(fs::exists(ref));
    Image diff;
    const std::string problem = compare(actual, read_image_file(ref), diff);
    if (!problem.empty()) {
      fs::create_directories(out);
      write_png(out / (s.name + ".actual.png"), actual, 8, 6);
      if (diff.width > 0) write_png(out / (s.name + ".diff.png"), diff, 8, 6);
    }
    INFO(problem << "; actual and difference written to " << out.string());
    CHECK(problem.empty());
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
