// Environment lighting on the GPU against exact answers and the brute-force reference
// (docs/environment.md): a Lambertian BTF under a uniform environment gives albedo × L; a tiny
// cap at the zenith equals a directional light at θ = 0; a thin ring at 45° gives the ring's
// solid angle × the mean of the images at the sampled lights on it; the fast path (the median-cut
// light set) against the brute-force quadrature on a sky with its sun, a studio and a lone sun;
// on a mesh, one bright texel equals the matching directional light.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "gpu/gpu_test_context.hpp"
#include "io/mesh_builtin.hpp"
#include "lambertian_material.hpp"
#include "render/environment.hpp"
#include "render/environment_reference.hpp"
#include "render/environment_render.hpp"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ‖test − reference‖₂ / ‖reference‖₂ over every channel of every texel.
double relative_rms(const Image& test, const Image& reference) {
  double se = 0, sr = 0;
  for (std::size_t i = 0; i < test.rgb.size(); ++i) {
    const double d = double(test.rgb[i]) - double(reference.rgb[i]);
    se += d * d;
    sr += double(reference.rgb[i]) * reference.rgb[i];
  }
  return std::sqrt(se / std::max(sr, 1e-30));
}

// Largest |test − reference| relative to the reference's largest value.
double relative_max(const Image& test, const Image& reference) {
  double peak = 0;
  for (float v : reference.rgb) peak = std::max(peak, double(v));
  return test::max_abs_difference(test, reference) / std::max(peak, 1e-30);
}

std::vector<EnvironmentLight> tangent_lights(const Image& map, int count) {
  EnvironmentLightOptions o;
  o.count = count;
  o.upper_only = true;
  return environment_lights(map, o);
}

Image reference_image(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view, const Image& map) {
  const DirectionSetGpu& lights = material.light_directions();
  return render_texture_space_sampled(ctx, material, view,
                                      environment_light_weights(map, lights.set, *lights.lookup, LightBlend::Cosine));
}

const std::vector<Direction> kViews = {{0, 0}, {30, 60}, {60, 200}};

// A map of 0 but one row of `radiance` (a cap at the zenith for row 0, else a ring).
Image row_map(int width, int row, float radiance) {
  Image map(width, width / 2, 0.0f);
  for (int c = 0; c < map.width; ++c)
    for (int k = 0; k < 3; ++k) map.at(c, row)[k] = radiance;
  return map;
}

// At each of kViews: the fast path (`count` lights) and the brute force both within `tolerance`
// of expected(view) by `metric`.
template <typename Expected>
void check_views(const gpu::Context& ctx, const MaterialGpu& material, const Image& map, int count, double tolerance,
                 double (*metric)(const Image&, const Image&), Expected expected_of) {
  for (const Direction& view : kViews) {
    const Image expected = expected_of(view);
    const double fast = metric(render_texture_space_lit(ctx, material, view, tangent_lights(map, count)), expected);
    const double reference = metric(reference_image(ctx, material, view, map), expected);
    INFO("view " << view.theta_deg << "," << view.phi_deg << ": fast " << fast << ", reference " << reference);
    CHECK(fast < tolerance);
    CHECK(reference < tolerance);
  }
}

// 48 × 48, the unit sphere seen from AZ 30, EL 20 at 3.5.
SceneParams sphere_scene() {
  SceneParams scene;
  scene.width = scene.height = 48;
  scene.camera.azimuth_deg = 30;
  scene.camera.elevation_deg = 20;
  scene.camera.distance = 3.5;
  return scene;
}

MaterialGpu generated_material(const gpu::Context& ctx, const std::filesystem::path& file, const DirectionSet& dirs,
                               int components) {
  test::make_compressed_material(file, "leather", 16, dirs, components, Storage::Float);
  return MaterialGpu::from_compressed(ctx, CompressedBtf(file));
}

}  // namespace

TEST_CASE("environment: a Lambertian BTF under a uniform environment gives albedo x L", "[render][gpu][environment]") {
  gpu::Context& ctx = test::gpu_context();
  const MaterialGpu material(ctx, test::lambertian_source(bonn81()));
  Image map(64, 32);
  const glm::dvec3 radiance(1.5, 1.0, 0.5);
  for (std::size_t t = 0; t < map.texels(); ++t)
    for (int c = 0; c < 3; ++c) map.rgb[t * 3 + c] = static_cast<float>(radiance[c]);
  // The brute force sums cos θ at texel centres: Σ Ω cos θ_centre / π, not exactly 1.
  double quadrature = 0;
  for (int r = 0; r < map.height / 2; ++r)
    quadrature +=
        texel_solid_angle(r, map.width, map.height) * map.width * std::cos(kPi * (r + 0.5) / map.height) / kPi;
  CHECK(std::abs(quadrature - 1) < 2e-3);
  for (const Direction& view : kViews) {
    const Image fast = render_texture_space_lit(ctx, material, view, tangent_lights(map, 32));
    const Image reference = reference_image(ctx, material, view, map);
    double worst_fast = 0, worst_reference = 0;
    for (std::size_t t = 0; t < fast.texels(); ++t)
      for (int c = 0; c < 3; ++c) {
        const double exact = test::kAlbedo[c] * radiance[c];
        worst_fast = std::max(worst_fast, std::abs(fast.rgb[t * 3 + c] / exact - 1));
        worst_reference = std::max(worst_reference, std::abs(reference.rgb[t * 3 + c] / (exact * quadrature) - 1));
      }
    INFO("view " << view.theta_deg << "," << view.phi_deg << ": fast " << worst_fast << ", reference "
                 << worst_reference);
    // Exact but for the half-float layers and weights (2^-11 a term) and float sums.
    CHECK(worst_fast < 2e-3);
    CHECK(worst_reference < 2e-3);
  }
}

TEST_CASE("environment: fast path and brute force agree, a zenith cap and a 45 degree ring are exact",
          "[render][gpu][environment]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("environment_render");
  const MaterialGpu material = generated_material(ctx, dir / "m.exr", bonn81(), 8);

  SECTION("a cap 0.7 degrees across at the zenith equals a directional light at theta = 0") {
    const float radiance = 2000.0f;
    const Image map = row_map(512, 0, radiance);  // row 0: θ < 0.35°
    const double omega = texel_solid_angle(0, map.width, map.height) * map.width;
    check_views(ctx, material, map, 32, 0.01, relative_max, [&](const Direction& view) {
      return render_texture_space_image(ctx, material, view, Direction{0, 0}, static_cast<float>(radiance * omega));
    });
  }

  SECTION("a ring of 2 degrees at theta = 45: its solid angle x the mean image of the ring's lights") {
    const float radiance = 10.0f;
    const Image map = row_map(180, 22, radiance);  // rows of 2°: row 22 spans θ 44° .. 46°
    const double omega = texel_solid_angle(22, map.width, map.height) * map.width;
    std::vector<Direction> ring;
    for (const Direction& l : bonn81())
      if (std::abs(l.theta_deg - 45.0) < 1e-9) ring.push_back(l);
    REQUIRE(ring.size() == 18);
    // Between two samples of the ring the arc bulges outwards past their chord, so the
    // interpolation takes a little from the 60° ring (and the cosine blend rescales it).
    check_views(ctx, material, map, 36, 0.02, relative_rms, [&](const Direction& view) {
      Image expected(16, 16);
      for (const Direction& l : ring) {
        const Image img = render_texture_space_image(ctx, material, view, l, static_cast<float>(radiance * omega / 18));
        for (std::size_t i = 0; i < img.rgb.size(); ++i) expected.rgb[i] += img.rgb[i];
      }
      return expected;
    });
  }

  SECTION("the fast path against the brute force: sky with its sun, studio, a lone sun") {
    Image sun = generate_sky(128);
    for (std::size_t t = 0; t < sun.texels(); ++t)
      if (sun.rgb[t * 3] < 100.0f)
        for (int c = 0; c < 3; ++c) sun.rgb[t * 3 + c] = 0.0f;
    const std::vector<std::pair<std::string, Image>> maps = {
        {"sky", generate_sky(128)}, {"studio", generate_studio(128)}, {"sun", sun}};
    for (const auto& [name, map] : maps)
      for (const Direction& view : kViews) {
        const Image fast = render_texture_space_lit(ctx, material, view, tangent_lights(map, 32));
        const Image reference = reference_image(ctx, material, view, map);
        const double error = relative_rms(fast, reference);
        INFO(name << ", view " << view.theta_deg << "," << view.phi_deg << ": relative RMS " << error);
        // Measured: sky ≤ 1.7 %, studio ≤ 1.5 %, the lone sun ≤ 0.04 % (a light of its own).
        CHECK(error < (name == "sun" ? 0.002 : 0.03));
      }
  }
}

TEST_CASE("environment: on a mesh one bright texel equals the matching directional light",
          "[render][gpu][environment]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("environment_mesh");
  const MaterialGpu material = generated_material(ctx, dir / "m.exr", test13(), 4);
  const Mesh sphere = make_builtin_mesh("sphere", 64);
  SceneParams scene = sphere_scene();
  Image map(64, 32, 0.0f);
  const int row = 9, column = 13;  // EL ≈ 36.6°, AZ ≈ 75.9°
  for (int k = 0; k < 3; ++k) map.at(column, row)[k] = 400.0f;
  EnvironmentLightOptions o;
  o.rotate_deg = 25.0;
  const Image lit = render_mesh_image_lit(ctx, material, sphere, scene, environment_lights(map, o));
  scene.lights = {Light{LightType::Directional, glm::vec3(texel_centre_direction(row, column, 64, 32, 25.0)),
                        glm::vec3(static_cast<float>(400.0 * texel_solid_angle(row, 64, 32)))}};
  const Image directional = render_mesh_image(ctx, material, sphere, scene);
  INFO("relative max difference " << relative_max(lit, directional));
  CHECK(test::mean_value(directional) > 0.01);
  CHECK(relative_max(lit, directional) < 0.01);
}

TEST_CASE("environment: on a mesh a Lambertian sphere under a uniform environment is near albedo x L",
          "[render][gpu][environment]") {
  gpu::Context& ctx = test::gpu_context();
  const MaterialGpu material(ctx, test::lambertian_source(bonn81()));
  const Mesh sphere = make_builtin_mesh("sphere", 96);
  SceneParams scene = sphere_scene();
  scene.background = {0.0f, 0.0f, 0.0f, 0.0f};
  const float radiance = 2.0f;
  const Image lit =
      render_mesh_image_lit(ctx, material, sphere, scene, environment_lights(Image(64, 32, radiance), {}));
  // Every point sees a whole hemisphere of radiance L: exactly albedo × L. The light set's regions
  // that a point's horizon cuts are taken whole or not at all: the fast path's error on a mesh.
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for (int y = 0; y < lit.height; ++y)
    for (int x = 0; x < lit.width; ++x) {
      const float* v = lit.at(x, y);
      if (v[0] <= 0) continue;
      const double ratio = v[0] / (test::kAlbedo[0] * radiance);
      sum += ratio;
      worst = std::max(worst, std::abs(ratio - 1));
      ++n;
    }
  INFO("pixels " << n << ", mean ratio " << sum / double(n) << ", worst |ratio - 1| " << worst);
  REQUIRE(n > 900);
  // Measured with 32 lights: mean ratio 0.950, worst 12 % (always dark: a cut region's light
  // max(0, n·m) is below ∫ max(0, n·ω) L dω).
  CHECK(std::abs(sum / double(n) - 1) < 0.07);
  CHECK(worst < 0.2);
}
