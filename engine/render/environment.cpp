// Environment maps: loading, validation, the texel ↔ direction conventions and the procedural
// sky and studio (environment.hpp; docs/environment.md).
#include "render/environment.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/geometric.hpp>
#include <glm/common.hpp>

#include "core/error.hpp"
#include "io/image_io.hpp"

namespace vkbtf::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Each texel of an H = width/2 map filled with the mean of `radiance` over 4 × 4 directions
// spread over it (so features smaller than a texel keep their power).
Image fill_map(int width, const std::function<glm::dvec3(glm::dvec3)>& radiance) {
  VKBTF_CHECK(width >= 8 && width % 2 == 0, "environment width " << width << " must be even and at least 8");
  const int height = width / 2;
  Image image(width, height);
  constexpr int kSub = 4;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      glm::dvec3 sum(0.0), weight_sum(0.0);
      for (int i = 0; i < kSub; ++i)
        for (int j = 0; j < kSub; ++j) {
          const double theta = kPi * (r + (i + 0.5) / kSub) / height;
          const double az = 2 * kPi * (c + (j + 0.5) / kSub) / width;
          const double w = std::sin(theta);  // solid-angle weight inside the texel
          sum += w * radiance(environment_direction(theta, az));
          weight_sum += glm::dvec3(w);
        }
      const glm::dvec3 v = sum / weight_sum;
      for (int k = 0; k < 3; ++k) image.at(c, r)[k] = static_cast<float>(v[k]);
    }
  return image;
}

// 1 inside the region of azimuths [az0, az1] and elevations [el0, el1] (degrees), else 0.
double inside(glm::dvec3 d, double az0, double az1, double el0, double el1) {
  const double el = std::asin(std::clamp(d.y, -1.0, 1.0)) / kDeg;
  double az = std::atan2(-d.z, d.x) / kDeg;
  if (az < 0) az += 360.0;
  return (az >= az0 && az <= az1 && el >= el0 && el <= el1) ? 1.0 : 0.0;
}

}  // namespace

glm::dvec3 environment_direction(double theta, double azimuth) {
  return {std::sin(theta) * std::cos(azimuth), std::cos(theta), -std::sin(theta) * std::sin(azimuth)};
}

glm::dvec3 environment_to_tangent(glm::dvec3 world) { return {world.x, -world.z, world.y}; }

glm::dvec3 texel_centre_direction(int row, int column, int width, int height, double rotate_deg) {
  return environment_direction(kPi * (row + 0.5) / height, 2 * kPi * (column + 0.5) / width + rotate_deg * kDeg);
}

double texel_solid_angle(int row, int width, int height) {
  return (std::cos(kPi * row / height) - std::cos(kPi * (row + 1) / height)) * 2 * kPi / width;
}

glm::dvec3 texel_vector_integral(int row, int column, int width, int height) {
  const double t0 = kPi * row / height, t1 = kPi * (row + 1) / height;
  const double a0 = 2 * kPi * column / width, a1 = 2 * kPi * (column + 1) / width;
  // ∫ sin²θ dθ and ∫ sin θ cos θ dθ over [t0, t1]; the azimuth integrals of cos and −sin.
  const double s2 = (t1 - t0) / 2 - (std::sin(2 * t1) - std::sin(2 * t0)) / 4;
  const double sc = (std::sin(t1) * std::sin(t1) - std::sin(t0) * std::sin(t0)) / 2;
  return {s2 * (std::sin(a1) - std::sin(a0)), sc * (a1 - a0), s2 * (std::cos(a1) - std::cos(a0))};
}

void validate_environment(const Image& image, const std::string& name) {
  VKBTF_CHECK(image.width > 0 && image.height > 0 && image.width == 2 * image.height,
              name << ": an environment map must be twice as wide as it is high (equirectangular), this one is "
                   << image.width << " x " << image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const float v = image.at(x, y)[c];
        VKBTF_CHECK(std::isfinite(v), name << ": texel (column " << x << ", row " << y << ") is not finite (" << v
                                           << "); an environment holds finite radiance");
        VKBTF_CHECK(v >= 0.0f, name << ": texel (column " << x << ", row " << y << ") is negative (" << v
                                    << "); an environment holds radiance >= 0");
      }
}

EnvironmentMap load_environment(const std::filesystem::path& path) {
  EnvironmentMap env{read_image_file(path), path.string()};
  validate_environment(env.image, env.name);
  return env;
}

Image generate_sky(int width) {
  const glm::dvec3 sun = environment_direction((90.0 - 40.0) * kDeg, 120.0 * kDeg);
  const double sun_radius = 0.55 * kDeg, sun_cos = std::cos(sun_radius);
  Image image = fill_map(width, [](glm::dvec3 d) {
    if (d.y < 0) return glm::dvec3(0.12, 0.10, 0.08) * (0.6 + 0.4 * (1.0 + d.y));
    const double t = std::pow(1.0 - d.y, 3.0);  // towards the horizon
    return glm::mix(glm::dvec3(0.10, 0.22, 0.60), glm::dvec3(0.75, 0.80, 0.90), t);
  });
  // The sun: each texel near it gets the sun's radiance × the fraction of its solid angle the
  // cap covers (64 × 64 directions a texel), so its power does not depend on the resolution.
  const int height = width / 2;
  const double texel = kPi / height;
  constexpr int kSub = 64;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      if (std::acos(std::clamp(glm::dot(texel_centre_direction(r, c, width, height), sun), -1.0, 1.0)) >
          sun_radius + 2 * texel)
        continue;
      double covered = 0, all = 0;
      for (int i = 0; i < kSub; ++i)
        for (int j = 0; j < kSub; ++j) {
          const double theta = kPi * (r + (i + 0.5) / kSub) / height, az = 2 * kPi * (c + (j + 0.5) / kSub) / width;
          const double w = std::sin(theta);
          all += w;
          if (glm::dot(environment_direction(theta, az), sun) >= sun_cos) covered += w;
        }
      const glm::dvec3 add = glm::dvec3(1.0, 0.93, 0.82) * (1.2e4 * covered / all);
      for (int k = 0; k < 3; ++k) image.at(c, r)[k] += static_cast<float>(add[k]);
    }
  return image;
}

Image generate_studio(int width) {
  return fill_map(width, [](glm::dvec3 d) {
    glm::dvec3 v = d.y >= 0 ? glm::dvec3(0.05) : glm::dvec3(0.02);
    v += glm::dvec3(6.0, 5.8, 5.4) * inside(d, 30, 60, 25, 45);       // key
    v += glm::dvec3(1.2, 1.3, 1.5) * inside(d, 140, 180, 5, 30);      // fill
    v += glm::dvec3(10.0, 10.0, 10.0) * inside(d, 275, 285, 35, 65);  // rim
    return v;
  });
}

Image generate_environment(const std::string& kind, int width) {
  if (kind == "sky") return generate_sky(width);
  if (kind == "studio") return generate_studio(width);
  throw Error("unknown environment '" + kind + "' (expected sky or studio)");
}

Image environment_by_name_or_file(const std::string& spec, int width) {
  if (spec == "sky" || spec == "studio") return generate_environment(spec, width);
  return load_environment(spec).image;
}

}  // namespace vkbtf::render
