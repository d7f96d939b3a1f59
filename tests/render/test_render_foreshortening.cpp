// The light blend against exact answers: a Lambertian BTF (every image albedo · cos θ_light / π)
// rendered on a plane and a sphere equals albedo · max(0, n·l) · E / π computed per pixel from the
// analytic shape under the cosine blend (between the light rings, past the outermost ring and
// down to the terminator), where the paper's blend is measurably off; and on the generator's
// materials the cosine blend is at least as close to the exact images at held-out lights.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

#include "btf/generator/generator.hpp"
#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/mesh_builtin.hpp"
#include "render/headless.hpp"
#include "lambertian_material.hpp"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

constexpr double kPi = 3.14159265358979323846;
using test::kAlbedo;
using test::lambertian_source;

// The analytic image of a shape: per pixel, the ray through the pixel centre meets the shape at a
// point with a normal (or misses it); `radiance` gives the exact value there.
struct Analytic {
  Image image;
  std::vector<bool> hit;
};

template <typename Intersect, typename Radiance>
Analytic analytic_image(const SceneParams& scene, Intersect intersect, Radiance radiance) {
  const CameraMatrices cam = camera_matrices(scene.camera, scene.width, scene.height);
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(cam.view_projection));
  Analytic a{Image(static_cast<int>(scene.width), static_cast<int>(scene.height)), {}};
  a.hit.assign(std::size_t(scene.width) * scene.height, false);
  for (std::uint32_t y = 0; y < scene.height; ++y)
    for (std::uint32_t x = 0; x < scene.width; ++x) {
      const double nx = (x + 0.5) / scene.width * 2 - 1, ny = (y + 0.5) / scene.height * 2 - 1;
      glm::dvec4 far = inverse * glm::dvec4(nx, ny, 1.0, 1.0), near = inverse * glm::dvec4(nx, ny, 0.0, 1.0);
      const glm::dvec3 from = glm::dvec3(near) / near.w, to = glm::dvec3(far) / far.w;
      glm::dvec3 p, n;
      if (!intersect(from, glm::normalize(to - from), p, n)) continue;
      a.hit[std::size_t(y) * scene.width + x] = true;
      const glm::dvec3 value = radiance(p, n);
      for (int c = 0; c < 3; ++c)
        a.image.at(static_cast<int>(x), static_cast<int>(y))[c] = static_cast<float>(value[c]);
    }
  return a;
}

// Directional light towards `to_light` (unit) of irradiance E at normal incidence: albedo · max(0, n·l) · E / π.
glm::dvec3 lambert(glm::dvec3 n, glm::dvec3 to_light, double irradiance) {
  return kAlbedo * (std::max(0.0, glm::dot(n, to_light)) * irradiance / kPi);
}

struct Comparison {
  double mean_ratio = 0, psnr = 0;
  int pixels = 0;
};

// Over the pixels both the render (background −1) and the analytic shape cover: the mean ratio
// and the PSNR (linear, the analytic image's maximum as peak).
Comparison compare(const Image& got, const Analytic& want) {
  Comparison c;
  double sum_got = 0, sum_want = 0, se = 0, peak = 0;
  for (int y = 0; y < got.height; ++y)
    for (int x = 0; x < got.width; ++x) {
      if (!want.hit[std::size_t(y) * got.width + x] || got.at(x, y)[0] < 0) continue;
      ++c.pixels;
      for (int ch = 0; ch < 3; ++ch) {
        const double g = got.at(x, y)[ch], w = want.image.at(x, y)[ch];
        sum_got += g;
        sum_want += w;
        se += (g - w) * (g - w);
        peak = std::max(peak, w);
      }
    }
  c.mean_ratio = sum_got / sum_want;
  c.psnr = 10 * std::log10(peak * peak / std::max(se / (3.0 * c.pixels), 1e-30));
  return c;
}

SceneParams scene_of(double camera_az, double camera_el, double distance) {
  SceneParams scene;
  scene.width = scene.height = 96;
  scene.camera.azimuth_deg = camera_az;
  scene.camera.elevation_deg = camera_el;
  scene.camera.distance = distance;
  scene.background = {-1.0f, -1.0f, -1.0f, 1.0f};
  return scene;
}

}  // namespace

TEST_CASE("light blend: a Lambertian plane is exact at every light angle under the cosine blend",
          "[render][gpu][foreshortening]") {
  gpu::Context& ctx = test::gpu_context();
  const MaterialGpu material(ctx, lambertian_source(bonn81()));
  const Mesh plane = make_builtin_mesh("plane");  // y = 0, facing +Y
  const auto intersect = [](glm::dvec3 o, glm::dvec3 d, glm::dvec3& p, glm::dvec3& n) {
    if (std::abs(d.y) < 1e-12) return false;
    const double t = -o.y / d.y;
    p = o + t * d;
    n = {0, 1, 0};
    return t > 0 && std::abs(p.x) <= 1 && std::abs(p.z) <= 1;
  };
  for (const double theta : {10.0, 38.0, 61.0, 80.0, 89.0}) {
    for (const double azimuth : {20.0, 115.0}) {
      SceneParams scene = scene_of(30, 55, 3.2);
      const double irradiance = 2.5;
      scene.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(azimuth, 90 - theta),
                            glm::vec3(float(irradiance))}};
      const glm::dvec3 l = glm::dvec3(direction_from_azimuth_elevation(azimuth, 90 - theta));
      const Analytic want = analytic_image(
          scene, intersect, [&](glm::dvec3, glm::dvec3 n) { return lambert(n, glm::normalize(l), irradiance); });
      const Comparison cosine = compare(render_mesh_image(ctx, material, plane, scene), want);
      scene.light_blend = LightBlend::Paper;
      const Comparison paper = compare(render_mesh_image(ctx, material, plane, scene), want);
      INFO("light θ " << theta << " az " << azimuth << ": cosine mean ratio " << cosine.mean_ratio << " PSNR "
                      << cosine.psnr << " dB; paper " << paper.mean_ratio << ", " << paper.psnr << " dB over "
                      << cosine.pixels << " pixels");
      REQUIRE(cosine.pixels > 2000);
      CHECK(std::abs(cosine.mean_ratio - 1) <= 0.005);
      CHECK(cosine.psnr >= 45);
      // The paper's blend: too dark between the rings, too bright past the last one (75°).
      if (theta == 61.0) CHECK(paper.mean_ratio < 0.98);
      if (theta >= 80.0) CHECK(paper.mean_ratio > 1.4);
    }
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("light blend: a Lambertian sphere follows the cosine down to the terminator",
          "[render][gpu][foreshortening]") {
  gpu::Context& ctx = test::gpu_context();
  const MaterialGpu material(ctx, lambertian_source(bonn81()));
  const Mesh sphere = make_builtin_mesh("sphere", 256);  // unit sphere at the origin
  const auto intersect = [](glm::dvec3 o, glm::dvec3 d, glm::dvec3& p, glm::dvec3& n) {
    const double b = glm::dot(o, d), c = glm::dot(o, o) - 1, disc = b * b - c;
    if (disc < 0) return false;
    p = o + (-b - std::sqrt(disc)) * d;
    n = glm::normalize(p);
    return true;
  };

  SECTION("a directional light from the side: the terminator crosses the image") {
    SceneParams scene = scene_of(30, 20, 3.5);
    const double irradiance = 1.5;
    const glm::dvec3 l = glm::dvec3(direction_from_azimuth_elevation(120, 15));
    scene.lights = {Light{LightType::Directional, glm::vec3(l), glm::vec3(float(irradiance))}};
    const Analytic want =
        analytic_image(scene, intersect, [&](glm::dvec3, glm::dvec3 n) { return lambert(n, l, irradiance); });
    const Image got = render_mesh_image(ctx, material, sphere, scene);
    const Comparison cosine = compare(got, want);
    INFO("cosine blend: mean ratio " << cosine.mean_ratio << ", PSNR " << cosine.psnr << " dB over " << cosine.pixels);
    REQUIRE(cosine.pixels > 4000);
    CHECK(std::abs(cosine.mean_ratio - 1) <= 0.005);
    CHECK(cosine.psnr >= 45);
    // The profile towards the terminator: where n·l is small the value is the cosine's, so it
    // fades to 0 (the paper's blend holds about a quarter of full brightness there).
    const double full = kAlbedo[0] * irradiance / kPi;
    int near_terminator = 0;
    for (int y = 0; y < got.height; ++y)
      for (int x = 0; x < got.width; ++x) {
        if (!want.hit[std::size_t(y) * got.width + x] || got.at(x, y)[0] < 0) continue;
        const double cos_l = want.image.at(x, y)[0] / full;  // n·l of the analytic sphere
        if (cos_l <= 0 || cos_l > 0.26) continue;            // beyond the outermost ring (75°)
        ++near_terminator;
        INFO("pixel " << x << ", " << y << ": n·l " << cos_l << " got " << got.at(x, y)[0] / full);
        REQUIRE(std::abs(got.at(x, y)[0] / full - cos_l) <= 0.01);
      }
    CHECK(near_terminator > 100);
    scene.light_blend = LightBlend::Paper;
    const Comparison paper = compare(render_mesh_image(ctx, material, sphere, scene), want);
    INFO("paper blend: mean ratio " << paper.mean_ratio << ", PSNR " << paper.psnr << " dB");
    CHECK(paper.psnr < cosine.psnr - 10);
  }

  SECTION("a point light: 1/r² and the cosine at every point") {
    SceneParams scene = scene_of(200, 35, 3.5);
    const glm::dvec3 position{-1.2, 1.6, 1.9};
    const double intensity = 6.0;
    scene.lights = {Light{LightType::Point, glm::vec3(position), glm::vec3(float(intensity))}};
    const Analytic want = analytic_image(scene, intersect, [&](glm::dvec3 p, glm::dvec3 n) {
      const glm::dvec3 d = position - p;
      return lambert(n, glm::normalize(d), intensity / glm::dot(d, d));
    });
    const Comparison cosine = compare(render_mesh_image(ctx, material, sphere, scene), want);
    INFO("cosine blend: mean ratio " << cosine.mean_ratio << ", PSNR " << cosine.psnr << " dB over " << cosine.pixels);
    REQUIRE(cosine.pixels > 4000);
    CHECK(std::abs(cosine.mean_ratio - 1) <= 0.005);
    CHECK(cosine.psnr >= 45);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("light blend: on the generator's materials the cosine blend is at least as close at held-out lights",
          "[render][gpu][foreshortening]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_light_blend");
  const DirectionSet dirs = test13();
  const std::vector<Direction> views = {{0, 0}, {30, 60}};
  const std::vector<Direction> held_out = {{15, 40}, {45, 10}, {45, 130}, {52, 250}, {70, 80}, {80, 300}};
  for (const std::string& name : generator_material_names()) {
    const auto path = test::make_compressed_material(dir / (name + ".exr"), name, 16, dirs,
                                                     static_cast<int>(dirs.size()) - 1, Storage::Float);
    const CompressedBtf file(path);
    const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
    const ProceduralMaterial exact(MaterialParams{name, 3, 16});
    double se[2] = {0, 0}, peak = 0;
    std::size_t n = 0;
    for (const Direction& v : views)
      for (const Direction& l : held_out) {
        const Image want = exact.evaluate(v, l);
        const Image cosine = render_texture_space_image(ctx, material, v, l, 1.0f, LightBlend::Cosine);
        const Image paper = render_texture_space_image(ctx, material, v, l, 1.0f, LightBlend::Paper);
        for (std::size_t i = 0; i < want.rgb.size(); ++i) {
          se[0] += std::pow(double(cosine.rgb[i]) - want.rgb[i], 2);
          se[1] += std::pow(double(paper.rgb[i]) - want.rgb[i], 2);
          peak = std::max(peak, double(want.rgb[i]));
        }
        n += want.rgb.size();
      }
    const double psnr_cosine = 10 * std::log10(peak * peak * n / se[0]);
    const double psnr_paper = 10 * std::log10(peak * peak * n / se[1]);
    INFO(name << ": held-out lights PSNR cosine " << psnr_cosine << " dB, paper " << psnr_paper << " dB");
    CHECK(psnr_cosine >= psnr_paper);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
