// Built-in procedural meshes: each is a parametric surface P(s, t) over [0, 1]² sampled on a grid,
// with uv = (s · u_extent, t · v_extent); the parameterisations are chosen so that dP/du and
// dP/dv with the outward normal give handedness w = +1 (no mirrored UVs).
#include "io/mesh_builtin.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/geometric.hpp>

#include "core/error.hpp"

namespace vkbtf {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Surface = std::function<glm::dvec3(double s, double t)>;

// Samples P and N on a (nu + 1) × (nv + 1) grid (the seam column and the pole rows are their own
// vertices), two counter-clockwise triangles per cell, dropping cells' triangles of zero area.
// Tangents are the analytic dP/du (central differences of P, taken just off a pole at the poles), so the frame
// is continuous across the u seam, with w from the side dP/dv lies on.
Mesh grid_mesh(const std::string& name, int nu, int nv, float u_extent, float v_extent, const Surface& position,
               const Surface& normal) {
  Mesh m;
  m.name = name;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double s = static_cast<double>(i) / nu, t = static_cast<double>(j) / nv;
      m.positions.push_back(glm::vec3(position(s, t)));
      m.normals.push_back(glm::vec3(glm::normalize(normal(s, t))));
      m.uvs.push_back({static_cast<float>(s * u_extent), static_cast<float>(t * v_extent)});
      const double h = 1e-5;
      const glm::dvec3 n = glm::normalize(glm::dvec3(m.normals.back()));
      double tc = t;
      glm::dvec3 pu = position(s + h, tc) - position(s - h, tc);
      if (glm::length(pu) < 1e-9) {  // a pole: take the frame just off it
        tc = std::clamp(t, 1e-3, 1 - 1e-3);
        pu = position(s + h, tc) - position(s - h, tc);
      }
      const glm::dvec3 pv = position(s, tc + h) - position(s, tc - h);
      pu = glm::normalize(pu - n * glm::dot(n, pu));
      const double w = glm::dot(glm::cross(n, pu), -pv) >= 0 ? 1.0 : -1.0;
      m.tangents.push_back(glm::vec4(glm::vec3(pu), static_cast<float>(w)));
    }
  auto id = [&](int i, int j) { return static_cast<uint32_t>(j * (nu + 1) + i); };
  auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    const glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    if (glm::length(n) <= 1e-12f) return;  // collapsed at a pole
    m.indices.insert(m.indices.end(), {a, b, c});
  };
  // cross(dP/du, dP/dv) points against the outward normal (w = +1), so (00, 01, 11) is CCW.
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      add(id(i, j), id(i, j + 1), id(i + 1, j + 1));
      add(id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  return m;
}

glm::dvec3 sphere_dir(double s, double t) {  // θ = π t from +Y, φ = 2π s
  const double th = kPi * t, ph = 2 * kPi * s;
  return {std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph)};
}

// Normal of a parametric surface by central differences: cross(dP/dv, dP/du), normalised (away
// from the poles, where dP/du vanishes, t is nudged inside).
glm::dvec3 numeric_normal(const Surface& p, double s, double t) {
  const double h = 1e-5;
  t = std::clamp(t, 1e-3, 1 - 1e-3);
  const glm::dvec3 pu = p(s + h, t) - p(s - h, t), pv = p(s, t + h) - p(s, t - h);
  return glm::normalize(glm::cross(pv, pu));
}

Mesh plane(int n) {
  return grid_mesh(
      "builtin:plane", n, n, 1, 1, [](double s, double t) { return glm::dvec3(2 * s - 1, 0, 2 * t - 1); },
      [](double, double) { return glm::dvec3(0, 1, 0); });
}

Mesh sphere(int n) { return grid_mesh("builtin:sphere", n, std::max(2, n / 2), 2, 1, sphere_dir, sphere_dir); }

Mesh torus(int n) {
  constexpr double R = 1.0, r = 1.0 / 3.0;
  auto normal = [](double s, double t) {
    const double a = 2 * kPi * s, b = -2 * kPi * t;
    return glm::dvec3(std::cos(b) * std::cos(a), std::sin(b), -std::cos(b) * std::sin(a));
  };
  auto position = [normal](double s, double t) {
    const double a = 2 * kPi * s;
    return glm::dvec3(R * std::cos(a), 0, -R * std::sin(a)) + r * normal(s, t);
  };
  return grid_mesh("builtin:torus", n, std::max(3, n * 3 / 8), 3, 1, position, normal);
}

// A (2, 3) torus knot (trefoil) tube; the frame around the curve is the normal of the torus the
// knot lies on (exactly perpendicular to the curve, periodic, so the tube closes without a twist).
Mesh knot(int n) {
  constexpr double R = 1.0, r = 0.4, tube = 0.15;
  constexpr int p = 2, q = 3;
  auto torus_normal = [](double a) {
    return glm::dvec3(std::cos(q * a) * std::cos(p * a), std::sin(q * a), -std::cos(q * a) * std::sin(p * a));
  };
  auto curve = [torus_normal](double a) {
    return glm::dvec3(R * std::cos(p * a), 0, -R * std::sin(p * a)) + r * torus_normal(a);
  };
  auto normal = [=](double s, double t) {
    const double a = 2 * kPi * s, g = 2 * kPi * t, h = 1e-6;
    const glm::dvec3 tc = glm::normalize(curve(a + h) - curve(a - h));
    const glm::dvec3 n1 = torus_normal(a), b1 = glm::cross(tc, n1);
    return std::cos(g) * n1 + std::sin(g) * b1;
  };
  auto position = [=](double s, double t) { return curve(2 * kPi * s) + tube * normal(s, t); };
  return grid_mesh("builtin:knot", n, std::max(3, n / 16), 16, 1, position, normal);
}

// A bunny-like closed organic shape: a sphere displaced radially by an egg-shaped body plus smooth
// Gaussian blobs (head, two flat ears, cheeks, tail). A blob is centred on a direction c with an
// elliptical footprint: widths wa along its axis a and wb along cross(c, a), in radians.
Mesh bunny(int n) {
  struct Blob {
    glm::dvec3 centre, axis;
    double amplitude, wa, wb;
  };
  auto blob = [](glm::dvec3 c, glm::dvec3 hint, double amp, double wa, double wb) {
    c = glm::normalize(c);
    const glm::dvec3 a = glm::normalize(hint - c * glm::dot(c, hint));
    return Blob{c, a, amp, wa, wb};
  };
  const Blob blobs[] = {
      blob({0.8, 0.5, 0.0}, {0, 1, 0}, 0.45, 0.40, 0.40),     // head
      blob({0.30, 0.9, 0.30}, {1, 0, 0}, 0.85, 0.17, 0.085),  // ears: wide front to back, thin
      blob({0.30, 0.9, -0.30}, {1, 0, 0}, 0.85, 0.17, 0.085),
      blob({0.95, 0.2, 0.28}, {0, 1, 0}, 0.10, 0.25, 0.25),  // cheeks
      blob({0.95, 0.2, -0.28}, {0, 1, 0}, 0.10, 0.25, 0.25),
      blob({-1.0, 0.2, 0.0}, {0, 1, 0}, 0.20, 0.22, 0.22),   // tail
      blob({0.2, -1.0, 0.0}, {1, 0, 0}, -0.12, 0.60, 0.60),  // flattened underside
  };
  auto position = [blobs](double s, double t) {
    const glm::dvec3 w = sphere_dir(s, t);
    // Egg body: radii 1.0 (x), 0.8 (y), 0.72 (z).
    double radius = 1.0 / std::sqrt(w.x * w.x + (w.y * w.y) / 0.64 + (w.z * w.z) / 0.5184);
    for (const auto& b : blobs) {
      // Tangential offsets scaled by the widths, plus a term in 1 − cos that is negligible near
      // the centre and kills the far hemisphere (where the tangential offsets shrink again).
      const double x = glm::dot(w, b.axis) / b.wa, y = glm::dot(w, glm::cross(b.centre, b.axis)) / b.wb;
      const double z = 2 * (1 - glm::dot(w, b.centre)) / std::min(b.wa, b.wb);
      radius += b.amplitude * std::exp(-(x * x + y * y + z * z));
    }
    return radius * w;
  };
  auto normal = [position](double s, double t) { return numeric_normal(position, s, t); };
  return grid_mesh("builtin:bunny", n, std::max(2, n / 2), 2, 1, position, normal);
}

}  // namespace

const std::vector<BuiltinMeshInfo>& builtin_meshes() {
  static const std::vector<BuiltinMeshInfo> infos = {
      {"plane", 16, 1, 4096, 1, 1, "2 × 2 square in the XZ plane facing +Y; DETAIL × DETAIL cells"},
      {"sphere", 64, 3, 4096, 2, 1, "unit UV sphere, poles on ±Y; DETAIL segments × DETAIL/2 rings"},
      {"torus", 200, 3, 4096, 3, 1, "torus R = 1, r = 1/3 around +Y; DETAIL × 3·DETAIL/8 cells (30 000 triangles)"},
      {"knot", 400, 16, 8192, 16, 1, "(2, 3) torus-knot tube; DETAIL × DETAIL/16 cells"},
      {"bunny", 192, 8, 4096, 2, 1, "bunny-like displaced sphere with head, ears and tail; DETAIL × DETAIL/2 cells"},
  };
  return infos;
}

Mesh make_builtin_mesh(const std::string& spec, int detail) {
  std::string name = spec;
  const std::string source = "builtin:" + spec;
  if (const auto colon = spec.find(':'); colon != std::string::npos) {
    name = spec.substr(0, colon);
    const std::string d = spec.substr(colon + 1);
    VKBTF_CHECK(!d.empty() && d.size() <= 6 && d.find_first_not_of("0123456789") == std::string::npos,
                source << ": detail '" << d << "' is not a whole number");
    detail = std::stoi(d);
  }
  const BuiltinMeshInfo* info = nullptr;
  for (const auto& i : builtin_meshes())
    if (i.name == name) info = &i;
  VKBTF_CHECK(info, source << ": unknown built-in mesh (expected plane, sphere, torus, knot or bunny)");
  if (detail == 0) detail = info->default_detail;
  VKBTF_CHECK(detail >= info->min_detail && detail <= info->max_detail, source << ": detail " << detail
                                                                               << " is outside [" << info->min_detail
                                                                               << ", " << info->max_detail << "]");
  if (name == "plane") return plane(detail);
  if (name == "sphere") return sphere(detail);
  if (name == "torus") return torus(detail);
  if (name == "knot") return knot(detail);
  return bunny(detail);
}

}  // namespace vkbtf
