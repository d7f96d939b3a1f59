// glTF 2.0 meshes (.gltf with external or embedded buffers, .glb) through tinygltf.
#pragma once
#include <filesystem>

#include "io/mesh.hpp"

namespace vkbtf {

// Loads every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) of the default scene (or
// scene 0; every mesh once when the file has no scene), with node transforms applied, merged into
// one Mesh. Attributes: POSITION, NORMAL (smooth normals from the faces when missing), TEXCOORD_0
// (float or normalised integers; required), TANGENT (xyz kept, w re-derived from the UVs so the
// frame follows docs/design.md §2 whatever the exporter's convention; generated from the UVs when
// missing). Indices of any type, or none. Images are not decoded. Every problem, from a truncated
// file to an index out of range or an accessor that runs past its buffer, is a vkbtf::Error
// "PATH: ...".
[[nodiscard]] Mesh load_gltf_mesh(const std::filesystem::path& path);

}  // namespace vkbtf
