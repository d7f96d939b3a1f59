// Box mapping ("triplanar with infinite sharpness") of triangle meshes without usable UVs: the
// face of the box each triangle projects onto, and that face's planar (u, v) of a position.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vkbtf {

// The six box faces: 0 +X, 1 −X, 2 +Y, 3 −Y, 4 +Z, 5 −Z. The face of a triangle is the dominant
// axis of its face normal with that axis's sign (ties: X before Y before Z; a zero normal is +Y).
[[nodiscard]] int box_face(glm::dvec3 face_normal);

// The face's projection of a position, 1 uv unit per unit of space. Seen from outside the box with
// +Y up (the top and bottom seen with −Z, resp. +Z, up), u grows to the right and v downwards, so
// no face shows the material mirrored (tangent handedness +1 everywhere):
//   +X: (−z, −y)   −X: (z, −y)   +Y: (x, z)   −Y: (x, −z)   +Z: (x, −y)   −Z: (−x, −y)
[[nodiscard]] glm::vec2 box_uv(glm::vec3 position, int face);

struct BoxMapping {
  std::vector<uint32_t> source;                 // new vertex -> the input vertex it copies
  std::vector<glm::vec2> uvs;                   // per new vertex
  std::vector<uint32_t> indices;                // the triangles over the new vertices, same order and winding
  std::array<std::size_t, 6> face_triangles{};  // triangles per box face
};

// Assigns each triangle (counter-clockwise front faces; `reversed` when the front faces are
// clockwise in `positions`' space) to a box face, duplicating a vertex once per face it is used
// by. Linear in the vertex and index counts.
[[nodiscard]] BoxMapping box_mapping(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                                     bool reversed = false);

}  // namespace vkbtf
