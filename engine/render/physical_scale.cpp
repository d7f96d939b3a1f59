// Mesh uv density and the physical uv scale.
#include "render/physical_scale.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/error.hpp"

namespace vkbtf::render {

double mesh_metres_per_uv(const Mesh& mesh) {
  double world = 0, uv = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    VKBTF_CHECK(a < mesh.positions.size() && b < mesh.positions.size() && c < mesh.positions.size() &&
                    (mesh.uvs.size() == mesh.positions.size() || mesh.node_positions.size() == mesh.positions.size()),
                mesh.name << ": index out of range or no uvs");
    const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
    world += 0.5 * glm::length(glm::cross(pb - pa, pc - pa));
    if (mesh.triplanar()) {  // 1 uv unit per unit of node space: the node-space area
      const glm::dvec3 na(mesh.node_positions[a]), nb(mesh.node_positions[b]), nc(mesh.node_positions[c]);
      uv += 0.5 * glm::length(glm::cross(nb - na, nc - na));
      continue;
    }
    const glm::dvec2 ua(mesh.uvs[a]), ub(mesh.uvs[b]), uc(mesh.uvs[c]);
    const glm::dvec2 e1 = ub - ua, e2 = uc - ua;
    uv += 0.5 * std::abs(e1.x * e2.y - e1.y * e2.x);
  }
  VKBTF_CHECK(uv > 0 && world > 0, mesh.name << ": no triangle with a non-zero uv area (cannot size the material)");
  return std::sqrt(world / uv);
}

double physical_uv_scale(const Mesh& mesh, double texel_size_mm, unsigned width_texels) {
  VKBTF_CHECK(
      texel_size_mm > 0 && std::isfinite(texel_size_mm) && width_texels > 0,
      "physical uv scale: texel size " << texel_size_mm << " mm and width " << width_texels << " must be positive");
  return mesh_metres_per_uv(mesh) * 1000.0 / (double(width_texels) * texel_size_mm);
}

}  // namespace vkbtf::render
