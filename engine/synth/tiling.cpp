// Hashed and scanline tilings, and materialising them from the Wei atlas.
#include "synth/tiling.hpp"

#include "core/error.hpp"
#include "synth/atlas.hpp"
#include "synth/random.hpp"

namespace vkbtf::synth {

std::uint32_t fmix32(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

namespace {

int edge_colour(std::uint32_t kind, std::int32_t i, std::int32_t j, std::uint64_t seed) {
  const auto seed32 = static_cast<std::uint32_t>(seed) ^ static_cast<std::uint32_t>(seed >> 32);
  const std::uint32_t h =
      fmix32(fmix32(fmix32(seed32 ^ kind) ^ static_cast<std::uint32_t>(i)) ^ static_cast<std::uint32_t>(j));
  return static_cast<int>(h >> 31);
}

}  // namespace

int hashed_horizontal_edge(std::int32_t i, std::int32_t j, std::uint64_t seed) {
  return edge_colour(0x68u, i, j, seed);
}

int hashed_vertical_edge(std::int32_t i, std::int32_t j, std::uint64_t seed) { return edge_colour(0x76u, i, j, seed); }

TileColours hashed_tile(std::int32_t column, std::int32_t row, std::uint64_t seed) {
  TileColours c;
  c.north = hashed_horizontal_edge(column, row, seed);
  c.south = hashed_horizontal_edge(column, row + 1, seed);
  c.west = hashed_vertical_edge(column, row, seed);
  c.east = hashed_vertical_edge(column + 1, row, seed);
  return c;
}

bool in_scanline_subset(TileColours c) { return (c.east ^ c.south) == (c.north ^ c.west); }

std::vector<TileColours> scanline_tiling(int columns, int rows, std::uint64_t seed) {
  VKBTF_CHECK(columns > 0 && rows > 0, "scanline tiling of " << columns << "x" << rows << " tiles is empty");
  SplitMix64 rng(hash_ints(seed, 0x7363616e));  // "scan"
  std::vector<TileColours> tiles(static_cast<std::size_t>(columns) * rows);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      TileColours c;
      c.north =
          j == 0 ? static_cast<int>(rng.next() >> 63) : tiles[static_cast<std::size_t>(j - 1) * columns + i].south;
      c.west = i == 0 ? static_cast<int>(rng.next() >> 63) : tiles[static_cast<std::size_t>(j) * columns + i - 1].east;
      c.east = static_cast<int>(rng.next() >> 63);
      c.south = c.east ^ c.north ^ c.west;
      tiles[static_cast<std::size_t>(j) * columns + i] = c;
    }
  return tiles;
}

std::vector<std::uint32_t> tiling_atlas_map(int tile_size, int width, int height, std::uint64_t seed,
                                            TilingMethod method) {
  VKBTF_CHECK(tile_size >= 1 && width > 0 && height > 0,
              "tiling of " << width << "x" << height << " texels with tiles of " << tile_size << " is empty");
  const int t = tile_size;
  const int columns = (width + t - 1) / t, rows = (height + t - 1) / t;
  std::vector<TileColours> tiles;
  if (method == TilingMethod::scanline) {
    tiles = scanline_tiling(columns, rows, seed);
  } else {
    tiles.resize(static_cast<std::size_t>(columns) * rows);
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) tiles[static_cast<std::size_t>(j) * columns + i] = hashed_tile(i, j, seed);
  }
  const std::size_t atlas_width = static_cast<std::size_t>(4) * t;
  std::vector<std::uint32_t> map(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Texel cell = atlas_cell(tiles[static_cast<std::size_t>(y / t) * columns + x / t]);
      map[static_cast<std::size_t>(y) * width + x] =
          static_cast<std::uint32_t>((cell.y * t + y % t) * atlas_width + cell.x * t + x % t);
    }
  return map;
}

std::vector<float> materialise(std::span<const float> atlas_layer, int channels, int tile_size, int width, int height,
                               std::uint64_t seed, TilingMethod method) {
  const std::size_t atlas_texels = static_cast<std::size_t>(16) * tile_size * tile_size;
  VKBTF_CHECK(channels > 0 && atlas_layer.size() == atlas_texels * channels,
              "materialise: atlas layer of " << atlas_layer.size() << " floats is not 4T x 4T = " << atlas_texels
                                             << " texels of " << channels << " channels (T = " << tile_size << ")");
  return gather(tiling_atlas_map(tile_size, width, height, seed, method), atlas_layer, channels);
}

std::vector<std::uint32_t> compose(std::span<const std::uint32_t> tiling_map,
                                   std::span<const std::uint32_t> atlas_source) {
  std::vector<std::uint32_t> out(tiling_map.size());
  for (std::size_t i = 0; i < tiling_map.size(); ++i) {
    VKBTF_CHECK(tiling_map[i] < atlas_source.size(),
                "compose: atlas texel " << tiling_map[i] << " outside an atlas of " << atlas_source.size());
    out[i] = atlas_source[tiling_map[i]];
  }
  return out;
}

}  // namespace vkbtf::synth
