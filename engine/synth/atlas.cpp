// Tile assembly from diamonds and seams, Wei's 4 × 4 packing, and gathering layers through a map.
#include "synth/atlas.hpp"

#include "core/error.hpp"

namespace vkbtf::synth {

int wei_index(int a, int b) {
  if (a < 0 || b < 0) VKBTF_FATAL("negative edge colour " << a << ", " << b);
  if (a == 0 && b == 0) return 0;
  if (a < b) return 2 * a + b * b;
  if (a == b) return (a + 1) * (a + 1) - 2;
  if (b > 0) return a * a + 2 * b - 1;
  return (a + 1) * (a + 1) - 1;
}

Texel atlas_cell(TileColours c) { return {wei_index(c.west, c.east), wei_index(c.north, c.south)}; }

TileColours atlas_tile(int column, int row) {
  if (column < 0 || column > 3 || row < 0 || row > 3) VKBTF_FATAL("atlas cell " << column << ", " << row);
  // The inverse of f over two colours: index 0..3 -> (a, b).
  static constexpr int kA[4] = {0, 0, 1, 1};
  static constexpr int kB[4] = {0, 1, 1, 0};
  TileColours c;
  c.west = kA[column];
  c.east = kB[column];
  c.north = kA[row];
  c.south = kB[row];
  return c;
}

std::vector<std::uint32_t> tile_sources(const TileGeometry& g, const DiamondSet& diamonds,
                                        const std::vector<Seam>& seams, TileColours tile) {
  if (seams.size() != kOverlapCount) VKBTF_FATAL(seams.size() << " seams, expected 16");
  const int t = g.tile_size(), h = g.half();
  std::vector<std::uint32_t> sources(static_cast<std::size_t>(t) * t);
  for (int y = 0; y < t; ++y)
    for (int x = 0; x < t; ++x) {
      const Texel p{x, y};
      const Quadrant q = g.quadrant_of(p);
      const Seam& seam = seams[overlap_index(q, tile.colour(horizontal_edge(q)), tile.colour(vertical_edge(q)))];
      sources[static_cast<std::size_t>(y) * t + x] = g.source_texel(diamonds, tile, p, seam.side(g.local_of(p), h));
    }
  return sources;
}

TileMap assemble_atlas(const TileGeometry& g, const DiamondSet& diamonds, const std::vector<Seam>& seams) {
  VKBTF_CHECK(seams.size() == kOverlapCount, "tile assembly: " << seams.size() << " seams, expected 16");
  for (const Texel& c : {diamonds.horizontal[0], diamonds.horizontal[1], diamonds.vertical[0], diamonds.vertical[1]})
    VKBTF_CHECK(g.centre_valid(c), "tile assembly: diamond centre (" << c.x << ", " << c.y << ") does not fit the "
                                                                     << g.exemplar_width() << "x" << g.exemplar_height()
                                                                     << " exemplar");
  const int t = g.tile_size(), h = g.half();
  TileMap map;
  map.tile_size = t;
  map.width = map.height = 4 * t;
  map.exemplar_width = g.exemplar_width();
  map.exemplar_height = g.exemplar_height();
  map.source.resize(map.texels());
  map.seam.assign(map.texels(), 0);
  map.horizontal.assign(map.texels(), 0);
  map.interior.assign(map.texels(), 0);
  for (int index = 0; index < kTileCount; ++index) {
    const TileColours tile = tile_colours(index);
    const Texel cell = atlas_cell(tile);
    const std::vector<std::uint32_t> sources = tile_sources(g, diamonds, seams, tile);
    for (int y = 0; y < t; ++y)
      for (int x = 0; x < t; ++x) {
        const std::size_t i = static_cast<std::size_t>(cell.y * t + y) * map.width + cell.x * t + x;
        map.source[i] = sources[static_cast<std::size_t>(y) * t + x];
        const Quadrant q = g.quadrant_of({x, y});
        const Seam& seam = seams[overlap_index(q, tile.colour(horizontal_edge(q)), tile.colour(vertical_edge(q)))];
        map.horizontal[i] = seam.side(g.local_of({x, y}), h) == Side::horizontal;
      }
    for (Quadrant q : kQuadrants) {
      const Seam& seam = seams[overlap_index(q, tile.colour(horizontal_edge(q)), tile.colour(vertical_edge(q)))];
      for (const LocalTexel& l : seam.path) {
        const Texel p = g.tile_texel(q, l);
        map.seam[static_cast<std::size_t>(cell.y * t + p.y) * map.width + cell.x * t + p.x] = 1;
      }
    }
  }
  return map;
}

std::vector<float> gather(std::span<const std::uint32_t> source, std::span<const float> layer, int channels) {
  VKBTF_CHECK(channels > 0, "gather: " << channels << " channels");
  VKBTF_CHECK(
      layer.size() % static_cast<std::size_t>(channels) == 0,
      "gather: layer of " << layer.size() << " floats is not a whole number of " << channels << "-channel texels");
  const std::size_t texels = layer.size() / channels;
  std::vector<float> out(source.size() * channels);
  for (std::size_t i = 0; i < source.size(); ++i) {
    VKBTF_CHECK(source[i] < texels,
                "gather: source texel " << source[i] << " outside a layer of " << texels << " texels");
    for (int c = 0; c < channels; ++c)
      out[i * channels + c] = layer[static_cast<std::size_t>(source[i]) * channels + c];
  }
  return out;
}

FeatureImage gather(const TileMap& map, const FeatureImage& exemplar) {
  VKBTF_CHECK(exemplar.width == map.exemplar_width && exemplar.height == map.exemplar_height,
              "gather: exemplar " << exemplar.width << "x" << exemplar.height << " is not the tile map's "
                                  << map.exemplar_width << "x" << map.exemplar_height);
  FeatureImage out;
  out.width = map.width;
  out.height = map.height;
  out.dims = exemplar.dims;
  out.values = gather(map.source, exemplar.values, exemplar.dims);
  return out;
}

}  // namespace vkbtf::synth
