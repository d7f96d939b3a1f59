// The environment's fast path (docs/environment.md): the map cut into regions of equal power
// (median cut over the equirectangular grid, the brightest region split first, so a sun ends in
// regions of its own a few texels wide), each region one directional light carrying the region's
// exact vector irradiance. Such a light set is lit by the renderer's own per-light shading code;
// under the cosine light blend a Lambertian surface facing the whole of a region gets exactly the
// region's irradiance.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "core/image.hpp"

namespace vkbtf::render {

struct EnvironmentLightOptions {
  int count = 32;           // lights (at most; regions of zero power give none)
  double intensity = 1.0;   // --env-intensity: scales the radiance
  double rotate_deg = 0.0;  // --env-rotate: added to every column's azimuth
  bool upper_only = false;  // only the upper half of the map (texture space: nothing below the surface lights it)
};

// One light of the set: world direction towards it (+Y up; the map's frame) and its RGB
// irradiance at normal incidence.
struct EnvironmentLight {
  glm::dvec3 direction{0.0, 1.0, 0.0};
  glm::dvec3 intensity{0.0};
};

// The map (validated, environment.hpp) as at most options.count lights. The upper and lower
// halves are always cut apart first (rows above and below the horizon).
[[nodiscard]] std::vector<EnvironmentLight> environment_lights(const Image& map,
                                                               const EnvironmentLightOptions& options);

}  // namespace vkbtf::render
