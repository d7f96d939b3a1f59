// Environment maps on the CPU: the texel ↔ direction conventions (docs/environment.md), the
// exact texel integrals, the median-cut light set (power kept, a sun captured as its own light,
// Lambertian irradiance exact), the procedural maps, and bad maps refused with one error naming
// the file and the first bad texel.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/error.hpp"
#include "io/image_io.hpp"
#include "io/rgbe.hpp"
#include "render/environment.hpp"
#include "render/environment_lights.hpp"
#include "render/renderer.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {
constexpr double kPi = 3.14159265358979323846;

double mean_channel(glm::dvec3 v) { return (v.x + v.y + v.z) / 3.0; }
}  // namespace

TEST_CASE("environment: texel centres follow dir:AZ,EL, rotation adds to the azimuth", "[render][environment]") {
  const int w = 16, h = 8;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const double az = 360.0 * (c + 0.5) / w, el = 90.0 - 180.0 * (r + 0.5) / h;
      const glm::dvec3 expected(direction_from_azimuth_elevation(az, el));
      CHECK(glm::length(texel_centre_direction(r, c, w, h) - expected) < 1e-6);
      const glm::dvec3 rotated(direction_from_azimuth_elevation(az + 30.0, el));
      CHECK(glm::length(texel_centre_direction(r, c, w, h, 30.0) - rotated) < 1e-6);
    }
  // Row 0 is up (+Y), column 0 starts at +X and the azimuth grows towards −Z.
  CHECK(texel_centre_direction(0, 0, w, h).y > 0.98);
  CHECK(texel_centre_direction(h / 2, w / 4, w, h).z < -0.9);  // AZ ≈ 90°: −Z
  // In the tangent frame the normal is up and the azimuth is φ (local x = +X, local y = −Z).
  const glm::dvec3 t = environment_to_tangent(environment_direction(kPi / 3, kPi / 4));
  const glm::dvec3 local(local_direction(Direction{60.0, 45.0}));
  CHECK(glm::length(t - local) < 1e-6);
}

TEST_CASE("environment: solid angles and vector integrals of the texels are exact", "[render][environment]") {
  const int w = 32, h = 16;
  double total = 0;
  glm::dvec3 upper(0.0), all(0.0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      total += texel_solid_angle(r, w, h);
      const glm::dvec3 v = texel_vector_integral(r, c, w, h);
      all += v;
      if (r < h / 2) upper += v;
      // A texel's vector integral is its solid angle towards (nearly) its centre.
      CHECK(glm::length(v) <= texel_solid_angle(r, w, h) * (1 + 1e-12));
      CHECK(glm::dot(glm::normalize(v), texel_centre_direction(r, c, w, h)) > 0.999);
    }
  CHECK(total == Approx(4 * kPi).epsilon(1e-12));
  // ∫ over the upper hemisphere of ω dω = (0, π, 0): cos θ integrates to π.
  CHECK(upper.y == Approx(kPi).epsilon(1e-12));
  CHECK(std::abs(upper.x) + std::abs(upper.z) < 1e-12);
  CHECK(glm::length(all) < 1e-12);
}

TEST_CASE("environment lights: power kept, a sun captured, Lambertian irradiance exact", "[render][environment]") {
  SECTION("a uniform map: the lights' irradiance on a surface facing up is π L") {
    const Image map(64, 32, 2.0f);
    EnvironmentLightOptions o;
    o.count = 24;
    o.upper_only = true;
    const auto lights = environment_lights(map, o);
    CHECK(lights.size() == 24);
    double irradiance = 0;
    for (const auto& l : lights) {
      CHECK(l.direction.y > 0);  // every region lies above the horizon
      irradiance += l.intensity.x * l.direction.y;
    }
    CHECK(irradiance == Approx(2.0 * kPi).epsilon(1e-9));
    // With the lower half: as many lights, the same above, irradiance π L from below too.
    o.upper_only = false;
    double below = 0;
    for (const auto& l : environment_lights(map, o))
      if (l.direction.y < 0) below -= l.intensity.x * l.direction.y;
    CHECK(below == Approx(2.0 * kPi).epsilon(1e-9));
  }
  SECTION("the sky: a sun a fraction of a degree across becomes lights of its own") {
    const Image sky = generate_sky(256);
    EnvironmentLightOptions o;
    o.count = 32;
    const auto lights = environment_lights(sky, o);
    const glm::dvec3 sun = environment_direction((90.0 - 40.0) * kPi / 180, 120.0 * kPi / 180);
    double sun_power = 0, total = 0;
    for (const auto& l : lights) {
      total += mean_channel(l.intensity);
      if (glm::dot(l.direction, sun) > std::cos(2.0 * kPi / 180)) sun_power += mean_channel(l.intensity);
    }
    double map_power = 0;
    for (int r = 0; r < sky.height; ++r)
      for (int c = 0; c < sky.width; ++c) {
        const float* v = sky.at(c, r);
        map_power += texel_solid_angle(r, sky.width, sky.height) * (double(v[0]) + v[1] + v[2]) / 3;
      }
    // The lights carry the map's power (less only what |vector| / power takes from wide regions).
    CHECK(total <= map_power * (1 + 1e-9));
    CHECK(total > 0.9 * map_power);
    // The sun: π (0.55°)² × 1.2·10⁴ × its colour's mean, within 2° of its direction.
    const double sun_expected = kPi * std::pow(0.55 * kPi / 180, 2) * 1.2e4 * (1.0 + 0.93 + 0.82) / 3;
    CHECK(sun_power == Approx(sun_expected).epsilon(0.05));
  }
  SECTION("one bright texel: one light towards its centre carrying L Ω") {
    Image map(32, 16, 0.0f);
    map.at(5, 3)[0] = map.at(5, 3)[1] = map.at(5, 3)[2] = 100.0f;
    EnvironmentLightOptions o;
    o.rotate_deg = 40.0;
    o.intensity = 0.5;
    const auto lights = environment_lights(map, o);
    REQUIRE(lights.size() == 1);
    CHECK(glm::dot(lights[0].direction, texel_centre_direction(3, 5, 32, 16, 40.0)) > 0.9999);
    CHECK(lights[0].intensity.x == Approx(50.0 * texel_solid_angle(3, 32, 16)).epsilon(0.01));
  }
}

TEST_CASE("environment: the procedural sky and studio are valid maps", "[render][environment]") {
  for (const std::string kind : {"sky", "studio"}) {
    const Image map = generate_environment(kind, 64);
    CHECK(map.width == 64);
    CHECK(map.height == 32);
    CHECK_NOTHROW(validate_environment(map, kind));
  }
  CHECK_THROWS_AS(generate_environment("beach", 64), Error);
  // The studio's key light is brighter than its room; the sky's zenith bluer than its horizon.
  const Image studio = generate_studio(360);  // texel (column c, row r): AZ = c + 0.5, EL = 89.5 − r
  CHECK(studio.at(45, 55)[0] > 50 * studio.at(220, 20)[0]);
  const Image sky = generate_sky(360);
  CHECK(sky.at(0, 0)[2] / sky.at(0, 0)[0] > sky.at(0, 88)[2] / sky.at(0, 88)[0]);
}

TEST_CASE("environment: bad maps are refused naming the file and the first bad texel", "[render][environment]") {
  test::ScratchDir dir("environment_bad");
  const auto error_of = [](const std::filesystem::path& p) {
    try {
      (void)load_environment(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Image good(16, 8, 0.5f);
  write_exr(dir / "good.exr", good);
  CHECK(load_environment(dir / "good.exr").image.width == 16);
  write_rgbe(dir / "good.hdr", good);
  const EnvironmentMap hdr = load_environment(dir / "good.hdr");
  CHECK(hdr.image.height == 8);
  CHECK(hdr.image.at(3, 2)[1] == Approx(0.5f).epsilon(0.01));

  write_exr(dir / "square.exr", Image(8, 8, 1.0f));
  CHECK_THAT(error_of(dir / "square.exr"), Catch::Contains("square.exr") && Catch::Contains("twice as wide"));
  Image negative = good;
  negative.at(7, 3)[2] = -1.0f;
  negative.at(9, 5)[0] = -2.0f;
  write_exr(dir / "negative.exr", negative);
  CHECK_THAT(error_of(dir / "negative.exr"),
             Catch::Contains("negative.exr") && Catch::Contains("column 7, row 3") && Catch::Contains("negative"));
  Image inf = good;
  inf.at(2, 1)[1] = std::numeric_limits<float>::infinity();
  CHECK_THROWS_WITH(validate_environment(inf, "inf.exr"),
                    Catch::Contains("inf.exr") && Catch::Contains("column 2, row 1") && Catch::Contains("not finite"));
  Image nan = good;
  nan.at(4, 6)[0] = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(validate_environment(nan, "nan.exr"), Catch::Contains("column 4, row 6"));
  test::write_bytes(dir / "junk.hdr", {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'});
  CHECK_THAT(error_of(dir / "junk.hdr"), Catch::Contains("junk.hdr"));
  CHECK_THAT(error_of(dir / "missing.exr"), Catch::Contains("missing.exr"));
}
