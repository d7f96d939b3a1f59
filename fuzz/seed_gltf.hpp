// glTF seeds for fuzz_gltf, written from the project's built-in meshes (make_builtin_mesh): a
// .gltf with an embedded base64 buffer, a .glb, and variants (no indices, no normals, 8/16/32-bit
// indices, normalised integer UVs, a node hierarchy with transforms).
#pragma once
#include <filesystem>

namespace vkbtf::fuzz {

void write_gltf_seeds(const std::filesystem::path& folder);

}  // namespace vkbtf::fuzz
