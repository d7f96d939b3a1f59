// `vkbtf info`: the device report and a BTF summary; bad paths are exit-1 errors naming the path.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support.hpp"
#include "synth/tileset_file.hpp"
#include "vkbtf_version.hpp"

using vkbtf::test::run_cli;

namespace {

// A tile set of T = 4 (16 x 16 atlas), 1 view x 2 lights, C = 1, float storage, seed 7.
void write_small_tile_set(const std::filesystem::path& out, double texel_size_mm) {
  using namespace vkbtf;
  synth::TileSetHeader h;
  h.tile_size = 4;
  h.overlap = 0;
  h.epsilon = 0.25;
  h.seed = 7;
  h.diamonds.horizontal = {synth::Texel{2, 2}, synth::Texel{3, 4}};
  h.diamonds.vertical = {synth::Texel{4, 3}, synth::Texel{2, 4}};
  h.exemplar_width = h.exemplar_height = 6;
  h.views = DirectionSet("one", {{0, 0}});
  h.lights = DirectionSet("two", {{0, 0}, {45, 90}});
  h.components = 1;
  h.storage = Storage::Float;
  h.source = "exemplar.exr";
  h.source_btf = "exemplar.btf";
  h.texel_size_mm = texel_size_mm;
  h.settings = "{\"tile_size\": 4}";
  h.weights = {0.5f, -0.5f};
  h.eigenvalues = {1.0, 0.0};
  h.dropped = {0};
  synth::AtlasLayers layers;
  layers.mean.assign(16 * 16 * 3, 0.5f);
  layers.eigen.assign(16 * 16 * 3, 0.25f);
  synth::TileSetWriter w(out, h);
  w.write_view(0, layers);
  (void)w.commit();
}

}  // namespace

TEST_CASE("cli info: --device names the device and the limits the engine relies on", "[cli][gpu]") {
  const auto r = run_cli({"info", "--device"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("device:") && Catch::Contains("apiVersion: 1.3") &&
                        Catch::Contains("maxImageArrayLayers") && Catch::Contains("maxTexelBufferElements"));
}

TEST_CASE("cli info: a missing file is an exit-1 error that names it", "[cli]") {
  vkbtf::test::ScratchDir dir("info");
  const auto missing = (dir / "nothing-here.btf").string();
  const auto r = run_cli({"info", missing});
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(missing));
}

TEST_CASE("cli info: a tile set is described (tiles, colours, atlas, components, directions, seed, texel size, sizes)",
          "[cli][synth]") {
  vkbtf::test::ScratchDir dir("info-tiles");
  const auto tiles = dir / "tiles.exr";
  write_small_tile_set(tiles, 0.25);
  const auto r = run_cli({"info", tiles.string()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto bytes = std::filesystem::file_size(tiles);
  CHECK_THAT(r.out,
             Catch::Contains(tiles.string() + ": vkbtf tile set, format version " +
                             std::to_string(vkbtf::kTileSetFormatVersion) + ", tile hash version " +
                             std::to_string(vkbtf::synth::kTileHashVersion)) &&
                 Catch::Contains("T = 4, overlap 0, 2 colours per edge (16 Wang tiles), epsilon 0.25, seed 7") &&
                 Catch::Contains("atlas       16 x 16 texels, 1 views (one) x 2 lights (two)") &&
                 Catch::Contains("components  1, storage float") &&
                 Catch::Contains("6144 of atlas layers (1 views x 2 layers x 3072), file " + std::to_string(bytes)) &&
                 Catch::Contains(
                     "exemplar    6 x 6 texels; diamonds (x, y): horizontal (2, 2) (3, 4), vertical (4, 3) (2, 4)") &&
                 Catch::Contains("texel size  0.25 mm (atlas side 4 mm)") &&
                 Catch::Contains("source      exemplar.exr") && Catch::Contains("source BTF  exemplar.btf") &&
                 Catch::Contains("settings    {\"tile_size\": 4}"));
  const auto unknown = dir / "unknown.exr";
  write_small_tile_set(unknown, 0.0);
  const auto u = run_cli({"info", unknown.string()});
  REQUIRE(u.exit_code == 0);
  CHECK_THAT(u.out, Catch::Contains("texel size  unknown"));
}
