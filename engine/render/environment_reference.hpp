// The brute-force reference of environment lighting in a tangent frame (docs/environment.md):
// ∫ BTF(v, ω) L_env(ω) dω as the sum over every texel of the map of its solid angle × its radiance
// × the renderer's own interpolated BTF towards the texel's centre. The interpolation is linear in
// the sampled images, so the sum is a weight per sampled light of the material (RGB): the image
// of view v under the environment is Σ_j weight_j · image(v, light j).
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "btf/directions.hpp"
#include "core/image.hpp"
#include "render/direction_lookup.hpp"
#include "render/renderer.hpp"

namespace vkbtf::render {

// The map's up is the surface normal (texture space); `rotate_deg` and `intensity` as
// --env-rotate and --env-intensity. The weight of texel t towards sampled light j is
// Ω_t · L_t · w_j(ω_t), w_j the located barycentric weight (DirectionLookup::locate, the shader's
// algorithm), times cos θ_t / cos θ_j under the cosine blend; texels at or below the horizon give
// nothing. vkbtf::Error when a sampled light lies beyond 88° (its image cannot be rescaled).
[[nodiscard]] std::vector<glm::dvec3> environment_light_weights(const Image& map, const DirectionSet& lights,
                                                                const DirectionLookup& lookup, LightBlend blend,
                                                                double intensity = 1.0, double rotate_deg = 0.0);

}  // namespace vkbtf::render
