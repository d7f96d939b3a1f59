// Environment maps (docs/environment.md): equirectangular HDR images lighting a scene, their
// loading and validation, the conventions that tie a texel to a direction, and the project's own
// procedural environments (a sky with a sun, a three-light studio).
//
// Conventions: width = 2 × height; row 0 at the top, towards up (+Y in the world; the surface
// normal in texture space). Texel (r, c) of an H-row, W-column map is constant radiance over the
// polar angles [πr/H, π(r+1)/H] from up and the azimuths [2πc/W, 2π(c+1)/W], azimuth as `dir:AZ,EL`
// (from +X towards −Z), plus the map's rotation.
#pragma once
#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

#include "core/image.hpp"

namespace vkbtf::render {

struct EnvironmentMap {
  Image image;       // linear radiance, W = 2H
  std::string name;  // the file, for messages
};

// Reads an OpenEXR or Radiance .hdr map (format from the file's bytes) and validates it; one
// vkbtf::Error "PATH: problem" for an unreadable file, a size that is not 2:1, or a NaN, infinite
// or negative value (naming the first such texel).
[[nodiscard]] EnvironmentMap load_environment(const std::filesystem::path& path);
// The checks of load_environment on an image already in memory; `name` names it in the error.
void validate_environment(const Image& image, const std::string& name);

// World direction (+Y up) at polar angle θ from up and azimuth `azimuth` (radians, from +X
// towards −Z): (sin θ cos az, cos θ, −sin θ sin az).
[[nodiscard]] glm::dvec3 environment_direction(double theta, double azimuth);
// The same direction in a tangent frame whose normal is the map's up: (x, −z, y) of the world
// vector, so the azimuth is the BTF's φ (docs/design.md §2).
[[nodiscard]] glm::dvec3 environment_to_tangent(glm::dvec3 world);
// Direction through the centre of texel (row, column), the map rotated by `rotate_deg` about up.
[[nodiscard]] glm::dvec3 texel_centre_direction(int row, int column, int width, int height, double rotate_deg = 0.0);
// Solid angle of a texel of `row`: (cos θ0 − cos θ1) · 2π / W.
[[nodiscard]] double texel_solid_angle(int row, int width, int height);
// ∫ ω dω over the texel (exact): the vector irradiance of unit radiance over it.
[[nodiscard]] glm::dvec3 texel_vector_integral(int row, int column, int width, int height);

// The project's environments, H = width / 2 rows:
// Sky: a blue gradient sky over a grey-brown ground with a sun of 0.55° angular radius at
// azimuth 120°, elevation 40°, about 10⁵ times brighter than the sky (a tiny very bright cap).
// Studio: a dim grey room with three soft rectangular lights (key, fill, rim).
[[nodiscard]] Image generate_sky(int width);
[[nodiscard]] Image generate_studio(int width);
// "sky" or "studio"; vkbtf::Error for another name (`width` ≥ 8 and even).
[[nodiscard]] Image generate_environment(const std::string& kind, int width);
// "sky" or "studio": generate_environment(spec, width); anything else: the map file at `spec`
// (load_environment, its errors). What the viewer's and the host sample's --env take.
[[nodiscard]] Image environment_by_name_or_file(const std::string& spec, int width);

}  // namespace vkbtf::render
