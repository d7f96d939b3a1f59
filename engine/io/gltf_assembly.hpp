// glTF 2.0 primitive assembly (internal): one primitive's attributes, morphed, skinned or placed
// by its node, triangulated, given normals, UVs and node frames, appended to the merged Mesh.
#pragma once
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "io/gltf_document.hpp"

namespace vkbtf::gltf {

// Where a primitive goes: its node's world matrix, or (skinned) the joint matrices
// global(joint) · inverseBindMatrix, the node's own transform being ignored.
struct Placement {
  glm::dmat4 world{1.0};
  const std::vector<glm::dmat4>* joints = nullptr;
};

// Morph target weights and where they come from ("meshes[1].weights", "nodes[4].weights"); empty
// weights mean every target at weight 0.
struct MorphWeights {
  std::vector<double> weights;
  std::string where;
};

// Every primitive appends its UVs (zeros where it has none) and tangents as well as its node frame
// (node_positions, node_rotations); the loader then keeps one or the other (MeshMapping).
struct Assembly {
  Mesh mesh;
  std::vector<char> keep_tangent;  // per vertex: tangent xyz from the file
  std::size_t skipped = 0;         // point and line primitives
  std::size_t without_uv = 0;      // triangle primitives without TEXCOORD_0
};

void add_primitive(Document& d, const json& primitive, const std::string& where, const Placement& placement,
                   const MorphWeights& morph, MeshMapping mapping, Assembly& out);

// Angle-weighted vertex normals of the triangles: each triangle's unit normal, weighted by its
// angle at the vertex; (0, 0, 1) for vertices on no triangle of non-zero area.
[[nodiscard]] std::vector<glm::vec3> angle_weighted_normals(const std::vector<glm::vec3>& positions,
                                                            const std::vector<uint32_t>& indices);

}  // namespace vkbtf::gltf
