// Deferred BTF shading (render/deferred.hpp) against the forward pass (render/renderer.hpp): the
// G-buffer keeps the forward pass's varyings exactly, so a tile set (both paths at the stored mip
// level) renders the same image, a compressed material where it is magnified too (level 0 both
// ways) and close to it where minified (implicit derivatives in the forward pass); the one 4-layer
// G-buffer (the shading frame) agrees for 1 to 4 lights, and so does the resolve specialised for the
// material's C (exact layer fetches) with the forward pass's generic code; several draws in one frame are each shaded with
// their own material where they are in front; bad options are refused.
#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include "gpu/context.hpp"
#include "gpu/gpu_test_context.hpp"
#include "gpu/graphics.hpp"
#include "io/mesh_builtin.hpp"
#include "render/deferred.hpp"
#include "render/headless.hpp"
#include "render/material_gpu.hpp"
#include "render_test_support.hpp"
#include "small_tile_set.hpp"
#include "support.hpp"
#include "synth/synthesize.hpp"
#include "synth/tileset_file.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

using Shading = SceneParams::Shading;

Image render_with(const gpu::Context& ctx, const MaterialGpu& m, const Mesh& mesh, SceneParams s, Shading shading) {
  s.shading = shading;
  return render_mesh_image(ctx, m, mesh, s);
}

std::vector<Light> lights(int n) {
  const std::vector<Light> all = {
      Light{LightType::Directional, direction_from_azimuth_elevation(40, 50), glm::vec3(1.0f, 0.9f, 0.8f)},
      Light{LightType::Point, glm::vec3(1.5f, 2.5f, 1.0f), glm::vec3(3.0f)},
      Light{LightType::Directional, direction_from_azimuth_elevation(200, 30), glm::vec3(0.4f, 0.5f, 0.6f)},
      Light{LightType::Point, glm::vec3(-2.0f, 1.5f, -1.0f), glm::vec3(2.0f, 1.0f, 0.5f)}};
  return {all.begin(), all.begin() + n};
}

// Renders the scene both ways; the deferred image must equal the forward one to float rounding.
void check_same_as_forward(const gpu::Context& ctx, const MaterialGpu& m, const Mesh& mesh, const SceneParams& s) {
  const Image forward = render_with(ctx, m, mesh, s, Shading::Forward);
  const Image deferred = render_with(ctx, m, mesh, s, Shading::Deferred);
  const double mean = test::mean_value(forward);
  REQUIRE(mean > 1e-3);
  CHECK(test::max_abs_difference(forward, deferred) <= 1e-5 * mean);
}

double mean_abs_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
  return sum / static_cast<double>(a.rgb.size());
}

}  // namespace

TEST_CASE("render deferred: the same image as the forward pass", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_deferred");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 5, Storage::Half);
  const CompressedBtf file(path);
  const MaterialGpu compressed = MaterialGpu::from_compressed(ctx, file);

  SECTION("tile set on a torus, two lights: identical up to float rounding") {
    const synth::TileSet tiles = test::make_small_tile_set(path, dir / "t.exr");
    const MaterialGpu tile_set = MaterialGpu::from_tile_set(ctx, tiles);
    SceneParams s;
    s.width = 96;
    s.height = 64;
    s.camera = {30.0, 35.0, 3.2, 40.0, false, 1.0};
    s.lights = lights(2);
    s.uv_scale = 4.0f;
    check_same_as_forward(ctx, tile_set, make_builtin_mesh("torus"), s);
  }
  SECTION("compressed material magnified on a plane, 1 to 4 lights: identical") {
    for (int n = 1; n <= 4; ++n) {
      SceneParams s;
      s.width = s.height = 48;
      s.camera = {-90.0, 70.0, 2.5, 40.0, false, 1.0};
      s.lights = lights(n);
      s.uv_scale = 0.5f;
      INFO(n << " lights");
      check_same_as_forward(ctx, compressed, make_builtin_mesh("plane"), s);
    }
  }
  SECTION("the resolve specialised for C = 1, 2, 4, 7, 8 (every short last group) equals the generic forward pass") {
    for (int C : {1, 2, 4, 7, 8}) {
      const CompressedBtf f(test::make_compressed_material(dir / ("c" + std::to_string(C) + ".exr"), "pebbles", 16,
                                                           test13(), C, Storage::Half));
      const MaterialGpu m = MaterialGpu::from_compressed(ctx, f);
      SceneParams s;
      s.width = s.height = 40;
      s.camera = {-90.0, 70.0, 2.5, 40.0, false, 1.0};
      s.lights = lights(2);
      s.uv_scale = 0.4f;
      INFO("C = " << C);
      check_same_as_forward(ctx, m, make_builtin_mesh("plane"), s);
    }
  }
  SECTION("compressed material minified on a torus: within the mip-level rounding") {
    SceneParams s;
    s.width = 96;
    s.height = 64;
    s.camera = {30.0, 35.0, 3.2, 40.0, false, 1.0};
    s.lights = lights(1);
    s.uv_scale = 8.0f;
    const Mesh torus = make_builtin_mesh("torus");
    const Image forward = render_with(ctx, compressed, torus, s, Shading::Forward);
    const Image deferred = render_with(ctx, compressed, torus, s, Shading::Deferred);
    const double mean = test::mean_value(forward);
    REQUIRE(mean > 1e-3);
    CHECK(mean_abs_difference(forward, deferred) <= 0.01 * mean);
    CHECK(test::psnr_linear(deferred, forward) > 40.0);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render deferred: several draws in one frame, each shaded with its own material where it is in front",
          "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_deferred_draws");
  const CompressedBtf leather_file(
      test::make_compressed_material(dir / "a.exr", "leather", 32, test13(), 3, Storage::Half));
  const CompressedBtf weave_file(
      test::make_compressed_material(dir / "b.exr", "weave", 32, test13(), 5, Storage::Half));
  const MaterialGpu leather = MaterialGpu::from_compressed(ctx, leather_file);
  const MaterialGpu weave = MaterialGpu::from_compressed(ctx, weave_file);  // C = 5: a second resolve pipeline
  const MeshGpu plane = upload_mesh(ctx, make_builtin_mesh("plane"));
  const MeshGpu sphere = upload_mesh(ctx, make_builtin_mesh("sphere"));
  constexpr std::uint32_t W = 80, H = 64;
  constexpr VkFormat kColor = VK_FORMAT_R32G32B32A32_SFLOAT;
  const CameraMatrices cam = camera_matrices(CameraParams{20.0, 40.0, 4.0, 40.0, false, 1.0}, W, H);
  DrawParams ground;
  ground.view_projection = cam.view_projection;
  ground.camera_position = cam.position;
  ground.lights = lights(2);
  ground.model = glm::scale(glm::mat4(1.0f), glm::vec3(1.5f));
  ground.uv_scale = 0.5f;
  DrawParams ball = ground;  // a sphere of radius 0.6 standing in the plane: hides part of it, is cut by it
  ball.model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.3f, 0.0f)), glm::vec3(0.6f));
  const std::array<float, 4> background{0.0f, 0.0f, 0.0f, 1.0f};

  // Forward: both draws in one pass with depth, with the generic pipelines, and with the weave's
  // (C = 5) drawn by pipelines specialised for it: the same image.
  const auto render_forward = [&](int specialised) {
    RendererOptions fo;
    fo.color_format = kColor;
    fo.frames_in_flight = 1;
    fo.draws_per_frame = 2;
    fo.specialised_components = specialised;
    Renderer forward(ctx, fo);
    gpu::RenderTarget forward_target(ctx, W, H, kColor, VK_FORMAT_D32_SFLOAT, "forward");
    forward.begin_frame(0);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      forward_target.begin(cmd, background, 1.0f);
      forward.draw_mesh(cmd, leather, plane, ground);
      forward.draw_mesh(cmd, weave, sphere, ball);
      forward_target.end(cmd);
    });
    return gpu::decode_rgba(kColor, forward_target.readback_color(ctx));
  };
  const std::vector<float> expected = render_forward(0);
  {
    const std::vector<float> specialised = render_forward(5);
    double max_diff = 0, mean = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      max_diff = std::max(max_diff, std::abs(double(expected[i]) - double(specialised[i])));
      mean += std::abs(double(expected[i])) / double(expected.size());
    }
    CHECK(max_diff <= 1e-5 * mean);
  }

  DeferredOptions o;
  o.color_format = kColor;
  o.width = W;
  o.height = H;
  o.frames_in_flight = 2;
  o.draws_per_frame = 2;
  DeferredRenderer deferred(ctx, o);
  gpu::RenderTarget target(ctx, W, H, kColor, VK_FORMAT_UNDEFINED, "deferred");
  for (std::uint32_t frame = 0; frame < 2; ++frame) {  // both slots, the G-buffer reused
    deferred.begin_frame(frame);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      deferred.begin_geometry(cmd);
      deferred.draw_mesh(cmd, leather, plane, ground);
      deferred.draw_mesh(cmd, weave, sphere, ball);
      deferred.end_geometry(cmd);
      target.color().transition(cmd, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
      deferred.resolve(cmd, target.color().view(), &background);
    });
    const std::vector<float> got = gpu::decode_rgba(kColor, target.readback_color(ctx));
    // The forward pass fetches the compressed materials with implicit derivatives, the resolve at
    // the stored level: where they are minified (the sphere's poles, the grazing plane) the two
    // differ by the mip blend. A draw shaded with the wrong material, or where another draw is
    // in front, would differ by the materials' whole contrast over many pixels.
    double abs_diff = 0, mean = 0;
    std::size_t lit = 0, far_off = 0;
    for (std::size_t i = 0; i < got.size(); i += 4) {
      bool off = false;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(double(got[i + c]) - double(expected[i + c]));
        abs_diff += d;
        mean += expected[i + c];
        off = off || d > 0.1 * std::abs(double(expected[i + c])) + 1e-6;
      }
      lit += expected[i] + expected[i + 1] + expected[i + 2] > 0.0f ? 1 : 0;
      far_off += off ? 1 : 0;
    }
    mean /= static_cast<double>(got.size() / 4 * 3);
    abs_diff /= static_cast<double>(got.size() / 4 * 3);
    INFO("frame " << frame << ": mean |difference| " << abs_diff << " of mean " << mean << ", " << far_off
                  << " pixels off by more than 10 %, " << lit << " lit");
    REQUIRE(lit > W * H / 2);  // both draws cover much of the image
    CHECK(abs_diff <= 0.002 * mean);
    CHECK(far_off <= W * H / 200);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render deferred: options and draws beyond its limits are refused", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  DeferredOptions o;
  o.width = o.height = 16;
  o.max_lights = 0;
  CHECK_THROWS_WITH(DeferredRenderer(ctx, o), Catch::Contains("max_lights 0"));
  o.max_lights = kMaxDrawLights + 1;
  CHECK_THROWS_WITH(DeferredRenderer(ctx, o), Catch::Contains("max_lights " + std::to_string(kMaxDrawLights + 1)));
  o.max_lights = 1;
  o.draws_per_frame = 256;
  CHECK_THROWS_WITH(DeferredRenderer(ctx, o), Catch::Contains("draws_per_frame 256"));
  o.draws_per_frame = 1;
  o.width = 0;
  CHECK_THROWS_WITH(DeferredRenderer(ctx, o), Catch::Contains("size 0 x 16"));
  o.width = 16;

  test::ScratchDir dir("render_deferred_limits");
  const CompressedBtf file(test::make_compressed_material(dir / "m.exr", "leather", 16, test13(), 1, Storage::Half));
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const MeshGpu plane = upload_mesh(ctx, make_builtin_mesh("plane"));
  DeferredRenderer renderer(ctx, o);
  DrawParams two;
  two.lights = lights(2);
  renderer.begin_frame(0);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    renderer.begin_geometry(cmd);
    CHECK_THROWS_WITH(renderer.draw_mesh(cmd, material, plane, two), Catch::Contains("built for at most 1"));
    renderer.end_geometry(cmd);
  });
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
