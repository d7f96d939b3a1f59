// `vkbtf tile TILES.exr --size WxH [--seed S] --out OUT.exr`: the hashed tiling of a tile set as an
// ordinary compressed BTF file.
#include <cstdio>

#include "app/arguments.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "synth/tiling_output.hpp"

namespace vkbtf::cli {

int run_tile(const TileOptions& o) {
  int width = 0, height = 0;
  if (!app::parse_size(o.size, width, height)) {
    std::fprintf(stderr, "vkbtf tile: --size must be WxH (e.g. 512x512), not '%s'\n", o.size.c_str());
    return 2;
  }
  const synth::TileSet tiles(o.input);
  synth::check_tiling_size(o.out, width, height);
  const std::uint64_t seed = o.seed_given ? o.seed : tiles.seed();
  std::size_t bytes = 0;
  {
    Progress progress("tile", tiles.view_count(), "views");
    bytes = synth::write_tiling(tiles, width, height, seed, o.out, &progress);
  }
  std::printf("tiled %s: %dx%d texels, seed %llu, %zu views x %zu lights, C = %d -> %s (%zu bytes)\n", o.input.c_str(),
              width, height, static_cast<unsigned long long>(seed), tiles.view_count(), tiles.light_count(),
              tiles.components(), o.out.c_str(), bytes);
  return 0;
}

}  // namespace vkbtf::cli
