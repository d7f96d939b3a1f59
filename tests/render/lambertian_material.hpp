// A Lambertian BTF built in the tests: every image of (view v, light l) is albedo · cos θ_l / π,
// so every light blend, environment and shape has an exact answer.
#pragma once
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

#include "btf/directions.hpp"
#include "render/material_gpu.hpp"

namespace vkbtf::test {

inline constexpr int kLambertianTexels = 8;
inline const glm::dvec3 kAlbedo{0.7, 0.55, 0.4};
inline constexpr double kLambertianPi = 3.14159265358979323846;

// Every image of view v, light l is albedo · cos θ_l / π: mean + β_l · E with E = albedo and
// β_l = (cos θ_l − mean cos) / π (rank 1, so C = 1 reconstructs it exactly).
inline render::MaterialSource lambertian_source(const DirectionSet& dirs) {
  render::MaterialSource src;
  src.kind = render::MaterialKind::Compressed;
  src.name = "Lambertian BTF";
  src.width = src.height = kLambertianTexels;
  src.views = dirs;
  src.lights = dirs;
  src.components = 1;
  double mean_cos = 0;
  for (const Direction& l : dirs) mean_cos += std::cos(l.theta_deg * kLambertianPi / 180.0);
  mean_cos /= static_cast<double>(dirs.size());
  for (std::size_t v = 0; v < dirs.size(); ++v)
    for (const Direction& l : dirs)
      src.weights.push_back(
          static_cast<float>((std::cos(l.theta_deg * kLambertianPi / 180.0) - mean_cos) / kLambertianPi));
  src.read_view = [mean_cos](std::size_t, std::vector<float>& mean, std::vector<float>& eigen) {
    mean.resize(kLambertianTexels * kLambertianTexels * 3);
    eigen.resize(mean.size());
    for (std::size_t i = 0; i < mean.size(); ++i) {
      mean[i] = static_cast<float>(kAlbedo[i % 3] * mean_cos / kLambertianPi);
      eigen[i] = static_cast<float>(kAlbedo[i % 3]);
    }
  };
  return src;
}

}  // namespace vkbtf::test
