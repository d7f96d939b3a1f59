// Names of the compressed file's layout (docs/compressed-format.md), shared by the writer and the
// reader. Internal to compress/.
#pragma once
#include <cstddef>
#include <cstdio>
#include <string>

namespace vkbtf::compressed_layout {

inline constexpr const char* kKind = "compressed";
// Attributes of part 0 (the whole file's description).
inline constexpr const char* kAttrKind = "vkbtf.kind";
inline constexpr const char* kAttrVersion = "vkbtf.version";
inline constexpr const char* kAttrLibraryVersion = "vkbtf.library_version";
inline constexpr const char* kAttrWidth = "vkbtf.width";
inline constexpr const char* kAttrHeight = "vkbtf.height";
inline constexpr const char* kAttrSource = "vkbtf.source";
inline constexpr const char* kAttrSettings = "vkbtf.settings";        // JSON text
inline constexpr const char* kAttrTexelSize = "vkbtf.texel_size_mm";  // optional double, > 0
// The view parts' index attribute, the layer attributes (V, L, directions, C, storage), layer and
// channel names: layer_parts.hpp; the weights part:
// weights_part.hpp.

inline std::string view_part_name(std::size_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "view.%03zu", v);
  return b;
}

}  // namespace vkbtf::compressed_layout
