// `vkbtf render` end to end: texture space at a sampled direction written as EXR equals the
// decompressed image; a mesh render as PNG and EXR; bad arguments exit 2, bad inputs exit 1 with
// the path named and no output left.
#include <catch2/catch.hpp>

#include <cmath>

#include "compress/compressed_file.hpp"
#include "io/image_io.hpp"
#include "render/render_test_support.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

TEST_CASE("cli render: texture space at a sampled direction writes the decompressed image", "[cli][render][gpu]") {
  test::ScratchDir dir("cli-render-ts");
  const auto mat = test::make_compressed_material(dir / "m.exr", "pebbles", 16, test13(), 4, Storage::Half);
  const fs::path out = dir / "ts.exr";
  const auto r = run_cli({"--quiet", "render", "--material", mat.string(), "--texture-space", "--view", "30,60",
                          "--light", "60,120", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const CompressedBtf file(mat);
  std::size_t v = 0, l = 0;
  for (std::size_t i = 0; i < file.info().views.size(); ++i) {
    if (file.info().views[i].theta_deg == 30 && file.info().views[i].phi_deg == 60) v = i;
    if (file.info().lights[i].theta_deg == 60 && file.info().lights[i].phi_deg == 120) l = i;
  }
  REQUIRE(v != 0);
  REQUIRE(l != 0);
  const Image got = read_image_file(out);
  const Image want = file.reconstruct(v, l);
  REQUIRE(got.width == 16);
  CHECK(test::max_abs_difference(got, want) <= 2e-3 * std::max(1e-3, test::mean_value(want)) + 1e-4);
}

TEST_CASE("cli render: a built-in mesh under two lights as PNG and EXR", "[cli][render][gpu]") {
  test::ScratchDir dir("cli-render-mesh");
  const auto mat = test::make_compressed_material(dir / "m.exr", "knit", 16, test13(), 4, Storage::Half);
  for (const std::string name : {"a.png", "a.exr"}) {
    const fs::path out = dir / name;
    const auto r =
        run_cli({"--quiet",    "render",   "--material",  mat.string(), "--mesh",    "builtin:sphere", "--size",
                 "64x48",      "--camera", "20,30,3.5",   "--light",    "dir:40,50", "--light",        "point:2,2,1,4",
                 "--uv-scale", "2",        "--uv-rotate", "30",         "--out",     out.string()});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const Image img = read_image_file(out);
    REQUIRE(img.width == 64);
    REQUIRE(img.height == 48);
    // The sphere covers the centre and is lit; the corners are background: linear 0 in EXR (whose
    // alpha is the coverage), the neutral grey (linear 0.18) in PNG.
    CHECK(img.at(32, 24)[0] + img.at(32, 24)[1] + img.at(32, 24)[2] > 0.0f);
    CHECK(img.at(0, 0)[0] == Approx(name == "a.png" ? 0.18f : 0.0f).margin(0.005));
  }
}

TEST_CASE("cli render: --shading forward and deferred write the same image", "[cli][render][gpu]") {
  test::ScratchDir dir("cli-render-shading");
  const auto mat = test::make_compressed_material(dir / "m.exr", "leather", 16, test13(), 3, Storage::Half);
  std::vector<Image> images;
  for (const std::string shading : {"forward", "deferred"}) {
    const fs::path out = dir / (shading + ".exr");
    const auto r =
        run_cli({"--quiet",    "render",   "--material", mat.string(), "--mesh",    "builtin:plane", "--size",
                 "48x40",      "--camera", "-90,70,2.5", "--light",    "dir:40,50", "--light",       "point:1,2,1,3",
                 "--uv-scale", "0.5",      "--shading",  shading,      "--out",     out.string()});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    images.push_back(read_image_file(out));
  }
  REQUIRE(test::mean_value(images[0]) > 1e-3);
  CHECK(test::max_abs_difference(images[0], images[1]) <= 1e-5 * test::mean_value(images[0]));
  CHECK(run_cli({"render", "--material", mat.string(), "--shading", "later", "--out", (dir / "x.exr").string()})
            .exit_code == 2);
  CHECK_FALSE(fs::exists(dir / "x.exr"));
}

TEST_CASE("cli render: bad arguments and inputs", "[cli][render]") {
  test::ScratchDir dir("cli-render-bad");
  const std::string out = (dir / "x.png").string();
  CHECK(run_cli({"render", "--material", "m.exr", "--size", "0x10", "--out", out}).exit_code == 2);
  CHECK(run_cli({"render", "--material", "m.exr", "--size", "64", "--out", out}).exit_code == 2);
  CHECK(run_cli({"render", "--material", "m.exr", "--light", "spot:1,2", "--out", out}).exit_code == 2);
  CHECK(run_cli({"render", "--material", "m.exr", "--camera", "1,2,3,4", "--out", out}).exit_code == 2);
  CHECK(run_cli({"render", "--material", "m.exr", "--camera", "1", "--out", out}).exit_code == 2);
  const auto missing = run_cli({"render", "--material", (dir / "none.exr").string(), "--out", out});
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("none.exr") != std::string::npos);
  // A file of the wrong kind: a plain EXR image.
  Image plain(4, 4, 0.5f);
  write_exr(dir / "plain.exr", plain);
  const auto wrong = run_cli({"render", "--material", (dir / "plain.exr").string(), "--out", out});
  CHECK(wrong.exit_code == 1);
  CHECK(wrong.err.find("plain.exr") != std::string::npos);
  CHECK(wrong.err.find("compressed") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}
