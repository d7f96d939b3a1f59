// vkbtf-host-sample: a host with its own device, target and pipeline draws its checkerboard ground
// and a BTF sphere in one pass. The picture shows the ground's exact colours at the bottom, the
// clear colour at the top and the BTF object in the centre; validation (the host's own messenger)
// reports nothing; a second run with the saved pipeline cache loads it and draws the same bytes.
#include <catch2/catch.hpp>

#include <cmath>

#include "compress/compressed_file.hpp"
#include "io/image_io.hpp"
#include "render/render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;

namespace {

bool near_colour(const float* p, float r, float g, float b) {
  // 8-bit sRGB storage: half a code step is below 0.3 % of a value in this range, plus 1e-3 for dark ones.
  auto close = [](float a, float e) { return std::abs(a - e) <= 0.01f * e + 1e-3f; };
  return close(p[0], r) && close(p[1], g) && close(p[2], b);
}

}  // namespace

TEST_CASE("host sample: own ground and a BTF object in one pass, validation clean, cached pipelines",
          "[samples][gpu]") {
  test::ScratchDir dir("host_sample");
  const auto material = test::make_compressed_material(dir / "m.exr", "pebbles", 16, test13(), 3, Storage::Half);
  const std::filesystem::path out = dir / "host.png", cache = dir / "pipelines.bin";
  const test::CliResult r =
      test::run_program(VKBTF_HOST_SAMPLE_PATH,
                        {"--material", material.string(), "--out", out.string(), "--pipeline-cache", cache.string()});
  INFO("stdout:\n" << r.out << "\nstderr:\n" << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("validation messages: 0") != std::string::npos);
  CHECK(r.err.find("vulkan message") == std::string::npos);
  const Image image = read_image_file(out);
  REQUIRE(image.width == 320);
  REQUIRE(image.height == 240);
  auto at = [&](int x, int y) { return &image.rgb[(std::size_t(y) * 320 + std::size_t(x)) * 3]; };

  int ground = 0, clear = 0, object = 0, n_ground = 0, n_clear = 0, n_object = 0;
  for (int y = 225; y < 240; ++y)
    for (int x = 140; x < 180; ++x, ++n_ground)
      ground += near_colour(at(x, y), 0.20f, 0.60f, 0.20f) || near_colour(at(x, y), 0.05f, 0.30f, 0.05f);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 320; ++x, ++n_clear) clear += near_colour(at(x, y), 0.0f, 0.0f, 0.1f);
  for (int y = 110; y < 130; ++y)
    for (int x = 150; x < 170; ++x, ++n_object) {
      const float* p = at(x, y);
      const bool host_colour = near_colour(p, 0.0f, 0.0f, 0.1f) || near_colour(p, 0.20f, 0.60f, 0.20f) ||
                               near_colour(p, 0.05f, 0.30f, 0.05f);
      object += !host_colour && p[0] + p[1] + p[2] > 0.01f;
    }
  CHECK(ground == n_ground);  // every pixel there is one of the two checker colours
  CHECK(clear == n_clear);
  CHECK(object == n_object);  // the BTF sphere covers the centre
  CHECK(r.out.find("no saved pipeline cache yet") != std::string::npos);

  const std::filesystem::path again = dir / "host_again.png";
  const test::CliResult r2 =
      test::run_program(VKBTF_HOST_SAMPLE_PATH,
                        {"--material", material.string(), "--out", again.string(), "--pipeline-cache", cache.string()});
  INFO("second run stdout:\n" << r2.out << "\nstderr:\n" << r2.err);
  REQUIRE(r2.exit_code == 0);
  CHECK(r2.out.find("pipeline cache loaded") != std::string::npos);
  CHECK(read_image_file(again).rgb == image.rgb);
}

TEST_CASE("host sample: --env lights the BTF sphere through DrawParams::environment, turned by --env-rotate",
          "[samples][gpu][environment]") {
  test::ScratchDir dir("host_sample_env");
  const auto material = test::make_compressed_material(dir / "m.exr", "leather", 16, test13(), 3, Storage::Half);
  const auto run = [&](const std::filesystem::path& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"--material", material.string(), "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_program(VKBTF_HOST_SAMPLE_PATH, args);
  };
  const test::CliResult r = run(dir / "sky.png", {"--env", "sky"});
  INFO("stdout:\n" << r.out << "\nstderr:\n" << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("environment sky: 32 lights") != std::string::npos);
  CHECK(r.out.find("validation messages: 0") != std::string::npos);
  const test::CliResult turned = run(dir / "sky-turned.png", {"--env", "sky", "--env-rotate", "180"});
  REQUIRE(turned.exit_code == 0);
  const Image a = read_image_file(dir / "sky.png"), b = read_image_file(dir / "sky-turned.png");
  REQUIRE(a.width == 320);
  // The sphere at the centre is lit (not a host colour) and turning the sky moves its sun.
  double lit = 0, moved = 0;
  for (int y = 100; y < 140; ++y)
    for (int x = 140; x < 180; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (std::size_t(y) * 320 + std::size_t(x)) * 3 + std::size_t(c);
        lit += a.rgb[i];
        moved += std::abs(a.rgb[i] - b.rgb[i]);
      }
  CHECK(lit > 0.05 * 40 * 40 * 3);
  CHECK(moved > 0.1 * lit);
  // A map that cannot be read: one error naming the file, nothing written.
  const test::CliResult bad = run(dir / "bad.png", {"--env", (dir / "missing.exr").string()});
  CHECK(bad.exit_code == 1);
  CHECK(bad.err.find("missing.exr") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "bad.png"));
}
