// Writing a Mesh as a binary glTF 2.0 file (.glb): one buffer, one mesh, one node with an
// optional transform. For the project's own test and demo assets, not a general exporter.
#pragma once
#include <array>
#include <filesystem>

#include "io/mesh.hpp"

namespace vkbtf {

struct GlbNode {
  std::array<double, 3> translation{0, 0, 0};
  std::array<double, 4> rotation{0, 0, 0, 1};  // quaternion x, y, z, w
  std::array<double, 3> scale{1, 1, 1};
  bool write_tangents = true;
};

// Writes POSITION, NORMAL, TEXCOORD_0, TANGENT (unless !node.write_tangents) and u32 indices, the
// mesh in the node's space; written atomically. vkbtf::Error "PATH: ..." on failure.
void write_glb(const Mesh& mesh, const std::filesystem::path& path, const GlbNode& node = {});

}  // namespace vkbtf
