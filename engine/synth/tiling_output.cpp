// write_tiling and evaluate_tiling: the hashed tiling gathered from the atlas, every view or one.
#include "synth/tiling_output.hpp"

#include <nlohmann/json.hpp>

#include "compress/compressed_file.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "synth/atlas.hpp"
#include "synth/tiling.hpp"

namespace fs = std::filesystem;

namespace vkbtf::synth {

void check_tiling_size(const fs::path& where, int width, int height) {
  if (width < 1 || height < 1 || width > (1 << 16) || height > (1 << 16) ||
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > (1ull << 28))
    throw file_error(where, "tiling size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is out of range (1..65536 per side, at most 2^28 texels)");
}

std::size_t write_tiling(const TileSet& tiles, int width, int height, std::uint64_t seed, const fs::path& out,
                         Progress* progress) {
  check_tiling_size(out, width, height);
  const TileSetHeader& th = tiles.header();
  CompressedHeader header;
  header.info.width = width;
  header.info.height = height;
  header.info.views = th.views;
  header.info.lights = th.lights;
  header.info.source = "tiling:" + tiles.path().string();
  header.info.texel_size_mm = th.texel_size_mm;
  header.components = th.components;
  header.storage = th.storage;
  nlohmann::json settings;
  settings["tiling"] = "hashed";
  settings["tile_set"] = tiles.path().string();
  settings["seed"] = seed;
  settings["hash_version"] = th.hash_version;
  settings["tile_size"] = th.tile_size;
  settings["exemplar_source"] = th.source;
  header.settings = settings.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);  // non-UTF-8 paths: U+FFFD
  CompressedWriter writer(out, header);
  const std::vector<std::uint32_t> map = tiling_atlas_map(th.tile_size, width, height, seed);
  const std::size_t lights = th.lights.size();
  const auto c = static_cast<std::size_t>(th.components);
  for (std::size_t v = 0; v < th.views.size(); ++v) {
    const AtlasLayers layers = tiles.read_view(v);
    vkbtf::ViewPca pca;
    pca.width = width;
    pca.height = height;
    pca.lights = static_cast<int>(lights);
    pca.components = th.components;
    pca.mean = gather(map, layers.mean, 3);
    const std::size_t atlas_values = layers.mean.size();
    pca.eigen.reserve(static_cast<std::size_t>(width) * height * 3 * c);
    for (std::size_t k = 0; k < c; ++k) {
      const std::vector<float> e =
          gather(map, std::span<const float>(layers.eigen.data() + k * atlas_values, atlas_values), 3);
      pca.eigen.insert(pca.eigen.end(), e.begin(), e.end());
    }
    pca.weights.assign(th.weights.begin() + static_cast<std::ptrdiff_t>(v * lights * c),
                       th.weights.begin() + static_cast<std::ptrdiff_t>((v + 1) * lights * c));
    pca.eigenvalues.assign(th.eigenvalues.begin() + static_cast<std::ptrdiff_t>(v * lights),
                           th.eigenvalues.begin() + static_cast<std::ptrdiff_t>((v + 1) * lights));
    pca.dropped = th.dropped[v];
    // The original images of a tiling do not exist: energy and error are recorded as 0 (unknown).
    writer.write_view(v, pca);
    if (progress) progress->advance();
  }
  return writer.commit();
}

Image evaluate_tiling(const TileSet& tiles, int width, int height, std::uint64_t seed, std::size_t view,
                      std::size_t light) {
  check_tiling_size(tiles.path(), width, height);
  VKBTF_CHECK(view < tiles.view_count() && light < tiles.light_count(),
              tiles.path().string() << ": direction pair (" << view << ", " << light << ") is out of range ("
                                    << tiles.view_count() << " views, " << tiles.light_count() << " lights)");
  const Image atlas = tiles.reconstruct_atlas(view, light);
  Image out;
  out.width = width;
  out.height = height;
  out.rgb = gather(tiling_atlas_map(tiles.tile_size(), width, height, seed), atlas.rgb, 3);
  return out;
}

}  // namespace vkbtf::synth
