// Pictures of a synthesis a person can look at (sRGB 8-bit PNG, each written atomically): the
// atlas decompressed at one direction pair, the same with the seams drawn over it, and a 4 × 4-tile
// hashed tiling beside the exemplar.
#pragma once
#include <cstddef>
#include <filesystem>
#include <span>

#include "btf/directions.hpp"
#include "core/image.hpp"
#include "synth/atlas.hpp"
#include "synth/quality.hpp"

namespace vkbtf::synth {

class TileSet;

// The pictures' direction pair: the view nearest θ = 0 and the light nearest (θ = 45°, φ = 0).
struct PictureDirections {
  std::size_t view = 0, light = 0;
};
[[nodiscard]] PictureDirections picture_directions(const DirectionSet& views, const DirectionSet& lights);

// The atlas with seam texels painted red (1, 0, 0).
[[nodiscard]] Image draw_seams(const Image& atlas, const TileMap& map);
// `picture` with each of `edges` (tile_edge_figures) drawn in yellow (1, 1, 0): the texel
// column (or row) on either side of the boundary, over the edge's T texels.
[[nodiscard]] Image mark_tile_edges(const Image& picture, std::span<const TileEdgeFigure> edges, int tile_size);
// The 4T × 4T hashed tiling (seed) at the left, a 4-texel black gap, the exemplar at the right.
[[nodiscard]] Image preview_beside_exemplar(const Image& tiling, const Image& exemplar);

}  // namespace vkbtf::synth
