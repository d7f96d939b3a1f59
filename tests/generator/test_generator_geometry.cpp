// BTF behaviour of the generated images, pinned on the test materials `bump` (a glossy spherical
// cap of height 3 and base radius 8 centred in a 32² image) and `step` (a plateau of height 2 left
// of the centre of a 48² image, noise albedo): the orientation of docs/design.md §2, moving highlights,
// cast shadows of the predicted length, and parallax of h·tanθ along the view azimuth; and cast
// shadows on pebbles. Exact Lambert values and shadow depths are checked on the direct lighting
// model (no indirect light adds to them); the measured model's are in test_generator_lighting.cpp.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/glm.hpp>

#include "btf/generator/generator.hpp"
#include "btf/generator/materials.hpp"

using namespace vkbtf;

namespace {
constexpr double kPi = 3.14159265358979323846;
double tan_deg(double d) { return std::tan(d * kPi / 180.0); }

// Mean red value over the texels whose centres (u, r) = (col + 0.5, row + 0.5) satisfy `inside`.
template <class Pred>
double mean_where(const Image& im, Pred inside) {
  double s = 0;
  int n = 0;
  for (int row = 0; row < im.height; ++row)
    for (int col = 0; col < im.width; ++col)
      if (inside(col + 0.5, row + 0.5)) s += im.at(col, row)[0], ++n;
  REQUIRE(n > 0);
  return s / n;
}

// The image value at continuous column u (texel centres at col + 0.5) of a row, linearly
// interpolated: what the generator's bilinear lattice gives between texel centres on flat ground.
float lerp_column(const Image& im, int row, double u, int channel) {
  const double c = u - 0.5;
  const int i = static_cast<int>(std::floor(c));
  const auto f = static_cast<float>(c - i);
  return im.at(i, row)[channel] * (1 - f) + im.at(i + 1, row)[channel] * f;
}
float lerp_row(const Image& im, int col, double r, int channel) {
  const double c = r - 0.5;
  const int i = static_cast<int>(std::floor(c));
  const auto f = static_cast<float>(c - i);
  return im.at(col, i)[channel] * (1 - f) + im.at(col, i + 1)[channel] * f;
}
}  // namespace

TEST_CASE("generator: a bump lit from φ = 0 is bright on its right flank, from φ = 90 on its top flank",
          "[generator]") {
  const ProceduralMaterial bump({"bump", 1, 32});
  const double c = 16;                                       // the cap's centre in (u, r)
  auto flank = [&](const Image& im, double du, double dr) {  // mean over the flank towards (du, dr)
    return mean_where(im, [&](double u, double r) {
      const double along = (u - c) * du + (r - c) * dr, across = (u - c) * dr - (r - c) * du;
      return along > 2 && along < 7 && std::fabs(across) < 3;
    });
  };
  struct Case {
    double phi, du, dr;
  };  // light azimuth and the image direction it should light
  for (const Case k : {Case{0, 1, 0}, Case{90, 0, -1}, Case{180, -1, 0}, Case{270, 0, 1}}) {
    INFO("light φ = " << k.phi);
    const Image im = bump.evaluate({0, 0}, {60, k.phi});
    CHECK(flank(im, k.du, k.dr) > 2 * flank(im, -k.du, -k.dr));
  }
  // Flat ground far from the cap is exactly Lambertian: albedo · cos θ / π (the lobe is ~1e-23 there).
  const Image im = ProceduralMaterial({"bump", 1, 32, GeneratorLighting::Direct}).evaluate({0, 0}, {60, 0});
  CHECK(im.at(0, 0)[1] == Approx(0.3 * 0.5 / kPi).epsilon(1e-5));
}

TEST_CASE("generator: the highlight on the bump moves with the light to where the normal bisects", "[generator]") {
  const ProceduralMaterial bump({"bump", 1, 32});
  const double sphere_radius = (8.0 * 8.0 + 3.0 * 3.0) / (2 * 3.0);
  for (const auto& light : std::vector<Direction>{{30, 0}, {45, 0}, {45, 90}, {45, 180}, {45, 270}, {60, 45}}) {
    INFO("light θ = " << light.theta_deg << ", φ = " << light.phi_deg);
    const Image im = bump.evaluate({0, 0}, light);
    int best_col = 0, best_row = 0;
    for (int row = 0; row < im.height; ++row)
      for (int col = 0; col < im.width; ++col)
        if (im.at(col, row)[0] > im.at(best_col, best_row)[0]) best_col = col, best_row = row;
    // Seen from straight above, the peak is where the cap's normal is the half vector: tilted by
    // θ/2 towards the light, at sin(θ/2)·R from the centre; +y is up, so the row offset is −sin φ.
    const double offset = sphere_radius * std::sin(light.theta_deg * kPi / 360.0);
    const double u = 16 + offset * std::cos(light.phi_deg * kPi / 180.0);
    const double r = 16 - offset * std::sin(light.phi_deg * kPi / 180.0);
    CHECK(std::hypot(best_col + 0.5 - u, best_row + 0.5 - r) <= 1.0);
  }
}

TEST_CASE("generator: a step casts a shadow of length h·tanθ onto ground that faces the light", "[generator]") {
  const ProceduralMaterial step({"step", 5, 48, GeneratorLighting::Direct});
  const Image albedo = step.albedo_map();
  const double plateau_edge = 23.5, h = 2;  // last texel centre at full height
  for (const double theta : {75.0, 60.0}) {
    INFO("light θ = " << theta);
    const double cos_theta = std::cos(theta * kPi / 180.0);
    // Light from the left (φ = 180): the ground right of the step faces it (n·l = cos θ > 0).
    const Image im = step.evaluate({0, 0}, {theta, 180});
    double edge_sum = 0;
    for (int row = 0; row < 48; ++row) {
      double previous = 0;
      double edge = -1;
      for (int col = 25; col < 48; ++col) {  // flat ground: visibility = value / (albedo cos θ / π)
        const double visibility = im.at(col, row)[0] / (albedo.at(col, row)[0] * cos_theta / kPi);
        const double u = col + 0.5;
        if (u < plateau_edge + h * tan_deg(theta) - 1.5) REQUIRE(visibility < 0.05);
        if (u > plateau_edge + h * tan_deg(theta) + 1.0) REQUIRE(visibility == Approx(1).epsilon(1e-4));
        if (edge < 0 && visibility >= 0.5) edge = col == 25 ? u : u - (visibility - 0.5) / (visibility - previous);
        previous = visibility;
      }
      edge_sum += edge;
    }
    const double length = edge_sum / 48 - plateau_edge;
    CHECK(std::fabs(length - h * tan_deg(theta)) < 1.0);
    // Lit from the right instead, the same ground is unshadowed.
    const Image other = step.evaluate({0, 0}, {theta, 0});
    for (int col = 25; col < 48; ++col)
      REQUIRE(other.at(col, 7)[0] / (albedo.at(col, 7)[0] * cos_theta / kPi) == Approx(1).epsilon(1e-4));
  }
}

TEST_CASE("generator: a view at θ = 75 shows the plateau displaced by h·tanθ along the view azimuth", "[generator]") {
  const ProceduralMaterial step({"step", 5, 48});
  const Direction overhead_light{0, 0};
  const Image top = step.evaluate({0, 0}, overhead_light);
  const double shift = 2 * tan_deg(75);  // 7.46 texels
  // Viewer towards +x: texel u shows the plateau point at u + shift; flat ground right of the step is
  // seen where it lies.
  const Image right = step.evaluate({75, 0}, overhead_light);
  for (int row = 0; row < 48; ++row) {
    for (int col = 0; col + 0.5 + shift <= 22.5; ++col)
      REQUIRE(right.at(col, row)[0] == Approx(lerp_column(top, row, col + 0.5 + shift, 0)).margin(1e-5));
    for (int col = 26; col < 48; ++col) REQUIRE(right.at(col, row)[0] == Approx(top.at(col, row)[0]).margin(1e-5));
  }
  // Viewer towards −x: the plateau shifts the other way and hides the ground behind the step (cols 24…29).
  const Image left = step.evaluate({75, 180}, overhead_light);
  for (int row = 0; row < 48; ++row)
    for (int col = 8; col + 0.5 - shift <= 22.5; ++col)
      REQUIRE(left.at(col, row)[0] == Approx(lerp_column(top, row, col + 0.5 - shift, 0)).margin(1e-5));
  // Viewer towards +y (the top of the image): the plateau shows what lies shift texels higher up.
  const Image up = step.evaluate({75, 90}, overhead_light);
  for (int row = 8; row < 48; ++row)
    for (int col = 0; col <= 22; ++col)
      REQUIRE(up.at(col, row)[0] == Approx(lerp_row(top, col, row + 0.5 - shift, 0)).margin(1e-5));
}

TEST_CASE("generator: under a grazing light, pebbles facing the light lie dark in their neighbours' shadows",
          "[generator]") {
  const ProceduralMaterial pebbles({"pebbles", 1, 48, GeneratorLighting::Direct});
  const Image albedo = pebbles.albedo_map();
  const auto& field = pebbles.field();
  auto count_shadowed = [&](const Direction& light) {
    const Image im = pebbles.evaluate({0, 0}, light);
    const glm::dvec3 l = light.vec();
    int facing = 0, dark = 0;
    for (int row = 0; row < 48; ++row)
      for (int col = 0; col < 48; ++col) {
        // The generator's normal: central differences of the field one texel apart.
        const double x = col + 0.5, y = -(row + 0.5);
        const glm::dvec3 n = glm::normalize(glm::dvec3(field.height(x - 0.5, y) - field.height(x + 0.5, y),
                                                       field.height(x, y - 0.5) - field.height(x, y + 0.5), 1.0));
        const double nl = glm::dot(n, l);
        if (nl < 0.2) continue;
        ++facing;
        // Seen from above the value is at least the Lambert part unless the texel is shadowed.
        if (im.at(col, row)[0] < 0.05 * albedo.at(col, row)[0] * nl / kPi) ++dark;
      }
    return std::pair{facing, dark};
  };
  const auto [facing_grazing, dark_grazing] = count_shadowed({75, 30});
  CHECK(facing_grazing > 48 * 48 / 4);
  CHECK(dark_grazing > facing_grazing / 10);  // cast shadows, not just N·L
  const auto [facing_overhead, dark_overhead] = count_shadowed({0, 0});
  CHECK(facing_overhead > 48 * 48 / 2);
  CHECK(dark_overhead == 0);
}
