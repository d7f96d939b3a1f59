// `vkbtf decompress TILES.exr --size WxH --view … --light …` evaluates the hashed tiling of a tile
// set at one direction pair: it equals decompressing the materialised `vkbtf tile` output there.
#include <catch2/catch.hpp>

#include "io/image_io.hpp"
#include "support.hpp"
#include "synth/synth_files.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

TEST_CASE("cli decompress --size: a tile set's tiling at one pair equals the materialised tiling", "[cli][synth]") {
  const fs::path input = test::compressed_material("pebbles");
  test::ScratchDir dir("cli-dec-tiles");
  const fs::path tiles = dir / "tiles.exr", tiled = dir / "tiled.exr";
  auto r = run_cli({"-q", "synthesize", input.string(), "--out", tiles.string(), "--tile-size", "16", "--overlap", "2",
                    "--tries", "8", "--backend", "cpu"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(
      run_cli({"-q", "tile", tiles.string(), "--size", "40x24", "--seed", "9", "--out", tiled.string()}).exit_code ==
      0);
  const fs::path a = dir / "a.exr", b = dir / "b.exr";
  r = run_cli({"decompress", tiles.string(), "--size", "40x24", "--seed", "9", "--view", "30,60", "--light", "60,0",
               "--out", a.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(
      run_cli({"decompress", tiled.string(), "--view", "30,60", "--light", "60,0", "--out", b.string()}).exit_code ==
      0);
  const Image ia = read_image_file(a), ib = read_image_file(b);
  CHECK(ia.width == 40);
  CHECK(ia.height == 24);
  CHECK(ia.rgb == ib.rgb);

  r = run_cli({"decompress", tiles.string(), "--view", "30,60", "--light", "60,0", "--out", (dir / "c.exr").string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("tiles.exr") && Catch::Contains("--size"));
  r = run_cli({"decompress", tiled.string(), "--size", "8x8", "--view", "30,60", "--light", "60,0", "--out",
               (dir / "d.exr").string()});
  CHECK(r.exit_code == 1);
  CHECK_FALSE(fs::exists(dir / "c.exr"));
  CHECK_FALSE(fs::exists(dir / "d.exr"));
}
