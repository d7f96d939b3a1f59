// glTF 2.0 meshes (.gltf with external or embedded buffers, .glb), read by the project's own
// parser (JSON through nlohmann-json, every field's type and range checked); docs/gltf.md says
// what is accepted and how files are refused.
#pragma once
#include <filesystem>

#include "io/mesh.hpp"

namespace vkbtf {

// Loads every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, indexed or not) of the
// default scene (or scene 0; every mesh once, untransformed, when the file has no scene), merged
// into one Mesh in world space: node transforms applied, skinned meshes in the pose their joints
// give (the mesh node's own transform ignored), morph targets at their default weights.
// Attributes: POSITION, NORMAL (angle-weighted from the faces when missing), TEXCOORD_0 (any type
// KHR_mesh_quantization allows; the triplanar mapping's node frames of io/mesh_triplanar.hpp
// instead when a primitive has none or options.mapping says so), TANGENT (xyz kept, w re-derived from the UVs; generated when missing),
// JOINTS_n / WEIGHTS_n. Sparse accessors, KHR_draco_mesh_compression, EXT_meshopt_compression and
// KHR_mesh_quantization are decoded; extensionsRequired naming anything else is refused, except
// texture- and material-only extensions (noted, ignored). Every problem, from a truncated file or
// a field of the wrong type to an index out of range, is a vkbtf::Error "PATH: FIELD: ...".
[[nodiscard]] Mesh load_gltf_mesh(const std::filesystem::path& path, const MeshLoadOptions& options);
[[nodiscard]] Mesh load_gltf_mesh(const std::filesystem::path& path);

}  // namespace vkbtf
