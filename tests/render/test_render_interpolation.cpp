// Renderer interpolation: at directions between samples, the texture-space render of a generated
// material (barycentric blending of 3 views × 3 lights) is closer to the generator's exact answer
// than the nearest sampled image, measured as PSNR over held-out direction pairs.
#include <catch2/catch.hpp>

#include <cmath>

#include "btf/generator/generator.hpp"
#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "render/headless.hpp"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

std::size_t nearest(const DirectionSet& set, const Direction& d) {
  const glm::vec3 a = local_direction(d);
  std::size_t best = 0;
  float best_dot = -2.0f;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const float c = glm::dot(a, local_direction(set[i]));
    if (c > best_dot) best_dot = c, best = i;
  }
  return best;
}

// Accumulated squared error and peak over a list of image pairs.
struct ErrorSum {
  double se = 0, peak = 0;
  std::size_t n = 0;
  void add(const Image& test, const Image& ref) {
    for (std::size_t i = 0; i < ref.rgb.size(); ++i) {
      const double d = double(test.rgb[i]) - double(ref.rgb[i]);
      se += d * d;
      peak = std::max(peak, double(ref.rgb[i]));
    }
    n += ref.rgb.size();
  }
  [[nodiscard]] double psnr() const { return 10.0 * std::log10(peak * peak / (se / static_cast<double>(n))); }
};

}  // namespace

TEST_CASE("render interpolation: between samples the render beats nearest-sample lookup", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_interp");
  const int size = 32;
  const MaterialParams params{"leather", 3, size};
  const auto path =
      test::make_compressed_material(dir / "m.exr", params.name, size, test13(), 12, Storage::Float, params.seed);
  CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const ProceduralMaterial exact(params);
  // Held-out pairs: elevations between the rings (θ = 0, 30, 60) and azimuths between samples.
  const std::vector<std::pair<Direction, Direction>> pairs = {
      {{15, 20}, {45, 100}},  {{20, 200}, {40, 290}}, {{45, 75}, {15, 10}},   {{40, 140}, {50, 230}},
      {{10, 300}, {35, 170}}, {{50, 15}, {20, 45}},   {{25, 250}, {55, 330}}, {{35, 330}, {25, 130}}};
  ErrorSum rendered, nearest_sample;
  for (const auto& [view, light] : pairs) {
    const Image truth = exact.evaluate(view, light);
    rendered.add(render_texture_space_image(ctx, material, view, light), truth);
    nearest_sample.add(file.reconstruct(nearest(file.info().views, view), nearest(file.info().lights, light)), truth);
  }
  const double psnr_render = rendered.psnr(), psnr_nearest = nearest_sample.psnr();
  WARN("interpolation over " << pairs.size() << " held-out pairs (leather 32², test13, C = 12, float): render "
                             << psnr_render << " dB, nearest sample " << psnr_nearest
                             << " dB (linear, peak = max of the exact images)");
  CHECK(psnr_render > psnr_nearest + 1.0);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
