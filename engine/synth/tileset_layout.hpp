// Names of the tile-set file's layout (docs/tileset-format.md), shared by the writer and
// the reader. Internal to synth/.
#pragma once
#include <cstddef>
#include <cstdio>
#include <string>

namespace vkbtf::tileset_layout {

inline constexpr const char* kKind = "tileset";
inline constexpr const char* kAttrKind = "vkbtf.kind";
inline constexpr const char* kAttrVersion = "vkbtf.version";
inline constexpr const char* kAttrLibraryVersion = "vkbtf.library_version";
inline constexpr const char* kAttrTileSize = "vkbtf.tile_size";
inline constexpr const char* kAttrOverlap = "vkbtf.overlap";
inline constexpr const char* kAttrEpsilon = "vkbtf.epsilon";
inline constexpr const char* kAttrColours = "vkbtf.colours";
inline constexpr const char* kAttrSeed = "vkbtf.hash_seed";  // decimal uint64 as a string
inline constexpr const char* kAttrHashVersion = "vkbtf.hash_version";
inline constexpr const char* kAttrDiamonds = "vkbtf.diamonds";  // "x y" for h0 h1 v0 v1
inline constexpr const char* kAttrExemplarWidth = "vkbtf.exemplar_width";
inline constexpr const char* kAttrExemplarHeight = "vkbtf.exemplar_height";
inline constexpr const char* kAttrSource = "vkbtf.source";
inline constexpr const char* kAttrSourceBtf = "vkbtf.source_btf";
inline constexpr const char* kAttrTexelSize = "vkbtf.texel_size_mm";  // optional double, > 0
inline constexpr const char* kAttrSettings = "vkbtf.settings";
// The atlas parts' index attribute, the layer attributes (V, L, directions, C, storage), layer and
// channel names and the direction lists:
// compress/layer_parts.hpp; the weights part (the compressed file's): compress/weights_part.hpp.

inline std::string view_part_name(std::size_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "atlas.%03zu", v);
  return b;
}

}  // namespace vkbtf::tileset_layout
