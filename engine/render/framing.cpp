// Framing the scene: bounds, the fitted camera distance, clip planes, the default light, coverage.
#include "render/framing.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vkbtf::render {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}

double SceneBounds::radius() const { return valid ? 0.5 * glm::length(max - min) : 0.0; }

SceneBounds mesh_bounds(const Mesh& mesh) {
  SceneBounds b;
  for (const std::uint32_t i : mesh.indices) {
    if (i >= mesh.positions.size()) continue;
    const glm::dvec3 p(mesh.positions[i]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (!b.valid) {
      b.min = b.max = p;
      b.valid = true;
    } else {
      b.min = glm::min(b.min, p);
      b.max = glm::max(b.max, p);
    }
  }
  return b;
}

double framing_distance(const SceneBounds& bounds, double fov_y_deg, double aspect) {
  const double half_y = 0.5 * fov_y_deg * kDegToRad;
  const double half_x = std::atan(std::tan(half_y) * aspect);
  const double r = std::max(bounds.radius(), 1e-6 * std::max(1.0, glm::length(bounds.center())));
  return kFramingMargin * r / std::sin(std::min(half_x, half_y));
}

void fit_clip_planes(CameraParams& camera, const SceneBounds& bounds) {
  const double r = std::max(bounds.radius(), 1e-9);
  const glm::dvec3 eye =
      camera.target +
      glm::dvec3(direction_from_azimuth_elevation(camera.azimuth_deg, camera.elevation_deg)) * camera.distance;
  const double d = glm::length(eye - bounds.center());
  camera.far_plane = 1.05 * (d + r);
  camera.near_plane = std::max(d - 1.05 * r, 1e-4 * camera.far_plane);
}

Light default_light(const CameraParams& camera, float intensity) {
  Light l;
  l.type = LightType::Directional;
  l.vector = direction_from_azimuth_elevation(camera.azimuth_deg + 40.0, std::min(camera.elevation_deg + 30.0, 80.0));
  l.radiance = glm::vec3(intensity);
  return l;
}

double coverage(const Image& image) {
  if (image.alpha.empty()) return 1.0;
  std::size_t covered = 0;
  for (const float a : image.alpha) covered += a > 0.5f ? 1 : 0;
  return static_cast<double>(covered) / static_cast<double>(image.alpha.size());
}

std::string coverage_warning(double c) {
  if (c <= 0.0) return "the mesh covers no pixel of the image: check --camera and --target";
  if (c < 0.01) return "the mesh covers under 1 % of the image: the camera may be too far from it";
  if (c >= 1.0) return "the mesh covers the whole image: the camera may be inside it or too close";
  return {};
}

}  // namespace vkbtf::render
