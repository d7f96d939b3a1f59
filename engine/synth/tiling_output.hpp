// Materialising the hashed tiling of a tile set (docs/synthesis.md, "Tilings"): as an ordinary
// compressed BTF file of any size (what `vkbtf tile` writes; `decompress` and `render` read it
// like any compressed file), or as one decompressed image at a single direction pair without
// touching the other views (`vkbtf decompress TILES.exr --size WxH --view … --light …`).
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "core/image.hpp"
#include "synth/tileset_file.hpp"

namespace vkbtf {
class Progress;
}

namespace vkbtf::synth {

// Limits of a materialised tiling: each side 1 … 65536 and at most 2^28 texels (a view's layers
// are in memory at once).
void check_tiling_size(const std::filesystem::path& where, int width, int height);

// The W × H hashed tiling (tile (0,0) at texel (0,0)) of every view as a compressed BTF at
// `out` (CompressedWriter, atomic): per view the mean and eigen-textures gathered from the atlas,
// the tile set's weights and eigenvalues unchanged, its directions, C and storage. One view's
// layers are in memory at a time. Returns the file's size in bytes.
std::size_t write_tiling(const TileSet& tiles, int width, int height, std::uint64_t seed,
                         const std::filesystem::path& out, Progress* progress = nullptr);

// The same tiling decompressed at (view, light): the atlas reconstructed there, then gathered.
// Equals CompressedBtf(write_tiling's file).reconstruct(view, light) bit for bit.
[[nodiscard]] Image evaluate_tiling(const TileSet& tiles, int width, int height, std::uint64_t seed, std::size_t view,
                                    std::size_t light);

}  // namespace vkbtf::synth
