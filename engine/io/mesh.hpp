// Triangle meshes for BTF rendering: the Mesh struct, validation, tangent frames from UVs, and
// loading by name ("builtin:NAME" or a .gltf/.glb path).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace vkbtf {

// Indexed triangle list, counter-clockwise front faces, world units, +Y up. UV (0,0) is the top-left
// of the texture (v grows downwards, as in glTF). Every attribute has one entry per vertex.
// tangents[i].xyz is the unit direction of increasing u, orthogonal to the normal; w = ±1 is the
// handedness: w · cross(N, T) is the direction of DECREASING v, i.e. the BTF's +y (docs/design.md §2).
// Mirrored UVs give w = −1. The shader builds the BTF frame as
//   N = normalize(n), T = normalize(t.xyz − N·dot(N, t.xyz)), B = t.w · cross(N, T)
// and a world vector d has local BTF coordinates (dot(d, T), dot(d, B), dot(d, N)).
// A triplanar mesh (docs/gltf.md, "Meshes without UVs") has no uvs or tangents but, per vertex,
// its position in its node's own space (x negated for a mirrored node) and the node's rotation
// (node → mesh space, a unit quaternion x, y, z, w with w ≥ 0; io/mesh_triplanar.hpp): the
// renderer blends three planar projections of node_positions, each with its own tangent frame.
struct Mesh {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> tangents;        // xyz + handedness w
  std::vector<glm::vec3> node_positions;  // triplanar meshes only
  std::vector<glm::vec4> node_rotations;  // triplanar meshes only
  std::vector<uint32_t> indices;
  std::string name;

  [[nodiscard]] std::size_t vertex_count() const { return positions.size(); }
  [[nodiscard]] std::size_t triangle_count() const { return indices.size() / 3; }
  [[nodiscard]] bool triplanar() const { return !node_positions.empty(); }
};

// vkbtf::Error "SOURCE: problem" unless every attribute has one entry per vertex (a triplanar mesh:
// node positions and rotations, no uvs or tangents), the index count is a non-zero multiple of 3,
// every index is in range, and every value is finite.
void validate_mesh(const Mesh& mesh, const std::string& source);

// Fills mesh.tangents from positions, normals, uvs and indices: per-triangle dP/du and dP/dv
// accumulated per vertex (weighted by the triangle's area), Gram–Schmidt against the normal, and
// w from which side of cross(N, T) the accumulated dP/dv lies (w · cross(N, T) points to
// decreasing v). Vertices whose triangles all have degenerate UVs get an arbitrary tangent
// perpendicular to the normal and w = +1. Where keep_xyz[i] is non-zero, the existing
// tangents[i].xyz is kept (orthogonalised) and only w is set from the UVs (kept if undetermined).
void generate_tangents(Mesh& mesh, const std::vector<char>* keep_xyz = nullptr);

// How a loaded mesh gets its material coordinates. Auto: the file's TEXCOORD_0 when every
// primitive has one, else the triplanar mapping for the whole mesh. Uv: TEXCOORD_0 is required (an
// error names the primitive without it). Triplanar: always the triplanar mapping, whatever UVs
// the file has.
enum class MeshMapping { Auto, Uv, Triplanar };

// "auto", "uv" or "triplanar"; vkbtf::Error for any other name.
[[nodiscard]] MeshMapping mesh_mapping_from_name(const std::string& name);

struct MeshLoadOptions {
  MeshMapping mapping = MeshMapping::Auto;
  // Notes about accepted-but-ignored parts of a file (e.g. a required texture-only extension) are
  // appended here; when null they go to stderr as "PATH: note: ...".
  std::vector<std::string>* notes = nullptr;
};

// "builtin:NAME" (see io/mesh_builtin.hpp) or a path to a .gltf / .glb file (see io/gltf_mesh.hpp).
[[nodiscard]] Mesh load_mesh(const std::string& spec, const MeshLoadOptions& options);
[[nodiscard]] Mesh load_mesh(const std::string& spec);

}  // namespace vkbtf
