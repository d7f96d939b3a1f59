// Tilings of the plane with the 16-tile set (docs/design.md §5): direct stochastic tiling, where each
// lattice edge's colour is a hash of its integer coordinates and a seed (infinite, nothing
// stored), and a scanline tiling with Cohen's 8-tile subset as a CPU reference; and
// materialising a tiling of any size by gathering atlas texels.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

// Tile (column i, row j) covers texels [i·T, (i+1)·T) × [j·T, (j+1)·T); tile (0,0) starts at
// texel (0,0), rows grow downwards. Its north edge is horizontal edge (i, j), south (i, j+1),
// west vertical edge (i, j), east (i+1, j). The hash uses 32-bit unsigned arithmetic only, so a
// shader computes the same colours (docs/synthesis.md gives the formula):
//   colour = fmix32(fmix32(fmix32(seed32 ^ kind) ^ uint(i)) ^ uint(j)) >> 31
// with seed32 = low ^ high 32 bits of the seed, kind 0x68 for horizontal and 0x76 for vertical
// edges, fmix32 MurmurHash3's finaliser.
[[nodiscard]] std::uint32_t fmix32(std::uint32_t h);
[[nodiscard]] int hashed_horizontal_edge(std::int32_t i, std::int32_t j, std::uint64_t seed);
[[nodiscard]] int hashed_vertical_edge(std::int32_t i, std::int32_t j, std::uint64_t seed);
[[nodiscard]] TileColours hashed_tile(std::int32_t column, std::int32_t row, std::uint64_t seed);

// Cohen's 8-tile subset: E ⊕ S = N ⊕ W, two tiles (with different E and different S) for each
// (N, W).
[[nodiscard]] bool in_scanline_subset(TileColours c);
// A columns × rows tile map (row-major) filled in scanline order: the first row's N and the first
// column's W colours drawn from the seed, then each tile one of the two subset tiles that match
// its north and west neighbours.
[[nodiscard]] std::vector<TileColours> scanline_tiling(int columns, int rows, std::uint64_t seed);

enum class TilingMethod { hashed, scanline };

// For every texel of a width × height tiling (row-major), the index of the Wei-atlas texel
// (4T × 4T, row-major) it shows: atlas_cell(tile) · T + (x mod T, y mod T).
[[nodiscard]] std::vector<std::uint32_t> tiling_atlas_map(int tile_size, int width, int height, std::uint64_t seed,
                                                          TilingMethod method = TilingMethod::hashed);

// Materialises a width × height tiling of one atlas layer (`channels` floats per atlas texel).
[[nodiscard]] std::vector<float> materialise(std::span<const float> atlas_layer, int channels, int tile_size, int width,
                                             int height, std::uint64_t seed,
                                             TilingMethod method = TilingMethod::hashed);

// Composes a tiling's atlas map with a TileMap's source map: the exemplar texel each output
// texel copies, so exemplar layers can be gathered straight into the tiling.
[[nodiscard]] std::vector<std::uint32_t> compose(std::span<const std::uint32_t> tiling_map,
                                                 std::span<const std::uint32_t> atlas_source);

}  // namespace vkbtf::synth
