// `vkbtf generate-env` and `vkbtf render --env`: the procedural maps written as EXR; a sphere and
// a texture-space render lit by an environment alone (no default light: the report lists no
// light); a bad map refused with one error naming it, and no output written.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "io/image_io.hpp"
#include "render/environment.hpp"
#include "render/render_test_support.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

TEST_CASE("cli generate-env: sky and studio maps, bad names refused", "[cli]") {
  test::ScratchDir dir("cli-generate-env");
  for (const std::string kind : {"sky", "studio"}) {
    const auto r =
        run_cli({"generate-env", "--kind", kind, "--width", "64", "--out", (dir / (kind + ".exr")).string()});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const render::EnvironmentMap map = render::load_environment(dir / (kind + ".exr"));
    CHECK(map.image.width == 64);
    CHECK(map.image.height == 32);
  }
  CHECK(run_cli({"generate-env", "--kind", "beach", "--out", (dir / "b.exr").string()}).exit_code == 2);
  const auto png = run_cli({"generate-env", "--out", (dir / "sky.png").string()});
  CHECK(png.exit_code == 1);
  CHECK_THAT(png.err, Catch::Contains("sky.png"));
}

TEST_CASE("cli render --env: lit by the environment alone, a bad map writes nothing", "[cli][render][gpu]") {
  test::ScratchDir dir("cli-render-env");
  const auto mat = test::make_compressed_material(dir / "m.exr", "knit", 16, test13(), 4, Storage::Half);
  REQUIRE(run_cli({"generate-env", "--kind", "studio", "--width", "64", "--out", (dir / "studio.exr").string()})
              .exit_code == 0);
  const auto r = run_cli({"--quiet", "render", "--material", mat.string(), "--mesh", "builtin:sphere", "--size",
                          "32x32", "--env", (dir / "studio.exr").string(), "--env-rotate", "30", "--env-lights", "8",
                          "--report", (dir / "r.json").string(), "--out", (dir / "sphere.exr").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(test::mean_value(read_image_file(dir / "sphere.exr")) > 1e-3);
  nlohmann::json report;
  std::ifstream(dir / "r.json") >> report;
  CHECK(report["lights"].empty());
  CHECK(report["environment"]["rotate_deg"] == 30.0);
  const auto ts = run_cli({"render", "--material", mat.string(), "--texture-space", "--view", "30,0", "--env",
                           (dir / "studio.exr").string(), "--out", (dir / "ts.exr").string()});
  INFO(ts.err);
  REQUIRE(ts.exit_code == 0);
  CHECK(test::mean_value(read_image_file(dir / "ts.exr")) > 1e-3);

  Image bad(16, 8, 1.0f);
  bad.at(3, 5)[1] = -0.5f;
  write_exr(dir / "bad.exr", bad);
  const auto refused = run_cli({"render", "--material", mat.string(), "--env", (dir / "bad.exr").string(), "--out",
                                (dir / "never.png").string()});
  CHECK(refused.exit_code == 1);
  CHECK_THAT(refused.err, Catch::Contains("bad.exr") && Catch::Contains("column 3, row 5"));
  CHECK_FALSE(fs::exists(dir / "never.png"));
  write_exr(dir / "square.exr", Image(8, 8, 1.0f));
  const auto square = run_cli({"render", "--material", mat.string(), "--env", (dir / "square.exr").string(), "--out",
                               (dir / "never.png").string()});
  CHECK(square.exit_code == 1);
  CHECK_THAT(square.err, Catch::Contains("square.exr") && Catch::Contains("twice as wide"));
  CHECK_FALSE(fs::exists(dir / "never.png"));
}
