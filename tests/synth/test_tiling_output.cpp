// Materialised tilings of a tile set: every texel of the written compressed file is the atlas texel
// of its hashed tile (every view and layer), the weights are the tile set's, and evaluate_tiling at
// one direction pair equals the file's decompression there, bit for bit.
#include <catch2/catch.hpp>

#include <cstring>

#include "compress/compressed_file.hpp"
#include "synth/atlas.hpp"
#include "synth/tiling.hpp"
#include "synth/tiling_output.hpp"
#include "synth_files.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

TEST_CASE("synth tiling output: materialised texels are the atlas texels of their hashed tiles", "[synth]") {
  const auto input = test::compressed_material("leather");
  test::ScratchDir dir("tiling-output");
  const auto tiles_path = dir / "tiles.exr";
  (void)synthesize_tile_set(input, tiles_path, test::small_synthesis());
  const TileSet tiles(tiles_path);
  const int W = 72, H = 40, T = tiles.tile_size(), A = tiles.atlas_size();  // not multiples of T
  const std::uint64_t seed = 77;
  const auto out = dir / "tiled.exr";
  const std::size_t bytes = write_tiling(tiles, W, H, seed, out);
  CHECK(bytes > 0);
  const CompressedBtf file(out);
  CHECK(file.info().width == W);
  CHECK(file.info().height == H);
  CHECK(file.info().views == tiles.header().views);
  CHECK(file.info().lights == tiles.header().lights);
  CHECK(file.components() == tiles.components());
  CHECK(file.storage() == tiles.header().storage);
  CHECK(file.weights() == tiles.header().weights);
  std::size_t differing = 0, compared = 0;
  for (std::size_t v = 0; v < tiles.view_count(); ++v) {
    const AtlasLayers atlas = tiles.read_view(v);
    const CompressedBtf::ViewBasis basis = file.read_view(v);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const Texel cell = atlas_cell(hashed_tile(x / T, y / T, seed));
        const std::size_t a = (static_cast<std::size_t>(cell.y * T + y % T) * A + cell.x * T + x % T) * 3;
        for (int layer = 0; layer <= tiles.components(); ++layer) {
          const float* got =
              layer == 0 ? basis.mean.at(x, y) : basis.eigen[static_cast<std::size_t>(layer - 1)].at(x, y);
          const float* want =
              layer == 0 ? &atlas.mean[a] : &atlas.eigen[static_cast<std::size_t>(layer - 1) * atlas.mean.size() + a];
          differing += std::memcmp(got, want, 3 * sizeof(float)) != 0;
          ++compared;
        }
      }
  }
  CHECK(compared == tiles.view_count() * W * H * (tiles.components() + 1));
  CHECK(differing == 0);

  // evaluate_tiling: the same images without materialising every view.
  for (const auto& [v, l] : {std::pair<std::size_t, std::size_t>{0, 0}, {3, 7}, {12, 12}}) {
    const Image one = evaluate_tiling(tiles, W, H, seed, v, l);
    const Image full = file.reconstruct(v, l);
    REQUIRE(one.rgb.size() == full.rgb.size());
    CHECK(std::memcmp(one.rgb.data(), full.rgb.data(), one.rgb.size() * sizeof(float)) == 0);
  }
  CHECK_THROWS_WITH(evaluate_tiling(tiles, W, H, seed, 13, 0), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(write_tiling(tiles, 0, 5, seed, dir / "empty.exr"), Catch::Contains("out of range"));
  CHECK_FALSE(std::filesystem::exists(dir / "empty.exr"));
}
