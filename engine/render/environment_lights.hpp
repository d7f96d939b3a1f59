// The environment's fast path (docs/environment.md): the map cut into regions of equal power
// (median cut over the equirectangular grid, the brightest region split first, so a sun ends in
// regions of its own a few texels wide), each region one directional light carrying the region's
// exact vector irradiance. Such a light set is lit by the renderer's own shading code, in the same
// pass as the draw's punctual lights (DrawEnvironment below, DrawParams::environment); under the
// cosine light blend a Lambertian surface facing the whole of a region gets exactly the region's
// irradiance.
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

// An environment's light set as a draw takes it (DrawParams::environment, renderer.hpp): turned
// about up by `rotate_deg` and scaled by `intensity` when the draw is recorded, on top of the
// options it was cut with, so a host turns or dims an environment every frame without cutting
// the map again (the cut does not depend on the rotation: rotating the map rotates its lights).
struct DrawEnvironment {
  std::vector<EnvironmentLight> lights;  // environment_lights(map, options)
  double rotate_deg = 0.0;
  double intensity = 1.0;
};

// `d` turned about up (+Y) so that its azimuth (from +X towards −Z) grows by `deg`.
[[nodiscard]] glm::dvec3 rotate_about_up(glm::dvec3 d, double deg);

// The map (validated, environment.hpp) as at most options.count lights. The upper and lower
// halves are always cut apart first (rows above and below the horizon).
[[nodiscard]] std::vector<EnvironmentLight> environment_lights(const Image& map,
                                                               const EnvironmentLightOptions& options);

}  // namespace vkbtf::render
