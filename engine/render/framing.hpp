// The default view of a scene (docs/rendering.md, "Framing"): the bounds of what is drawn, a
// camera that frames them from the glTF front and slightly above, clip planes that follow the
// scene's size, a light from the camera's side, and the share of the image the mesh covers.
// World convention (glTF): +Y up, +Z the front, units metres.
#pragma once
#include <string>

#include <glm/vec3.hpp>

#include "core/image.hpp"
#include "io/mesh.hpp"
#include "render/headless.hpp"

namespace vkbtf::render {

// Axis-aligned bounds of the vertices that the triangles use (after node transforms).
struct SceneBounds {
  glm::dvec3 min{0.0}, max{0.0};
  bool valid = false;  // false: no finite vertex
  [[nodiscard]] glm::dvec3 center() const { return (min + max) * 0.5; }
  [[nodiscard]] double radius() const;  // half the diagonal: the bounding sphere about center()
};
[[nodiscard]] SceneBounds mesh_bounds(const Mesh& mesh);

// The default camera direction: azimuth 300° (30° to the +X side of the front, AZ 270, which
// looks from +Z), 25° above the horizon.
inline constexpr double kFramingAzimuthDeg = 300.0;
inline constexpr double kFramingElevationDeg = 25.0;
// The bounding sphere fills at most this share of the narrower field of view's half-angle sine.
inline constexpr double kFramingMargin = 1.15;

// The distance from the bounds' centre at which their bounding sphere fits both fields of view
// (vertical fov_y, horizontal from the aspect) with kFramingMargin; for a point-like scene a
// small positive distance.
[[nodiscard]] double framing_distance(const SceneBounds& bounds, double fov_y_deg, double aspect);
// Near and far planes that enclose the bounding sphere as seen from the camera (a 0.1-unit can
// and a 1000-unit engine alike), written into `camera`.
void fit_clip_planes(CameraParams& camera, const SceneBounds& bounds);

// The default light for a camera: directional, from 40° further round in azimuth and 30° higher
// (at most 80°), so the side the camera sees is lit.
[[nodiscard]] Light default_light(const CameraParams& camera, float intensity = 1.0f);

// The share of pixels the mesh covers (alpha > 0.5); 1 when the image has no alpha.
[[nodiscard]] double coverage(const Image& image);
// A warning for a coverage of 0, under 1 % or the whole image; empty otherwise.
[[nodiscard]] std::string coverage_warning(double coverage);

}  // namespace vkbtf::render
