// Tile assembly and the Wei atlas (docs/design.md §5): every texel of the 16 tiles, packed 4 × 4 so that
// atlas neighbours are legal tiling neighbours (wrap-around included), as the exemplar texel it
// copies (a TileMap); any per-texel layer (features, means, eigen-textures) is assembled by gathering.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "synth/features.hpp"
#include "synth/seams.hpp"
#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

// Wei's f(a, b) for edge colours a, b ≥ 0: 0 if a = b = 0; 2a + b² if a < b; (a+1)² − 2 if
// a = b > 0; a² + 2b − 1 if a > b > 0; (a+1)² − 1 if a > 0, b = 0. With two colours it maps
// (0,0), (0,1), (1,1), (1,0) to 0, 1, 2, 3.
[[nodiscard]] int wei_index(int a, int b);

// Atlas cell of a tile: column = f(W, E), row = f(N, S) (row 0 at the top); and its inverse.
[[nodiscard]] Texel atlas_cell(TileColours c);
[[nodiscard]] TileColours atlas_tile(int column, int row);

// The exemplar texel index (y · exemplar_width + x) of each of the tile's T × T texels (row-major):
// quadrant by quadrant, the diamond its seam gives the texel (seams indexed by overlap_index).
[[nodiscard]] std::vector<std::uint32_t> tile_sources(const TileGeometry& geometry, const DiamondSet& diamonds,
                                                      const std::vector<Seam>& seams, TileColours tile);

// The Wei atlas of the 16 tiles as a source map: 4T × 4T texels, row-major, row 0 at the top.
struct TileMap {
  int tile_size = 0;
  int width = 0;   // 4T
  int height = 0;  // 4T
  int exemplar_width = 0;
  int exemplar_height = 0;
  std::vector<std::uint32_t> source;      // exemplar texel index for every atlas texel
  std::vector<unsigned char> seam;        // 1 where the atlas texel lies on a seam path
  std::vector<unsigned char> horizontal;  // 1 where it copies a horizontal (N/S) diamond, 0 vertical (E/W)
  std::vector<unsigned char> interior;    // 1 where it copies its tile's own interior patch (interiors.hpp)

  [[nodiscard]] std::size_t texels() const { return static_cast<std::size_t>(width) * height; }
  [[nodiscard]] std::uint32_t at(int x, int y) const { return source[static_cast<std::size_t>(y) * width + x]; }
};

[[nodiscard]] TileMap assemble_atlas(const TileGeometry& geometry, const DiamondSet& diamonds,
                                     const std::vector<Seam>& seams);

// Gathers a per-texel layer of the exemplar (`channels` floats per texel, exemplar_width ×
// exemplar_height texels) through a source map: out[i] = layer[source[i]].
[[nodiscard]] std::vector<float> gather(std::span<const std::uint32_t> source, std::span<const float> layer,
                                        int channels);
[[nodiscard]] FeatureImage gather(const TileMap& map, const FeatureImage& exemplar);

}  // namespace vkbtf::synth
