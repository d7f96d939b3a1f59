// Tile assembly and the Wei atlas (docs/design.md §5): neighbouring tiles agree across every edge,
// edge texels are the diamonds', the packing is a bijection and toroidal, layers gather exactly.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <set>

#include "core/error.hpp"
#include "synth/tile_set.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

FeatureImage random_features(int w, int h, int dims, unsigned seed) {
  FeatureImage f{w, h, dims, std::vector<float>(static_cast<std::size_t>(w) * h * dims)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (auto& v : f.values) v = uni(rng);
  return f;
}

std::uint32_t texel_index(Texel centre, int dx, int dy, int width) {
  return static_cast<std::uint32_t>((centre.y + dy) * width + centre.x + dx);
}

}  // namespace

TEST_CASE("synth atlas: Wei's f and the packing are a bijection and toroidal", "[synth]") {
  CHECK(wei_index(0, 0) == 0);
  CHECK(wei_index(0, 1) == 1);
  CHECK(wei_index(1, 1) == 2);
  CHECK(wei_index(1, 0) == 3);
  // f over three colours is a bijection onto 0..8 as well.
  std::set<int> three;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) three.insert(wei_index(a, b));
  CHECK(three == std::set<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  std::set<std::pair<int, int>> cells;
  for (int i = 0; i < kTileCount; ++i) {
    const Texel cell = atlas_cell(tile_colours(i));
    cells.insert({cell.x, cell.y});
    CHECK(atlas_tile(cell.x, cell.y) == tile_colours(i));
  }
  CHECK(cells.size() == 16);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      const TileColours here = atlas_tile(col, row);
      CHECK(atlas_tile((col + 1) % 4, row).west == here.east);
      CHECK(atlas_tile(col, (row + 1) % 4).north == here.south);
    }
}

TEST_CASE("synth atlas: neighbouring tiles agree across every edge, bit for bit", "[synth]") {
  const int W = 44, H = 40, T = 16;
  const FeatureImage f = random_features(W, H, 5, 21);
  TileSetSettings settings;
  settings.tile_size = T;
  settings.overlap = 3;
  settings.search = {0.5, 8, 5};
  const TileSynthesis set = build_tile_set(f, settings);
  const DiamondSet& d = set.search.diamonds;
  std::vector<std::vector<std::uint32_t>> src(kTileCount);
  for (int i = 0; i < kTileCount; ++i) src[i] = tile_sources(set.geometry, d, set.seams, tile_colours(i));
  auto at = [&](int tile, int x, int y) { return src[tile][static_cast<std::size_t>(y) * T + x]; };

  for (int i = 0; i < kTileCount; ++i) {
    const TileColours c = tile_colours(i);
    // Edge texels are the diamonds'; the corner texels belong to the horizontal (N/S) diamonds.
    for (int k = 0; k < T; ++k) {
      CHECK(at(i, k, 0) == texel_index(d.horizontal[c.north], k - T / 2, 0, W));
      CHECK(at(i, k, T - 1) == texel_index(d.horizontal[c.south], k - T / 2, -1, W));
      if (k == 0 || k == T - 1) continue;
      CHECK(at(i, 0, k) == texel_index(d.vertical[c.west], 0, k - T / 2, W));
      CHECK(at(i, T - 1, k) == texel_index(d.vertical[c.east], -1, k - T / 2, W));
    }
  }
  const FeatureImage atlas = gather(set.atlas, f);
  auto value = [&](int tile, int x, int y) {
    const Texel cell = atlas_cell(tile_colours(tile));
    return atlas.at(cell.x * T + x, cell.y * T + y);
  };
  int pairs = 0;
  for (int t1 = 0; t1 < kTileCount; ++t1)
    for (int t2 = 0; t2 < kTileCount; ++t2) {
      const TileColours a = tile_colours(t1), b = tile_colours(t2);
      if (a.east == b.west) {  // t2 right of t1: the two columns are adjacent exemplar columns
        ++pairs;
        for (int y = 1; y < T - 1; ++y) {
          CHECK(at(t2, 0, y) == at(t1, T - 1, y) + 1);
          const float* left = value(t1, T - 1, y);
          const float* right = value(t2, 0, y);
          CHECK(std::memcmp(left, f.values.data() + static_cast<std::size_t>(at(t1, T - 1, y)) * f.dims, 5 * 4) == 0);
          CHECK(std::memcmp(right, f.values.data() + static_cast<std::size_t>(at(t1, T - 1, y) + 1) * f.dims, 5 * 4) ==
                0);
          // The same strip whatever the other colours are.
          const TileColours a0{0, a.east, 0, 0}, b0{0, 0, 0, b.west};
          CHECK(std::memcmp(left, value(tile_index(a0), T - 1, y), 5 * 4) == 0);
          CHECK(std::memcmp(right, value(tile_index(b0), 0, y), 5 * 4) == 0);
        }
      }
      if (a.south == b.north) {  // t2 below t1: adjacent exemplar rows, corners included
        ++pairs;
        for (int x = 0; x < T; ++x) {
          CHECK(at(t2, x, 0) == at(t1, x, T - 1) + static_cast<std::uint32_t>(W));
          const TileColours a0{0, 0, a.south, 0}, b0{b.north, 0, 0, 0};
          CHECK(std::memcmp(value(t1, x, T - 1), value(tile_index(a0), x, T - 1), 5 * 4) == 0);
          CHECK(std::memcmp(value(t2, x, 0), value(tile_index(b0), x, 0), 5 * 4) == 0);
        }
      }
    }
  CHECK(pairs == 2 * 128);
  // The atlas holds each tile at its Wei cell, and the seam mask marks 16 · 4 paths.
  for (int i = 0; i < kTileCount; ++i) {
    const Texel cell = atlas_cell(tile_colours(i));
    for (int y = 0; y < T; ++y)
      for (int x = 0; x < T; ++x) CHECK(set.atlas.at(cell.x * T + x, cell.y * T + y) == at(i, x, y));
  }
  std::size_t seam_texels = 0, expected = 0;
  for (unsigned char s : set.atlas.seam) seam_texels += s;
  for (int i = 0; i < kTileCount; ++i)
    for (Quadrant q : kQuadrants) {
      const TileColours c = tile_colours(i);
      expected += set.seams[overlap_index(q, c.colour(horizontal_edge(q)), c.colour(vertical_edge(q)))].path.size();
    }
  CHECK(seam_texels == expected);
}

TEST_CASE("synth atlas: any layer gathers through the map, bad layers are rejected", "[synth]") {
  const std::vector<float> layer{0, 1, 10, 11, 20, 21};  // 3 texels of 2 channels
  const std::vector<std::uint32_t> source{2, 0, 1, 2};
  CHECK(gather(source, layer, 2) == std::vector<float>{20, 21, 0, 1, 10, 11, 20, 21});
  CHECK_THROWS_WITH(gather(source, layer, 4), Catch::Contains("not a whole number"));
  const std::vector<std::uint32_t> outside{3};
  CHECK_THROWS_WITH(gather(outside, layer, 2), Catch::Contains("outside a layer of 3"));
  const FeatureImage small = random_features(12, 20, 1, 1);
  TileSetSettings settings;
  settings.tile_size = 16;
  settings.overlap = 2;
  CHECK_THROWS_WITH(build_tile_set(small, settings), Catch::Contains("exemplar of 12x20 cannot hold"));
}

TEST_CASE("synth atlas: the tile set is deterministic per seed", "[synth]") {
  const FeatureImage f = random_features(40, 40, 3, 4);
  TileSetSettings settings;
  settings.tile_size = 16;
  settings.overlap = 2;
  settings.search = {0.3, 12, 8};
  const TileSynthesis a = build_tile_set(f, settings);
  const TileSynthesis b = build_tile_set(f, settings);
  CHECK(a.search.diamonds == b.search.diamonds);
  CHECK(a.atlas.source == b.atlas.source);
  CHECK(a.atlas.seam == b.atlas.seam);
  settings.search.seed = 9;
  const TileSynthesis c = build_tile_set(f, settings);
  CHECK_FALSE(c.atlas.source == a.atlas.source);
  for (int k = 0; k < kOverlapCount; ++k) CHECK(a.seams[k].cost == b.seams[k].cost);
}
