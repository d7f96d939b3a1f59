// The summary of a tile-set file for people (`vkbtf info TILES.exr`): what synthesis chose and what
// rendering reads, in the layout of the compressed file's summary.
#include <cstdio>
#include <filesystem>
#include <string>

#include "synth/tileset_file.hpp"

namespace vkbtf::synth {

std::string TileSet::summary_text() const {
  const TileSetHeader& h = header();
  char b[512];
  std::string s;
  std::snprintf(b, sizeof b, "%s: vkbtf tile set, format version %d, tile hash version %d\n", path().c_str(),
                format_version(), h.hash_version);
  s += b;
  std::snprintf(b, sizeof b,
                "  tiles       T = %d, overlap %d, %d colours per edge (%d Wang tiles), epsilon %g, seed %llu\n",
                h.tile_size, h.overlap, h.colours, h.colours * h.colours * h.colours * h.colours, h.epsilon,
                static_cast<unsigned long long>(h.seed));
  s += b;
  const std::size_t views = h.views.size(), lights = h.lights.size();
  const std::size_t layer_bytes =
      static_cast<std::size_t>(h.atlas_size()) * h.atlas_size() * 3 * storage_bytes(h.storage);
  std::snprintf(b, sizeof b, "  atlas       %d x %d texels, %zu views (%s) x %zu lights (%s)\n", h.atlas_size(),
                h.atlas_size(), views, h.views.name().c_str(), lights, h.lights.name().c_str());
  s += b;
  std::snprintf(b, sizeof b, "  components  %d, storage %s\n", h.components, to_string(h.storage).c_str());
  s += b;
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path(), ec);
  std::snprintf(b, sizeof b, "  bytes       %zu of atlas layers (%zu views x %d layers x %zu), file %llu\n",
                views * static_cast<std::size_t>(h.components + 1) * layer_bytes, views, h.components + 1, layer_bytes,
                ec ? 0ULL : static_cast<unsigned long long>(file_bytes));
  s += b;
  std::snprintf(
      b, sizeof b,
      "  exemplar    %d x %d texels; diamonds (x, y): horizontal (%d, %d) (%d, %d), vertical (%d, %d) (%d, %d)\n",
      h.exemplar_width, h.exemplar_height, h.diamonds.horizontal[0].x, h.diamonds.horizontal[0].y,
      h.diamonds.horizontal[1].x, h.diamonds.horizontal[1].y, h.diamonds.vertical[0].x, h.diamonds.vertical[0].y,
      h.diamonds.vertical[1].x, h.diamonds.vertical[1].y);
  s += b;
  if (h.texel_size_mm > 0) {
    std::snprintf(b, sizeof b, "  texel size  %g mm (atlas side %g mm)\n", h.texel_size_mm,
                  h.texel_size_mm * h.atlas_size());
    s += b;
  } else {
    s += "  texel size  unknown (not recorded in this file)\n";
  }
  s += "  source      " + h.source + "\n";
  if (!h.source_btf.empty()) s += "  source BTF  " + h.source_btf + "\n";
  s += "  settings    " + h.settings + "\n";
  return s;
}

}  // namespace vkbtf::synth
