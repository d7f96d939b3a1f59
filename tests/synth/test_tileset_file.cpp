// The tile-set file: written by synthesize_tile_set and read back exactly, validated (truncated,
// wrong kind, not EXR); on the file read back, every tile's edge texels are its diamonds' exemplar
// texels in every view and layer, so legal neighbours agree across each shared edge.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "compress/compressed_file.hpp"
#include "core/error.hpp"
#include "synth/atlas.hpp"
#include "synth/tileset_file.hpp"
#include "synth_files.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

TEST_CASE("synth tile-set file: header round trip, weights copied, validation", "[synth]") {
  const auto input = test::compressed_material("leather");
  test::ScratchDir dir("tileset-file");
  const auto out = dir / "tiles.exr";
  SynthesizeOptions o = test::small_synthesis();
  const SynthesisReport report = synthesize_tile_set(input, out, o);
  const CompressedBtf exemplar(input);
  const TileSet tiles(out);
  const TileSetHeader& h = tiles.header();
  CHECK(tiles.format_version() == 1);
  CHECK(h.tile_size == 16);
  CHECK(h.atlas_size() == 64);
  CHECK(h.overlap == 2);
  CHECK(h.epsilon == report.epsilon);  // the ε used: automatic, as small_synthesis gives none
  CHECK(report.epsilon_auto);
  CHECK(h.epsilon > 0);
  CHECK(h.colours == 2);
  CHECK(h.hash_version == kTileHashVersion);
  CHECK(h.seed == 3);
  CHECK(h.exemplar_width == 64);
  CHECK(h.views == exemplar.info().views);
  CHECK(h.lights == exemplar.info().lights);
  CHECK(h.components == 5);
  CHECK(h.storage == Storage::Half);
  CHECK(h.source == input.string());
  CHECK(h.source_btf == exemplar.info().source);
  CHECK(h.weights == exemplar.weights());
  for (std::size_t v = 0; v < tiles.view_count(); ++v) {
    const std::vector<double> ev = exemplar.eigenvalues(v);
    for (std::size_t j = 0; j < ev.size(); ++j)
      CHECK(h.eigenvalues[v * ev.size() + j] == static_cast<double>(static_cast<float>(ev[j])));
    CHECK(h.dropped[v] == exemplar.dropped(v));
  }
  const std::array<int, 8> dm{h.diamonds.horizontal[0].x, h.diamonds.horizontal[0].y, h.diamonds.horizontal[1].x,
                              h.diamonds.horizontal[1].y, h.diamonds.vertical[0].x,   h.diamonds.vertical[0].y,
                              h.diamonds.vertical[1].x,   h.diamonds.vertical[1].y};
  CHECK(dm == report.diamonds);

  SECTION("wrong kind and not EXR") {
    CHECK_THROWS_WITH(TileSet(input), Catch::Contains(input.string() + ": is a compressed BTF, not a tile set"));
    CHECK_THROWS_WITH(CompressedBtf(out), Catch::Contains("not a compressed BTF"));
    CHECK_THROWS_WITH(synthesize_tile_set(out, dir / "again.exr", o),
                      Catch::Contains(out.string() + ": is a tile set, not a compressed BTF"));
    CHECK_FALSE(std::filesystem::exists(dir / "again.exr"));
    test::write_bytes(dir / "junk.exr", {1, 2, 3, 4, 5, 6, 7, 8});
    CHECK_THROWS_WITH(TileSet(dir / "junk.exr"), Catch::Contains("not an OpenEXR file"));
    CHECK_THROWS_WITH(TileSet(dir / "missing.exr"), Catch::Contains("does not exist"));
  }
  SECTION("truncated anywhere: an error naming the file, never a crash") {
    const std::vector<unsigned char> bytes = test::read_bytes(out);
    for (const double keep : {0.99, 0.8, 0.5, 0.1, 0.01}) {
      std::vector<unsigned char> cut(
          bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(keep * static_cast<double>(bytes.size())));
      const auto path = dir / "cut.exr";
      test::write_bytes(path, cut);
      INFO("kept " << keep);
      CHECK_THROWS_WITH(TileSet(path), Catch::StartsWith(path.string() + ":"));
    }
  }
}

TEST_CASE("synth tile-set file: edge texels are the diamonds' in every view and layer (file read back)", "[synth]") {
  const auto input = test::compressed_material("pebbles");
  test::ScratchDir dir("tileset-edges");
  const auto out = dir / "tiles.exr";
  SynthesizeOptions o = test::small_synthesis();
  o.feather = 2;  // feathering must leave the edges exact
  (void)synthesize_tile_set(input, out, o);
  const CompressedBtf exemplar(input);
  const TileSet tiles(out);
  const int T = tiles.tile_size(), A = tiles.atlas_size(), W = exemplar.info().width;
  const DiamondSet& d = tiles.header().diamonds;
  const int layers = tiles.components() + 1;
  std::size_t compared = 0, differing = 0, interior_blended = 0;
  for (std::size_t v = 0; v < tiles.view_count(); ++v) {
    const AtlasLayers atlas = tiles.read_view(v);
    const vkbtf::ViewPca pca = exemplar.read_view_pca(v);
    const std::size_t pa = atlas.mean.size(), pe = pca.mean.size();
    auto atlas_value = [&](int layer, int tile, int x, int y, int c) {
      const Texel cell = atlas_cell(tile_colours(tile));
      const std::size_t i = (static_cast<std::size_t>(cell.y * T + y) * A + cell.x * T + x) * 3 + c;
      return layer == 0 ? atlas.mean[i] : atlas.eigen[static_cast<std::size_t>(layer - 1) * pa + i];
    };
    auto exemplar_value = [&](int layer, Texel centre, int dx, int dy, int c) {
      const std::size_t i = (static_cast<std::size_t>(centre.y + dy) * W + centre.x + dx) * 3 + c;
      return layer == 0 ? pca.mean[i] : pca.eigen[static_cast<std::size_t>(layer - 1) * pe + i];
    };
    for (int tile = 0; tile < kTileCount; ++tile) {
      const TileColours tc = tile_colours(tile);
      for (int layer = 0; layer < layers; ++layer)
        for (int c = 0; c < 3; ++c)
          for (int k = 0; k < T; ++k) {
            auto same = [&](float a, float b) {
              ++compared;
              differing += std::memcmp(&a, &b, sizeof a) != 0;
            };
            same(atlas_value(layer, tile, k, 0, c), exemplar_value(layer, d.horizontal[tc.north], k - T / 2, 0, c));
            same(atlas_value(layer, tile, k, T - 1, c),
                 exemplar_value(layer, d.horizontal[tc.south], k - T / 2, -1, c));
            if (k == 0 || k == T - 1) continue;
            same(atlas_value(layer, tile, 0, k, c), exemplar_value(layer, d.vertical[tc.west], 0, k - T / 2, c));
            same(atlas_value(layer, tile, T - 1, k, c), exemplar_value(layer, d.vertical[tc.east], -1, k - T / 2, c));
          }
      // Feathering did act inside: the mean at the tile's centre texel (on every seam) is a blend.
      const float centre = atlas_value(0, tile, T / 2, T / 2 - 1, 0);
      const Texel nc = d.horizontal[tc.north];
      interior_blended += centre != exemplar_value(0, nc, 0, T / 2 - 1, 0);
    }
  }
  CHECK(compared == tiles.view_count() * kTileCount * layers * 3 * (4 * static_cast<std::size_t>(T) - 4));
  CHECK(differing == 0);
  CHECK(interior_blended > 0);
}

TEST_CASE("synth tile-set file: writer and reader round trip at float storage, bit for bit", "[synth]") {
  test::ScratchDir dir("tileset-float");
  TileSetHeader h;
  h.tile_size = 4;
  h.overlap = 0;
  h.epsilon = 0.25;
  h.seed = 0xfedcba9876543210ull;  // above 2^63: the seed is a decimal string
  h.diamonds.horizontal = {Texel{2, 2}, Texel{3, 4}};
  h.diamonds.vertical = {Texel{4, 3}, Texel{2, 4}};
  h.exemplar_width = 6;
  h.exemplar_height = 6;
  h.views = DirectionSet("two", {{0, 0}, {30, 90}});
  h.lights = DirectionSet("three", {{0, 0}, {45, 0}, {60, 180}});
  h.components = 2;
  h.storage = Storage::Float;
  h.source = "exemplar.exr";
  h.source_btf = "generated:leather";
  h.settings = "{}";
  for (int i = 0; i < 2 * 3 * 2; ++i) h.weights.push_back(0.1f * static_cast<float>(i) - 0.5f);
  h.eigenvalues = {3, 2, 0, 5, 1, 0};
  h.dropped = {0, 1};
  std::vector<AtlasLayers> views(2);
  const std::size_t p = 16 * 16 * 3;
  for (std::size_t v = 0; v < 2; ++v)
    for (std::size_t i = 0; i < p * 3; ++i) {
      const float x = std::sin(static_cast<float>(i * 7 + v * 13)) * 1.000123f;  // not half-representable
      (i < p ? views[v].mean : views[v].eigen).push_back(x);
    }
  const auto path = dir / "t.exr";
  {
    TileSetWriter w(path, h);
    w.write_view(1, views[1]);
    CHECK_THROWS_WITH(w.write_view(1, views[1]), Catch::Contains("written twice"));
    CHECK_THROWS_WITH(w.commit(), Catch::Contains("view 0 was never written"));
    w.write_view(0, views[0]);
    CHECK(w.commit() > 0);
  }
  const TileSet t(path);
  CHECK(t.seed() == h.seed);
  CHECK(t.header().diamonds == h.diamonds);
  CHECK(t.header().views == h.views);
  CHECK(t.header().lights == h.lights);
  CHECK(t.header().weights == h.weights);
  CHECK(t.header().eigenvalues == h.eigenvalues);
  CHECK(t.header().dropped == h.dropped);
  CHECK(t.header().source_btf == "generated:leather");
  CHECK(t.header().storage == Storage::Float);
  for (std::size_t v = 0; v < 2; ++v) {
    const AtlasLayers back = t.read_view(v);
    CHECK(back.mean == views[v].mean);
    CHECK(back.eigen == views[v].eigen);
  }
  // The atlas decompressed: m + β1·E1 + β2·E2 in float.
  const Image a = t.reconstruct_atlas(1, 2);
  const float b1 = h.weights[(1 * 3 + 2) * 2], b2 = h.weights[(1 * 3 + 2) * 2 + 1];
  CHECK(a.rgb[5] == views[1].mean[5] + b1 * views[1].eigen[5] + b2 * views[1].eigen[p + 5]);
  // Bad headers are refused before anything is written.
  TileSetHeader bad = h;
  bad.tile_size = 6;
  CHECK_THROWS_WITH(TileSetWriter(dir / "bad.exr", bad), Catch::Contains("not a power of two"));
  bad = h;
  bad.weights.pop_back();
  CHECK_THROWS_WITH(TileSetWriter(dir / "bad.exr", bad), Catch::Contains("do not match"));
  CHECK_FALSE(std::filesystem::exists(dir / "bad.exr"));
}
