// Triplanar mapping of meshes without usable UVs (docs/gltf.md, "Meshes without UVs"): the box
// faces and their planar (u, v) table, which the renderer's three blended projections use
// (shaders/include/render_triplanar.h), and the per-vertex node frame the loader stores for them.
#pragma once
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace vkbtf {

struct Mesh;

// The six box faces: 0 +X, 1 −X, 2 +Y, 3 −Y, 4 +Z, 5 −Z. The face of a normal is its dominant
// axis with that axis's sign (ties: X before Y before Z; a zero normal is +Y).
[[nodiscard]] int box_face(glm::dvec3 normal);

// The face's projection of a position, 1 uv unit per unit of space. Seen from outside the box with
// +Y up (the top and bottom seen with −Z, resp. +Z, up), u grows to the right and v downwards, so
// no face shows the material mirrored (tangent handedness +1 everywhere):
//   +X: (−z, −y)   −X: (z, −y)   +Y: (x, z)   −Y: (x, −z)   +Z: (x, −y)   −Z: (−x, −y)
[[nodiscard]] glm::vec2 box_uv(glm::vec3 position, int face);

// The frame of a node (or a skin matrix) for the triplanar mapping, from the linear part of its
// node → mesh-space transform: `rotation` the unit quaternion (x, y, z, w; w ≥ 0) of its
// orthonormalised axes (Gram–Schmidt: x, then y, then their cross product), and `mirror_x` when
// the transform mirrors (determinant < 0): the node-space x is then negated before the table is
// applied, so a mirrored node shows the material unmirrored.
struct NodeFrame {
  glm::vec4 rotation{0, 0, 0, 1};
  bool mirror_x = false;
};
[[nodiscard]] NodeFrame node_frame(const glm::dmat3& linear);

// `q` (x, y, z, w) applied to `v`.
[[nodiscard]] glm::dvec3 rotate_by_quaternion(glm::dvec4 q, glm::dvec3 v);

// Gives a mesh the triplanar mapping in its own space (an identity node): node_positions =
// positions, identity node_rotations, no UVs or tangents.
void apply_triplanar_mapping(Mesh& mesh);

}  // namespace vkbtf
