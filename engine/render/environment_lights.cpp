// Median cut of an environment map into directional lights (environment_lights.hpp).
#include "render/environment_lights.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/environment.hpp"

namespace vkbtf::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Region {
  int r0, r1, c0, c1;  // rows [r0, r1), columns [c0, c1)
  double power = 0;    // Σ solid angle × mean radiance of the channels
};

class Cutter {
 public:
  explicit Cutter(const Image& map) : map_(map), w_(map.width), h_(map.height), power_(map.texels()) {
    for (int r = 0; r < h_; ++r) {
      const double omega = texel_solid_angle(r, w_, h_);
      for (int c = 0; c < w_; ++c) {
        const float* v = map.at(c, r);
        power_[std::size_t(r) * w_ + c] = omega * (double(v[0]) + v[1] + v[2]) / 3.0;
      }
    }
  }

  [[nodiscard]] Region region(int r0, int r1, int c0, int c1) const {
    Region g{r0, r1, c0, c1, 0.0};
    for (int r = r0; r < r1; ++r)
      for (int c = c0; c < c1; ++c) g.power += power_[std::size_t(r) * w_ + c];
    return g;
  }

  // Angular extents (radians) of a region along the rows (polar) and the columns (at its middle).
  [[nodiscard]] double polar_extent(const Region& g) const { return (g.r1 - g.r0) * kPi / h_; }
  [[nodiscard]] double azimuth_extent(const Region& g) const {
    return (g.c1 - g.c0) * 2 * kPi / w_ * std::sin(kPi * (g.r0 + g.r1) / (2.0 * h_));
  }
  // Which region to cut next: the largest power × angular size (a region far smaller than the
  // BTF's light spacing, such as a sun, gains little from more lights).
  [[nodiscard]] double priority(const Region& g) const {
    if ((g.r1 - g.r0) * (g.c1 - g.c0) <= 1) return 0.0;
    return g.power * std::max(polar_extent(g), azimuth_extent(g));
  }

  // Cuts along the longer angular extent where the cumulative power is nearest half.
  [[nodiscard]] std::pair<Region, Region> split(const Region& g) const {
    const bool rows = (g.c1 - g.c0 == 1) || (g.r1 - g.r0 > 1 && polar_extent(g) >= azimuth_extent(g));
    const int lo = rows ? g.r0 : g.c0, hi = rows ? g.r1 : g.c1;
    std::vector<double> sums(std::size_t(hi - lo), 0.0);
    for (int r = g.r0; r < g.r1; ++r)
      for (int c = g.c0; c < g.c1; ++c) sums[std::size_t((rows ? r : c) - lo)] += power_[std::size_t(r) * w_ + c];
    int best = lo + (hi - lo) / 2;
    double cumulative = 0, best_gap = 2 * g.power + 1;
    for (int k = lo + 1; k < hi; ++k) {
      cumulative += sums[std::size_t(k - 1 - lo)];
      const double gap = std::abs(cumulative - g.power / 2);
      if (gap < best_gap) best_gap = gap, best = k;
    }
    if (rows) return {region(g.r0, best, g.c0, g.c1), region(best, g.r1, g.c0, g.c1)};
    return {region(g.r0, g.r1, g.c0, best), region(g.r0, g.r1, best, g.c1)};
  }

  // The region's light: direction of its vector irradiance (of the channels' mean), each
  // channel's power scaled by |vector| / power (exact for a region of one colour).
  [[nodiscard]] EnvironmentLight light(const Region& g) const {
    glm::dvec3 vector(0.0), power(0.0);
    for (int r = g.r0; r < g.r1; ++r) {
      const double omega = texel_solid_angle(r, w_, h_);
      for (int c = g.c0; c < g.c1; ++c) {
        const float* v = map_.at(c, r);
        const glm::dvec3 radiance(v[0], v[1], v[2]);
        vector += (radiance.x + radiance.y + radiance.z) / 3.0 * texel_vector_integral(r, c, w_, h_);
        power += omega * radiance;
      }
    }
    const double length = glm::length(vector);
    EnvironmentLight l;
    if (length > 0) {
      l.direction = vector / length;
      l.intensity = power * (length / g.power);
    }
    return l;
  }

 private:
  const Image& map_;
  int w_, h_;
  std::vector<double> power_;
};

}  // namespace

glm::dvec3 rotate_about_up(glm::dvec3 d, double deg) {
  const double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * d.x + s * d.z, d.y, c * d.z - s * d.x};  // azimuth + deg
}

std::vector<EnvironmentLight> environment_lights(const Image& map, const EnvironmentLightOptions& options) {
  const Cutter cutter(map);
  const int h = map.height, w = map.width;
  std::vector<Region> regions;
  if (h / 2 > 0) regions.push_back(cutter.region(0, h / 2, 0, w));
  if (!options.upper_only) regions.push_back(cutter.region(h / 2, h, 0, w));
  // Regions of zero power give no light, so they do not count towards options.count.
  const auto lit = [&] {
    return std::count_if(regions.begin(), regions.end(), [](const Region& g) { return g.power > 0; });
  };
  while (lit() < std::max(options.count, 1)) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < regions.size(); ++i)
      if (cutter.priority(regions[i]) > cutter.priority(regions[best])) best = i;
    if (cutter.priority(regions[best]) <= 0) break;
    auto [a, b] = cutter.split(regions[best]);
    regions[best] = a;
    regions.push_back(b);
  }
  std::vector<EnvironmentLight> lights;
  for (const Region& g : regions) {
    if (g.power <= 0) continue;
    EnvironmentLight l = cutter.light(g);
    if (l.intensity == glm::dvec3(0.0)) continue;
    l.direction = rotate_about_up(l.direction, options.rotate_deg);
    l.intensity *= options.intensity;
    lights.push_back(l);
  }
  return lights;
}

}  // namespace vkbtf::render
