// The vase profile: a dense polyline in (radius, height) — base disc, outside r(h), a half-round
// lip, inside r(h) − wall, inner floor — resampled at equal arc length, normals from its tangent,
// swept around +Y.
#include "io/mesh_vase.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/error.hpp"

namespace vkbtf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHeight = 0.30, kWall = 0.006, kFloor = 0.012, kBelly = 0.11;

double outer_radius(double h) {
  auto bump = [](double x, double c, double w) { return std::exp(-((x - c) / w) * ((x - c) / w)); };
  return 0.045 + 0.065 * bump(h, 0.10, 0.075) + 0.018 * bump(h, kHeight, 0.03) + 0.012 * bump(h, 0.0, 0.03);
}

std::vector<glm::dvec2> profile() {  // (radius, height), from the base centre round to the inner floor centre
  std::vector<glm::dvec2> p;
  const int n = 2000;
  for (int i = 0; i < n; ++i) p.push_back({outer_radius(0) * i / n, 0.0});
  for (int i = 0; i < n; ++i) p.push_back({outer_radius(kHeight * i / n), kHeight * i / n});
  const glm::dvec2 centre(outer_radius(kHeight) - kWall / 2, kHeight);
  for (int i = 0; i < n / 4; ++i) {
    const double a = kPi * i / (n / 4);
    p.push_back(centre + glm::dvec2(std::cos(a), std::sin(a)) * (kWall / 2));
  }
  for (int i = 0; i < n; ++i) {
    const double h = kHeight - (kHeight - kFloor) * i / n;
    p.push_back({outer_radius(h) - kWall, h});
  }
  for (int i = 0; i <= n; ++i) p.push_back({(outer_radius(kFloor) - kWall) * (n - i) / n, kFloor});
  return p;
}

}  // namespace

Mesh make_vase_mesh(int around, int along) {
  VKBTF_CHECK(around >= 3 && along >= 8, "vase: needs at least 3 segments around and 8 along");
  const std::vector<glm::dvec2> dense = profile();
  std::vector<double> length(dense.size(), 0.0);
  for (std::size_t i = 1; i < dense.size(); ++i) length[i] = length[i - 1] + glm::length(dense[i] - dense[i - 1]);
  const double total = length.back();
  std::vector<glm::dvec2> ring(static_cast<std::size_t>(along) + 1);
  std::size_t k = 0;
  for (int j = 0; j <= along; ++j) {
    const double s = total * j / along;
    while (k + 2 < dense.size() && length[k + 1] < s) ++k;
    const double f = std::clamp((s - length[k]) / std::max(length[k + 1] - length[k], 1e-12), 0.0, 1.0);
    ring[static_cast<std::size_t>(j)] = dense[k] * (1 - f) + dense[k + 1] * f;
  }
  Mesh m;
  m.name = "vase";
  for (int j = 0; j <= along; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const glm::dvec2 t = ring[std::min(jj + 1, ring.size() - 1)] - ring[jj > 0 ? jj - 1 : 0];
    const glm::dvec2 n2 = glm::normalize(glm::dvec2(t.y, -t.x));  // the profile's outward normal
    for (int i = 0; i <= around; ++i) {
      const double a = 2 * kPi * i / around;
      const glm::dvec3 dir(std::cos(a), 0, -std::sin(a));
      m.positions.push_back(glm::vec3(dir * ring[jj].x + glm::dvec3(0, ring[jj].y, 0)));
      m.normals.push_back(glm::vec3(glm::normalize(dir * n2.x + glm::dvec3(0, n2.y, 0))));
      m.uvs.push_back(
          {static_cast<float>(a * kBelly), static_cast<float>(total * (1.0 - static_cast<double>(j) / along))});
    }
  }
  auto id = [&](int i, int j) { return static_cast<uint32_t>(j * (around + 1) + i); };
  auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    const glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    if (glm::length(n) <= 1e-14f) return;  // collapsed on the axis
    m.indices.insert(m.indices.end(), {a, b, c});
  };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      add(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      add(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  generate_tangents(m);
  validate_mesh(m, "vase");
  return m;
}

}  // namespace vkbtf
