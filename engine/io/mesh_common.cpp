// Mesh validation and loading by name.
#include <cmath>

#include "core/error.hpp"
#include "io/gltf_mesh.hpp"
#include "io/mesh.hpp"
#include "io/mesh_builtin.hpp"
#include "io/mesh_triplanar.hpp"

namespace vkbtf {

namespace {
bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::vec4 v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }
}  // namespace

void validate_mesh(const Mesh& m, const std::string& source) {
  const std::size_t n = m.positions.size();
  VKBTF_CHECK(n > 0, source << ": mesh has no vertices");
  VKBTF_CHECK(m.normals.size() == n,
              source << ": mesh has " << m.normals.size() << " normals for " << n << " vertices");
  const std::size_t per_uv = m.triplanar() ? 0 : n;  // a triplanar mesh has node frames instead
  VKBTF_CHECK(m.uvs.size() == per_uv, source << ": mesh has " << m.uvs.size() << " UVs for " << n << " vertices");
  VKBTF_CHECK(m.tangents.size() == per_uv,
              source << ": mesh has " << m.tangents.size() << " tangents for " << n << " vertices");
  VKBTF_CHECK(!m.triplanar() || (m.node_positions.size() == n && m.node_rotations.size() == n),
              source << ": mesh has " << m.node_positions.size() << " node positions and " << m.node_rotations.size()
                     << " node rotations for " << n << " vertices");
  VKBTF_CHECK(!m.indices.empty() && m.indices.size() % 3 == 0,
              source << ": mesh index count " << m.indices.size() << " is not a non-zero multiple of 3");
  for (std::size_t i = 0; i < m.indices.size(); ++i)
    VKBTF_CHECK(m.indices[i] < n, source << ": index " << m.indices[i] << " at position " << i << " is out of range ("
                                         << n << " vertices)");
  for (std::size_t i = 0; i < n; ++i)
    VKBTF_CHECK(finite(m.positions[i]) && finite(m.normals[i]) &&
                    (m.triplanar() ? finite(m.node_positions[i]) && finite(m.node_rotations[i])
                                   : finite(m.uvs[i]) && finite(m.tangents[i])),
                source << ": vertex " << i << " has a NaN or infinite attribute");
}

MeshMapping mesh_mapping_from_name(const std::string& name) {
  if (name == "auto") return MeshMapping::Auto;
  if (name == "uv") return MeshMapping::Uv;
  VKBTF_CHECK(name == "triplanar", "unknown mesh mapping '" << name << "' (expected auto, uv or triplanar)");
  return MeshMapping::Triplanar;
}

Mesh load_mesh(const std::string& spec, const MeshLoadOptions& options) {
  const std::string prefix = "builtin:";
  if (spec.rfind(prefix, 0) == 0) {
    Mesh m = make_builtin_mesh(spec.substr(prefix.size()));
    if (options.mapping == MeshMapping::Triplanar) apply_triplanar_mapping(m);
    return m;
  }
  return load_gltf_mesh(spec, options);
}

Mesh load_mesh(const std::string& spec) { return load_mesh(spec, MeshLoadOptions{}); }

}  // namespace vkbtf
