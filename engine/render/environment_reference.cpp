// The brute-force quadrature of an environment over a material's sampled lights
// (environment_reference.hpp).
#include "render/environment_reference.hpp"

#include <cmath>

#include "core/error.hpp"
#include "render/environment.hpp"
#include "render/material_gpu.hpp"

namespace vkbtf::render {

std::vector<glm::dvec3> environment_light_weights(const Image& map, const DirectionSet& lights,
                                                  const DirectionLookup& lookup, LightBlend blend, double intensity,
                                                  double rotate_deg) {
  std::vector<double> cosine(lights.size());
  for (std::size_t j = 0; j < lights.size(); ++j) {
    cosine[j] = local_direction(lights[j]).z;
    VKBTF_CHECK(cosine[j] >= kMinLightBlendCosine,
                "environment reference: sampled light " << j << " lies beyond 88 degrees");
  }
  std::vector<glm::dvec3> weights(lights.size(), glm::dvec3(0.0));
  for (int r = 0; r < map.height; ++r) {
    const double omega = texel_solid_angle(r, map.width, map.height) * intensity;
    for (int c = 0; c < map.width; ++c) {
      const glm::dvec3 d = environment_to_tangent(texel_centre_direction(r, c, map.width, map.height, rotate_deg));
      if (d.z <= 0) continue;
      const float* v = map.at(c, r);
      const glm::dvec3 radiance = omega * glm::dvec3(v[0], v[1], v[2]);
      if (radiance == glm::dvec3(0.0)) continue;
      const DirectionWeights<double> located = lookup.locate(d);
      for (int i = 0; i < 3; ++i) {
        const auto j = static_cast<std::size_t>(located.vertex[std::size_t(i)]);
        const double w = located.weight[std::size_t(i)];
        if (w == 0) continue;
        weights[j] += radiance * (w * (blend == LightBlend::Cosine ? d.z / cosine[j] : 1.0));
      }
    }
  }
  return weights;
}

}  // namespace vkbtf::render
