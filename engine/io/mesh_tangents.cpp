// Tangent frames from UVs: per-triangle dP/du, dP/dv accumulated per vertex, Gram–Schmidt against
// the normal, handedness from the side dP/dv lies on (docs/design.md §2: +y is decreasing v).
#include <cmath>

#include <glm/geometric.hpp>

#include "io/mesh.hpp"

namespace vkbtf {

namespace {
glm::dvec3 any_perpendicular(glm::dvec3 n) {
  const glm::dvec3 axis = std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}
}  // namespace

void generate_tangents(Mesh& m, const std::vector<char>* keep_xyz) {
  const std::size_t n = m.positions.size();
  std::vector<glm::dvec3> dpdu(n, glm::dvec3(0)), dpdv(n, glm::dvec3(0));
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const glm::dvec3 p0 = m.positions[i0], e1 = glm::dvec3(m.positions[i1]) - p0, e2 = glm::dvec3(m.positions[i2]) - p0;
    const glm::dvec2 w0 = m.uvs[i0], d1 = glm::dvec2(m.uvs[i1]) - w0, d2 = glm::dvec2(m.uvs[i2]) - w0;
    const double det = d1.x * d2.y - d2.x * d1.y;
    const double area = 0.5 * glm::length(glm::cross(e1, e2));
    if (!(std::fabs(det) > 1e-20) || !(area > 0)) continue;  // degenerate in UV or in space
    // Solve [e1 e2] = [dP/du dP/dv] · [[d1.x d2.x], [d1.y d2.y]].
    glm::dvec3 tu = (e1 * d2.y - e2 * d1.y) / det;
    glm::dvec3 tv = (e2 * d1.x - e1 * d2.x) / det;
    const double lu = glm::length(tu), lv = glm::length(tv);
    if (!(lu > 0) || !(lv > 0)) continue;
    tu *= area / lu, tv *= area / lv;  // area-weighted unit directions
    for (uint32_t i : {i0, i1, i2}) dpdu[i] += tu, dpdv[i] += tv;
  }
  if (m.tangents.size() != n) m.tangents.assign(n, glm::vec4(0));
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 nrm = glm::normalize(glm::dvec3(m.normals[i]));
    const bool keep = keep_xyz && i < keep_xyz->size() && (*keep_xyz)[i];
    glm::dvec3 t = keep ? glm::dvec3(m.tangents[i]) : dpdu[i];
    t -= nrm * glm::dot(nrm, t);
    t = glm::length(t) > 1e-12 ? glm::normalize(t) : any_perpendicular(nrm);
    double w = keep ? (m.tangents[i].w < 0 ? -1.0 : 1.0) : 1.0;
    const double side = glm::dot(glm::cross(nrm, t), -dpdv[i]);
    if (std::fabs(side) > 1e-12 * std::max(1.0, glm::length(dpdv[i]))) w = side > 0 ? 1.0 : -1.0;
    m.tangents[i] = glm::vec4(glm::vec3(t), static_cast<float>(w));
  }
}

}  // namespace vkbtf
