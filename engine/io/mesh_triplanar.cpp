// Box mapping: per-triangle face choice in the mesh's own space, per-face vertex duplication and
// the planar projections of mesh_box_mapping.hpp; apply_box_mapping for whole meshes.
#include "io/mesh_box_mapping.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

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

BoxMapping box_mapping(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices, bool reversed) {
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  BoxMapping out;
  std::vector<uint32_t> copy(positions.size() * 6, kNone);  // (vertex, face) -> new vertex
  out.indices.resize(indices.size());
  out.source.reserve(positions.size() + positions.size() / 4);
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a = positions[indices[t]], b = positions[indices[t + 1]], c = positions[indices[t + 2]];
    const glm::dvec3 n = glm::cross(b - a, c - a) * (reversed ? -1.0 : 1.0);
    const int face = box_face(n);
    ++out.face_triangles[static_cast<std::size_t>(face)];
    for (std::size_t k = 0; k < 3; ++k) {
      const uint32_t v = indices[t + k];
      uint32_t& slot = copy[std::size_t{v} * 6 + static_cast<std::size_t>(face)];
      if (slot == kNone) {
        slot = static_cast<uint32_t>(out.source.size());
        out.source.push_back(v);
        out.uvs.push_back(box_uv(positions[v], face));
      }
      out.indices[t + k] = slot;
    }
  }
  return out;
}

void apply_box_mapping(Mesh& m) {
  const BoxMapping box = box_mapping(m.positions, m.indices);
  std::vector<glm::vec3> positions(box.source.size()), normals(box.source.size());
  for (std::size_t i = 0; i < box.source.size(); ++i) {
    positions[i] = m.positions[box.source[i]];
    normals[i] = m.normals[box.source[i]];
  }
  m.positions = std::move(positions);
  m.normals = std::move(normals);
  m.uvs = box.uvs;
  m.indices = box.indices;
  m.tangents.clear();
  generate_tangents(m);
}

}  // namespace vkbtf
