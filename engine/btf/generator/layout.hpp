// How a generated BTF is laid out for the precomputation: the surface lattice (heights and
// attributes at texel centres around the image), the receiver and direct grids, the margins rays
// can reach, the lighting model's constants, and the push constants of each pass. Shared by the
// CPU reference and the GPU backend.
#pragma once
#include <vector>

#include <glm/vec4.hpp>

#include "btf/directions.hpp"
#include "btf/generator/generator.hpp"
#include "btf/generator/materials.hpp"
#include "generator_interface.h"

namespace vkbtf::generator {

using gpu_interface::GenHit;
using gpu_interface::GenPush;

// Geometry treats directions beyond this polar angle as at it (rays nearer the horizon would need
// unbounded margins); the shading uses the same clamped direction.
inline constexpr double kMaxGeometryThetaDeg = 88.0;
inline constexpr float kMarchStep = 0.35f;      // horizontal step of the view march, texels
inline constexpr float kShadowStep = 0.35f;     // horizontal step of the shadow march, texels
inline constexpr float kShadowSoftness = 0.3f;  // clearance (texels of height) from dark to lit
inline constexpr float kTopMargin = 0.01f;      // marches start this far above the highest point

// The measured lighting model (GeneratorLighting::Measured); the direct model uses none of these.
inline constexpr double kLampRadiusDeg = 1.5;       // angular radius of the lamp disc
inline constexpr float kLampStartOffset = 0.1f;     // lamp rays start this far above the surface
inline constexpr int kBounceRays = 32;              // fixed cosine-distributed rays per point
inline constexpr float kBounceRayOffset = 0.1f;     // bounce rays start this far above the surface
inline constexpr double kBounceReachHeights = 3.0;  // bounce rays end this many max heights away
// Irradiance of the uniform surround on an unoccluded flat point, per unit normal-incidence
// irradiance from the lamp (what the dome's walls and the far field give a measured sample).
inline constexpr float kSurroundIrradiance = 0.05f;

// The unit direction the generator works with (θ clamped, single precision), w = 0.
[[nodiscard]] glm::vec4 generator_direction(const Direction& d);
// A light's direction with w = the rise per horizontal texel of the lowest rim of a lamp disc of
// angular radius `lamp_radius_deg` (the rim's θ clamped to the geometry's limit).
[[nodiscard]] glm::vec4 lamp_direction(const Direction& d, double lamp_radius_deg);
// Horizontal reach of a ray from max_height down to 0 at polar angle θ, in whole texels plus a rim.
[[nodiscard]] int reach_margin(double max_height, double theta_deg);

// Sampled surface: heights and three attribute vec4 per lattice point (albedo+ks, normal,
// tangent+roughness), row-major; the layout the shaders read.
struct SurfaceLattice {
  glm::ivec4 frame{0};  // origin column, origin row, width, height
  std::vector<float> heights;
  std::vector<glm::vec4> attributes;
};
// Samples `field` at the texel centres of `frame` with `threads` threads.
[[nodiscard]] SurfaceLattice sample_lattice(const MaterialField& field, glm::ivec4 frame, int threads);

class GeneratorLayout {
 public:
  GeneratorLayout(int size, double max_height, double max_view_theta_deg, double max_light_theta_deg,
                  GeneratorLighting lighting);
  [[nodiscard]] glm::ivec4 lattice_frame() const { return base_.lattice; }
  [[nodiscard]] glm::ivec4 grid_frame() const { return base_.grid; }
  [[nodiscard]] glm::ivec4 receiver_frame() const { return base_.receivers; }
  [[nodiscard]] int size() const { return base_.image.x; }
  [[nodiscard]] bool indirect() const { return base_.bounce.y > 0.0f; }
  [[nodiscard]] int bounce_rays() const { return base_.lights.z; }
  [[nodiscard]] std::size_t grid_points() const {
    return static_cast<std::size_t>(base_.grid.z) * static_cast<std::size_t>(base_.grid.w);
  }
  [[nodiscard]] std::size_t receiver_points() const {
    return static_cast<std::size_t>(base_.receivers.z) * static_cast<std::size_t>(base_.receivers.w);
  }
  // Bytes of the per-light maps kept for the whole BTF (direct store, and indirect with a bounce).
  [[nodiscard]] double bytes_per_light() const;
  [[nodiscard]] GenPush base() const { return base_; }
  [[nodiscard]] GenPush for_view(const Direction& view) const;            // hit and shade passes
  [[nodiscard]] GenPush for_light(const Direction& light) const;          // direct and indirect passes
  [[nodiscard]] glm::vec4 light_direction(const Direction& light) const;  // as for_light's dir

 private:
  double lamp_radius_deg_ = 0;
  GenPush base_{};
};

// The CPU reference of the passes (the same code as the shaders, generator_kernels.h).
[[nodiscard]] std::vector<GenHit> cpu_hit_map(const SurfaceLattice& lattice, const GenPush& view_push, int threads);
// Over the direct grid: vec4(albedo · max(0, n·l) · visibility, visibility) of one light.
[[nodiscard]] std::vector<glm::vec4> cpu_direct_map(const SurfaceLattice& lattice, const GenPush& light_push,
                                                    int threads);
// Light-independent: the bounce rays of every receiver point, [point][ray] (empty without a bounce).
// Both backends use this table: whether a ray hits or escapes is a discontinuous decision that
// must not differ between devices.
[[nodiscard]] std::vector<glm::vec4> cpu_bounce_table(const SurfaceLattice& lattice, const GenPush& push, int threads);
// Over the receiver grid: vec4(indirect irradiance RGB, escaped fraction) of one light.
[[nodiscard]] std::vector<glm::vec4> cpu_indirect_map(const std::vector<glm::vec4>& bounce_table,
                                                      const std::vector<glm::vec4>& direct, const GenPush& light_push,
                                                      int threads);
// One image: the hits of a view shaded under one light with its direct store and (when the
// layout has a bounce) its indirect store.
void cpu_shade(const std::vector<GenHit>& hits, const std::vector<glm::vec4>& direct,
               const std::vector<glm::vec4>& indirect, const GenPush& view_push, glm::vec4 light, float* rgb_out);

}  // namespace vkbtf::generator
