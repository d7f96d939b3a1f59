// Triplanar mapping: the box face table of mesh_triplanar.hpp, node frames (orthonormalised axes
// as a quaternion) and apply_triplanar_mapping for whole meshes.
#include "io/mesh_triplanar.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "io/mesh.hpp"

namespace vkbtf {

int box_face(glm::dvec3 n) {
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  if (!(ax > 0 || ay > 0 || az > 0)) return 2;
  if (ax >= ay && ax >= az) return n.x > 0 ? 0 : 1;
  if (ay >= az) return n.y > 0 ? 2 : 3;
  return n.z > 0 ? 4 : 5;
}

glm::vec2 box_uv(glm::vec3 p, int face) {
  switch (face) {
    case 0: return {-p.z, -p.y};
    case 1: return {p.z, -p.y};
    case 2: return {p.x, p.z};
    case 3: return {p.x, -p.z};
    case 4: return {p.x, -p.y};
    default: return {-p.x, -p.y};
  }
}

namespace {

// A unit vector along v, or `fallback` when v has no usable length.
glm::dvec3 unit_or(glm::dvec3 v, glm::dvec3 fallback) {
  const double len = glm::length(v);
  return len > 1e-300 && std::isfinite(len) ? v / len : fallback;
}

// The unit quaternion (w ≥ 0) of the rotation matrix with columns x, y, z (Shepperd's method: the
// largest of the four squared components is taken from the diagonal, the others from it).
glm::dvec4 quaternion_of(const glm::dvec3& x, const glm::dvec3& y, const glm::dvec3& z) {
  const double trace = x.x + y.y + z.z;
  glm::dvec4 q;
  if (trace >= x.x && trace >= y.y && trace >= z.z) {
    const double w = 0.5 * std::sqrt(std::max(1.0 + trace, 0.0));
    q = {(y.z - z.y) / (4 * w), (z.x - x.z) / (4 * w), (x.y - y.x) / (4 * w), w};
  } else if (x.x >= y.y && x.x >= z.z) {
    const double s = 0.5 * std::sqrt(std::max(1.0 + x.x - y.y - z.z, 0.0));
    q = {s, (x.y + y.x) / (4 * s), (z.x + x.z) / (4 * s), (y.z - z.y) / (4 * s)};
  } else if (y.y >= z.z) {
    const double s = 0.5 * std::sqrt(std::max(1.0 - x.x + y.y - z.z, 0.0));
    q = {(x.y + y.x) / (4 * s), s, (y.z + z.y) / (4 * s), (z.x - x.z) / (4 * s)};
  } else {
    const double s = 0.5 * std::sqrt(std::max(1.0 - x.x - y.y + z.z, 0.0));
    q = {(z.x + x.z) / (4 * s), (y.z + z.y) / (4 * s), s, (x.y - y.x) / (4 * s)};
  }
  q /= glm::length(q);
  return q.w < 0 ? -q : q;
}

}  // namespace

NodeFrame node_frame(const glm::dmat3& linear) {
  NodeFrame f;
  glm::dmat3 l = linear;
  f.mirror_x = glm::determinant(linear) < 0;
  if (f.mirror_x) l[0] = -l[0];
  const glm::dvec3 x = unit_or(l[0], {1, 0, 0});
  const glm::dvec3 y =
      unit_or(l[1] - x * glm::dot(x, l[1]), std::fabs(x.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  const glm::dvec3 y_orth = unit_or(y - x * glm::dot(x, y), glm::dvec3(0, 0, 1));
  f.rotation = glm::vec4(quaternion_of(x, y_orth, glm::cross(x, y_orth)));
  return f;
}

glm::dvec3 rotate_by_quaternion(glm::dvec4 q, glm::dvec3 v) {
  const glm::dvec3 u(q.x, q.y, q.z);
  return v + 2.0 * glm::cross(u, glm::cross(u, v) + q.w * v);
}

void apply_triplanar_mapping(Mesh& m) {
  m.node_positions = m.positions;
  m.node_rotations.assign(m.positions.size(), glm::vec4(0, 0, 0, 1));
  m.uvs.clear();
  m.tangents.clear();
}

}  // namespace vkbtf
