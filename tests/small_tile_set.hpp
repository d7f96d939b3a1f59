// Test support: a small tile set synthesised from a compressed material (CPU backends, a fixed
// seed: the same file on every device).
#pragma once
#include <filesystem>

#include "synth/synthesize.hpp"
#include "synth/tileset_file.hpp"

namespace vkbtf::test {

// 8-texel tiles, no pictures or quality report, from the compressed file `source` into `out`.
inline synth::TileSet make_small_tile_set(const std::filesystem::path& source, const std::filesystem::path& out,
                                          int tries = 8) {
  synth::SynthesizeOptions so;
  so.tile_size = 8;
  so.overlap = 1;
  so.tries = tries;
  so.backend = gpu::ComputeBackend::Cpu;
  so.pictures = false;
  so.quality = false;
  (void)synth::synthesize_tile_set(source, out, so);
  return synth::TileSet(out);
}

}  // namespace vkbtf::test
