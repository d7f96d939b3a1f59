// Tilings (docs/design.md §5): hashed and scanline tilings only put legal neighbours side by side, are
// deterministic per seed, and a materialised texel is the atlas texel of its tile.
#include <catch2/catch.hpp>

#include <set>

#include "core/error.hpp"
#include "synth/atlas.hpp"
#include "synth/tiling.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

TEST_CASE("synth tiling: hashed tiles are legal neighbours everywhere, negative coordinates too", "[synth]") {
  std::set<int> used;
  int differ = 0;
  for (int j = -20; j < 20; ++j)
    for (int i = -20; i < 20; ++i) {
      const TileColours c = hashed_tile(i, j, 3);
      used.insert(tile_index(c));
      CHECK(hashed_tile(i + 1, j, 3).west == c.east);
      CHECK(hashed_tile(i, j + 1, 3).north == c.south);
      CHECK(hashed_tile(i, j, 3) == c);  // no stored state: the same answer every time
      differ += !(hashed_tile(i, j, 4) == c);
    }
  CHECK(used.size() == 16);  // all 16 tiles appear in 1600 draws
  CHECK(differ > 1000);      // another seed gives another tiling (1/16 agree by chance)
  // Far from the origin too (an infinite plane).
  const std::int32_t far = std::int32_t{1} << 30;
  CHECK(hashed_tile(far, -far, 9).east == hashed_tile(far + 1, -far, 9).west);
  CHECK(hashed_tile(-far, far, 9).south == hashed_tile(-far, far + 1, 9).north);
  // The documented formula, evaluated by hand for one edge (MurmurHash3 finaliser of 0x68 ^ 0).
  CHECK(fmix32(0) == 0);
  CHECK(fmix32(1) == 0x514e28b7u);
  const std::uint32_t h = fmix32(fmix32(fmix32(7u ^ 0x68u) ^ 5u) ^ static_cast<std::uint32_t>(-3));
  CHECK(hashed_horizontal_edge(5, -3, 7) == static_cast<int>(h >> 31));
}

TEST_CASE("synth tiling: scanline tiling uses the 8-tile subset with legal neighbours", "[synth]") {
  std::set<int> subset;
  for (int i = 0; i < kTileCount; ++i)
    if (in_scanline_subset(tile_colours(i))) subset.insert(i);
  CHECK(subset.size() == 8);
  for (int n = 0; n < 2; ++n)
    for (int w = 0; w < 2; ++w) {
      int matching = 0;
      for (int i : subset) matching += tile_colours(i).north == n && tile_colours(i).west == w;
      CHECK(matching == 2);
    }
  const int columns = 13, rows = 9;
  const auto tiles = scanline_tiling(columns, rows, 5);
  std::set<int> used;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      const TileColours c = tiles[j * columns + i];
      CHECK(in_scanline_subset(c));
      used.insert(tile_index(c));
      if (i + 1 < columns) CHECK(tiles[j * columns + i + 1].west == c.east);
      if (j + 1 < rows) CHECK(tiles[(j + 1) * columns + i].north == c.south);
    }
  CHECK(used == subset);
  CHECK(scanline_tiling(columns, rows, 5) == tiles);
  CHECK_FALSE(scanline_tiling(columns, rows, 6) == tiles);
}

TEST_CASE("synth tiling: a materialised texel is the atlas texel of its hashed tile", "[synth]") {
  const int T = 8, W = 37, H = 29;
  // An atlas layer whose value names the atlas texel: x + 1000 y, and a second channel.
  std::vector<float> atlas(static_cast<std::size_t>(4 * T) * 4 * T * 2);
  for (int y = 0; y < 4 * T; ++y)
    for (int x = 0; x < 4 * T; ++x) {
      atlas[(y * 4 * T + x) * 2] = static_cast<float>(x + 1000 * y);
      atlas[(y * 4 * T + x) * 2 + 1] = -1.0f;
    }
  for (TilingMethod method : {TilingMethod::hashed, TilingMethod::scanline}) {
    const auto out = materialise(atlas, 2, T, W, H, 11, method);
    REQUIRE(out.size() == static_cast<std::size_t>(W) * H * 2);
    CHECK(materialise(atlas, 2, T, W, H, 11, method) == out);
    CHECK_FALSE(materialise(atlas, 2, T, W, H, 12, method) == out);
    const auto scan = scanline_tiling((W + T - 1) / T, (H + T - 1) / T, 11);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const TileColours tile =
            method == TilingMethod::hashed ? hashed_tile(x / T, y / T, 11) : scan[(y / T) * ((W + T - 1) / T) + x / T];
        const Texel cell = atlas_cell(tile);
        CHECK(out[(static_cast<std::size_t>(y) * W + x) * 2] ==
              static_cast<float>(cell.x * T + x % T + 1000 * (cell.y * T + y % T)));
        CHECK(out[(static_cast<std::size_t>(y) * W + x) * 2 + 1] == -1.0f);
      }
  }
  CHECK_THROWS_WITH(materialise(atlas, 2, 16, W, H, 1), Catch::Contains("is not 4T x 4T"));
  const std::vector<std::uint32_t> tiling{0, 2}, source{7, 8, 9};
  CHECK(compose(tiling, source) == std::vector<std::uint32_t>{7, 9});
}
