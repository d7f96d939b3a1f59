// The generator's layout (margins, frames, push constants), the lattice sampling and the CPU
// reference passes, which run the shared kernels of generator_kernels.h.
#include "btf/generator/layout.hpp"
#include "core/parallel_for.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace vkbtf::generator {

namespace {
using namespace glm;

// generator_kernels.h compiled as C++: its functions become members; the fetches read host arrays.
struct CpuKernels {
  GenPush p{};
  const float* heights = nullptr;
  const vec4* attributes = nullptr;
  const vec4* direct = nullptr;
  const vec4* bounce_rays = nullptr;
  const vec4* indirect = nullptr;
  float gen_fetch_height(int i) { return heights[i]; }
  vec4 gen_fetch_attr(int i) { return attributes[i]; }
  vec4 gen_fetch_direct(int i) { return direct[i]; }
  vec4 gen_fetch_bounce(int i) { return bounce_rays[i]; }
  vec4 gen_fetch_indirect(int i) { return indirect[i]; }
#include "generator_kernels.h"
};

CpuKernels kernels_for(const SurfaceLattice& lattice, const GenPush& push) {
  CpuKernels k;
  k.p = push;
  k.heights = lattice.heights.data();
  k.attributes = lattice.attributes.data();
  return k;
}

double clamped_theta(double theta_deg) { return std::clamp(theta_deg, 0.0, kMaxGeometryThetaDeg); }
}  // namespace

glm::vec4 generator_direction(const Direction& d) {
  const glm::dvec3 v = Direction{clamped_theta(d.theta_deg), d.phi_deg}.vec();
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 0.0f};
}

glm::vec4 lamp_direction(const Direction& d, double lamp_radius_deg) {
  glm::vec4 v = generator_direction(d);
  const double rim = std::min(clamped_theta(d.theta_deg) + lamp_radius_deg, kMaxGeometryThetaDeg);
  v.w = static_cast<float>(1.0 / std::tan(std::max(rim, 1e-3) * 3.14159265358979323846 / 180.0));
  return v;
}

int reach_margin(double max_height, double theta_deg) {
  const double t = clamped_theta(theta_deg) * 3.14159265358979323846 / 180.0;
  return static_cast<int>(std::ceil(max_height * std::tan(t))) + 2;
}

SurfaceLattice sample_lattice(const MaterialField& field, glm::ivec4 frame, int threads) {
  SurfaceLattice lattice;
  lattice.frame = frame;
  const std::size_t count = static_cast<std::size_t>(frame.z) * static_cast<std::size_t>(frame.w);
  lattice.heights.resize(count);
  lattice.attributes.resize(count * 3);
  parallel_for(frame.w, threads, [&](int row_index) {
    for (int col_index = 0; col_index < frame.z; ++col_index) {
      const double x = frame.x + col_index + 0.5, y = -(frame.y + row_index + 0.5);
      const SurfaceSample s = field.sample(x, y);
      // Slopes by central differences of the analytic field, one texel apart.
      const double gx = field.height(x + 0.5, y) - field.height(x - 0.5, y);
      const double gy = field.height(x, y + 0.5) - field.height(x, y - 0.5);
      const glm::dvec3 n = glm::normalize(glm::dvec3(-gx, -gy, 1.0));
      const std::size_t i = static_cast<std::size_t>(row_index) * frame.z + col_index;
      lattice.heights[i] = static_cast<float>(s.height);
      lattice.attributes[3 * i + 0] = glm::vec4(glm::vec3(s.albedo), static_cast<float>(s.specular));
      lattice.attributes[3 * i + 1] = glm::vec4(glm::vec3(n), 0.0f);
      lattice.attributes[3 * i + 2] = glm::vec4(static_cast<float>(s.tangent.x), static_cast<float>(s.tangent.y),
                                                static_cast<float>(s.alpha_x), static_cast<float>(s.alpha_y));
    }
  });
  return lattice;
}

GeneratorLayout::GeneratorLayout(int size, double max_height, double max_view_theta_deg, double max_light_theta_deg,
                                 GeneratorLighting lighting) {
  const bool measured = lighting == GeneratorLighting::Measured;
  lamp_radius_deg_ = measured ? kLampRadiusDeg : 0.0;
  const double reach = measured ? kBounceReachHeights * max_height : 0.0;
  const int mv = reach_margin(max_height, max_view_theta_deg);
  const int mb = measured ? static_cast<int>(std::ceil(reach)) + 2 : 0;
  const int ml = reach_margin(max_height, std::min(max_light_theta_deg + lamp_radius_deg_, kMaxGeometryThetaDeg));
  base_.image = glm::ivec4(size, size, 0, 0);
  base_.receivers = glm::ivec4(-mv, -mv, size + 2 * mv, size + 2 * mv);
  const int g = mv + mb, l = mv + mb + ml;
  base_.grid = glm::ivec4(-g, -g, size + 2 * g, size + 2 * g);
  base_.lattice = glm::ivec4(-l, -l, size + 2 * l, size + 2 * l);
  base_.lights = glm::ivec4(0, 0, measured ? kBounceRays : 0, 0);
  const float tan_lamp = static_cast<float>(std::tan(lamp_radius_deg_ * 3.14159265358979323846 / 180.0));
  base_.params = glm::vec4(static_cast<float>(max_height) + kTopMargin, measured ? kLampStartOffset : kShadowSoftness,
                           kShadowStep, tan_lamp);
  base_.bounce =
      measured ? glm::vec4(kSurroundIrradiance, 1.0f, static_cast<float>(reach), kBounceRayOffset) : glm::vec4(0.0f);
}

double GeneratorLayout::bytes_per_light() const {
  return double(grid_points() + (indirect() ? receiver_points() : 0)) * sizeof(glm::vec4);
}

GenPush GeneratorLayout::for_view(const Direction& view) const {
  GenPush push = base_;
  push.dir = generator_direction(view);
  const double tan_theta = std::hypot(double(push.dir.x), double(push.dir.y)) / double(push.dir.z);
  push.image.z = std::max(2, static_cast<int>(std::ceil(double(push.params.x) * tan_theta / kMarchStep)));
  return push;
}

glm::vec4 GeneratorLayout::light_direction(const Direction& light) const {
  return lamp_radius_deg_ > 0 ? lamp_direction(light, lamp_radius_deg_) : generator_direction(light);
}

GenPush GeneratorLayout::for_light(const Direction& light) const {
  GenPush push = base_;
  push.dir = light_direction(light);
  return push;
}

std::vector<GenHit> cpu_hit_map(const SurfaceLattice& lattice, const GenPush& view_push, int threads) {
  const int w = view_push.image.x, h = view_push.image.y;
  std::vector<GenHit> hits(static_cast<std::size_t>(w) * h);
  parallel_for(h, threads, [&](int row) {
    CpuKernels k = kernels_for(lattice, view_push);
    for (int col = 0; col < w; ++col) hits[static_cast<std::size_t>(row) * w + col] = k.gen_hit(ivec2(col, row));
  });
  return hits;
}

std::vector<glm::vec4> cpu_direct_map(const SurfaceLattice& lattice, const GenPush& light_push, int threads) {
  const glm::ivec4 grid = light_push.grid;
  std::vector<glm::vec4> direct(static_cast<std::size_t>(grid.z) * grid.w);
  parallel_for(grid.w, threads, [&](int row) {
    CpuKernels k = kernels_for(lattice, light_push);
    for (int col = 0; col < grid.z; ++col)
      direct[static_cast<std::size_t>(row) * grid.z + col] = k.gen_direct_point(ivec2(col, row));
  });
  return direct;
}

std::vector<glm::vec4> cpu_bounce_table(const SurfaceLattice& lattice, const GenPush& push, int threads) {
  const glm::ivec4 rf = push.receivers;
  const int rays = push.lights.z;
  std::vector<glm::vec4> table(static_cast<std::size_t>(rf.z) * rf.w * rays);
  if (rays == 0) return table;
  parallel_for(rf.w, threads, [&](int row) {
    CpuKernels k = kernels_for(lattice, push);
    for (int col = 0; col < rf.z; ++col)
      for (int ray = 0; ray < rays; ++ray)
        table[(static_cast<std::size_t>(row) * rf.z + col) * rays + ray] = k.gen_bounce_ray(ivec2(col, row), ray);
  });
  return table;
}

std::vector<glm::vec4> cpu_indirect_map(const std::vector<glm::vec4>& bounce_table,
                                        const std::vector<glm::vec4>& direct, const GenPush& light_push, int threads) {
  const glm::ivec4 rf = light_push.receivers;
  std::vector<glm::vec4> indirect(static_cast<std::size_t>(rf.z) * rf.w);
  parallel_for(rf.w, threads, [&](int row) {
    CpuKernels k;
    k.p = light_push;
    k.direct = direct.data();
    k.bounce_rays = bounce_table.data();
    for (int col = 0; col < rf.z; ++col)
      indirect[static_cast<std::size_t>(row) * rf.z + col] = k.gen_indirect_point(ivec2(col, row), 0);
  });
  return indirect;
}

void cpu_shade(const std::vector<GenHit>& hits, const std::vector<glm::vec4>& direct,
               const std::vector<glm::vec4>& indirect, const GenPush& view_push, glm::vec4 light, float* rgb_out) {
  CpuKernels k;
  k.p = view_push;
  k.direct = direct.data();
  k.indirect = indirect.data();
  const bool bounce = view_push.bounce.y > 0.0f;
  const vec3 v(view_push.dir), l(light);
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const GenHit& hit = hits[i];
    const vec2 q(hit.normal_u.w, hit.tangent_r.w);
    const float s = k.gen_shadow_at(q, 0);
    vec3 c = k.gen_shade(hit, v, l, s);
    if (bounce) c += k.gen_shade_indirect(hit, vec3(k.gen_indirect_at(q, 0)));
    rgb_out[3 * i + 0] = c.x;
    rgb_out[3 * i + 1] = c.y;
    rgb_out[3 * i + 2] = c.z;
  }
}

}  // namespace vkbtf::generator
