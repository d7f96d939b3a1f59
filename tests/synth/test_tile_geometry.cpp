// Tile geometry (docs/design.md §5): validation, quadrant coordinates, bands tapering to the corner.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <set>

#include "core/error.hpp"
#include "synth/tile_geometry.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

TEST_CASE("synth geometry: bad sizes are rejected with the sizes named", "[synth]") {
  CHECK_THROWS_WITH(TileGeometry(48, 4, 128, 128), Catch::Contains("tile size 48 is not a power of two"));
  CHECK_THROWS_WITH(TileGeometry(2, 0, 128, 128), Catch::Contains("tile size 2"));
  CHECK_THROWS_WITH(TileGeometry(64, 8, 63, 128),
                    Catch::Contains("exemplar of 63x128 cannot hold") && Catch::Contains("64x64"));
  CHECK_THROWS_WITH(TileGeometry(64, 16, 128, 128), Catch::Contains("overlap 16") && Catch::Contains("T/4 = 16"));
  CHECK_THROWS_WITH(TileGeometry(64, -1, 128, 128), Catch::Contains("overlap -1"));
  CHECK_NOTHROW(TileGeometry(64, 15, 64, 64));
}

TEST_CASE("synth geometry: tile indices and colours are a bijection", "[synth]") {
  std::set<int> seen;
  for (int i = 0; i < kTileCount; ++i) {
    const TileColours c = tile_colours(i);
    CHECK(tile_index(c) == i);
    seen.insert(((c.north * 2 + c.east) * 2 + c.south) * 2 + c.west);
  }
  CHECK(seen.size() == 16);
}

TEST_CASE("synth geometry: quadrants cover the tile once and the band tapers to the corner", "[synth]") {
  const TileGeometry g(16, 3, 40, 40);
  const int h = g.half();
  std::set<std::pair<int, int>> covered;
  for (Quadrant q : kQuadrants)
    for (int b = 0; b < h; ++b)
      for (int a = 0; a < h; ++a) {
        const Texel p = g.tile_texel(q, {a, b});
        CHECK(g.quadrant_of(p) == q);
        CHECK(g.local_of(p) == LocalTexel{a, b});
        covered.insert({p.x, p.y});
        // Distance to the quadrant's horizontal edge falls with b, to its vertical edge with a.
        const int to_h = horizontal_edge(q) == Edge::north ? p.y : 15 - p.y;
        const int to_v = vertical_edge(q) == Edge::east ? 15 - p.x : p.x;
        CHECK(to_h == h - 1 - b);
        CHECK(to_v == h - 1 - a);
      }
  CHECK(covered.size() == 256);
  CHECK(g.tile_texel(Quadrant::north_east, {h - 1, h - 1}) == Texel{15, 0});
  CHECK(g.tile_texel(Quadrant::south_west, {0, 0}) == Texel{7, 8});
  std::size_t band_count = 0;
  for (int b = 0; b < h; ++b)
    for (int a = 0; a < h; ++a) {
      const LocalTexel l{a, b};
      if (a == b) CHECK(g.in_band(l));
      if (std::abs(a - b) > 3) CHECK_FALSE(g.in_band(l));
      CHECK(g.in_band(l) == g.in_band({b, a}));
      if (a == h - 1 || b == h - 1) CHECK(g.in_band(l) == (a == b));  // edge texels: only the corner
      band_count += g.in_band(l);
    }
  CHECK(band_count == g.band().size());
  CHECK(g.band_half_width({0, 0}) == 3);
  CHECK(g.band_half_width({6, 5}) == 1);
}

TEST_CASE("synth geometry: a diamond is one contiguous patch across its edge", "[synth]") {
  const TileGeometry g(8, 1, 20, 20);
  // Tile below the edge (N) row 0 and tile above (S) row T-1 are adjacent rows of the patch.
  for (int x = 0; x < 8; ++x) {
    const Texel n = g.diamond_offset(Edge::north, {x, 0});
    const Texel s = g.diamond_offset(Edge::south, {x, 7});
    CHECK(n.x == s.x);
    CHECK(n.y == s.y + 1);
    const Texel w = g.diamond_offset(Edge::west, {0, x});
    const Texel e = g.diamond_offset(Edge::east, {7, x});
    CHECK(w.y == e.y);
    CHECK(w.x == e.x + 1);
  }
  CHECK(g.centre_valid({4, 4}));
  CHECK(g.centre_valid({16, 16}));
  CHECK_FALSE(g.centre_valid({3, 10}));
  CHECK_FALSE(g.centre_valid({10, 17}));
}
