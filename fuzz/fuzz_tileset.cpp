// Fuzz target: the vkbtf tile-set reader (multi-part OpenEXR behind TileSet's checks). Bytes -> a
// temporary .exr -> TileSet (full validation at open), then the first view's atlas layers and one
// reconstructed atlas of the last view. Only vkbtf::Error is acceptable.
#include <cstdint>

#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "synth/tileset_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vkbtf::fuzz::write_input("input.exr", data, size);
  try {
    const vkbtf::synth::TileSet tiles(path);
    const std::size_t p = static_cast<std::size_t>(tiles.atlas_size()) * tiles.atlas_size() * 3;
    const vkbtf::synth::AtlasLayers layers = tiles.read_view(0);
    if (layers.mean.size() != p || layers.eigen.size() != p * static_cast<std::size_t>(tiles.components()))
      __builtin_trap();
    const vkbtf::Image atlas = tiles.reconstruct_atlas(tiles.view_count() - 1, tiles.light_count() - 1);
    if (atlas.width != tiles.atlas_size() || atlas.height != tiles.atlas_size()) __builtin_trap();
  } catch (const vkbtf::Error&) {}
  return 0;
}
