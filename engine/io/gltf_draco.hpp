// KHR_draco_mesh_compression: a primitive's decoded triangles and attributes (raw component bytes,
// converted by the caller with the glTF accessor's normalisation).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "io/gltf_document.hpp"

namespace vkbtf::gltf {

struct DracoAttribute {
  int component_type = 0, components = 0;
  std::vector<uint8_t> bytes;  // vertices × components, tightly packed
};

struct DracoPrimitive {
  std::size_t vertices = 0;
  std::vector<uint32_t> indices;                     // triangle list
  std::map<std::string, DracoAttribute> attributes;  // by glTF semantic
};

// Decodes the primitive's extensions.KHR_draco_mesh_compression object `ext` (location `where`).
[[nodiscard]] DracoPrimitive decode_draco(Document& d, const json& ext, const std::string& where);

}  // namespace vkbtf::gltf
