// vkbtf-viewer under a virtual X server (xvfb-run; where it is absent the test is skipped with a
// message, or fails when VKBTF_REQUIRE_XVFB=1, as in CI): a few frames with validation on,
// switching materials and meshes; the screenshot shows the object over the clear colour and the
// frame-time overlay, and no validation message arrived.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "compress/compressed_file.hpp"
#include "core/exit_codes.hpp"
#include "io/gltf_writer.hpp"
#include "io/image_io.hpp"
#include "io/srgb.hpp"
#include "render/render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;

namespace {

bool on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && std::filesystem::exists(std::filesystem::path(dir) / name)) return true;
  return false;
}

bool xvfb_required() {
  const char* v = std::getenv("VKBTF_REQUIRE_XVFB");
  return v != nullptr && std::string(v) == "1";
}

}  // namespace

TEST_CASE("viewer: frames under Xvfb with two materials and meshes, screenshot and clean validation", "[viewer][gpu]") {
  if (!on_path("xvfb-run")) {
    if (xvfb_required())
      FAIL("xvfb-run is not installed (Debian package xvfb) and VKBTF_REQUIRE_XVFB=1 requires the viewer test");
    WARN("skipped: xvfb-run is not installed (Debian package xvfb)");
    return;
  }
  test::ScratchDir dir("viewer");
  const auto a = test::make_compressed_material(dir / "leather.exr", "leather", 16, test13(), 3, Storage::Half);
  const auto b = test::make_compressed_material(dir / "weave.exr", "weave", 16, test13(), 3, Storage::Half);
  const std::filesystem::path shot = dir / "shot.png";
  const test::CliResult r = test::run_program("xvfb-run", {"-a",
                                                           "-s",
                                                           "-screen 0 640x480x24",
                                                           VKBTF_VIEWER_PATH,
                                                           "--material",
                                                           a.string(),
                                                           "--material",
                                                           b.string(),
                                                           "--mesh",
                                                           "builtin:sphere",
                                                           "--mesh",
                                                           "builtin:torus",
                                                           "--width",
                                                           "280",
                                                           "--height",
                                                           "200",
                                                           "--frames",
                                                           "6",
                                                           "--cycle",
                                                           "2",
                                                           "--resize-to",
                                                           "320x240",
                                                           "--screenshot",
                                                           shot.string()});
  INFO("stdout:\n" << r.out << "\nstderr:\n" << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("vkbtf: vulkan") == std::string::npos);
  CHECK(r.out.find("validation messages: 0") != std::string::npos);
  CHECK(r.out.find("frames: 6") != std::string::npos);
  // The window was resized half-way (--resize-to): the last frame has the new size.
  const Image image = read_image_file(shot);
  REQUIRE(image.width == 320);
  REQUIRE(image.height == 240);
  auto pixel = [&](int x, int y, int c) {
    return image.rgb[(std::size_t(y) * 320 + std::size_t(x)) * 3 + std::size_t(c)];
  };
  // The centre: the object (frames 4 and 5 show the first material on the sphere again), not the clear colour.
  int lit = 0, total = 0;
  for (int y = 105; y < 135; ++y)
    for (int x = 145; x < 175; ++x, ++total) lit += pixel(x, y, 0) + pixel(x, y, 1) + pixel(x, y, 2) > 0.1f;
  CHECK(lit > total * 9 / 10);
  // A corner far from the object keeps the clear colour (0.02, 0.02, 0.025).
  CHECK(pixel(319, 239, 0) == Approx(0.02).margin(0.002));
  CHECK(pixel(319, 239, 2) == Approx(0.025).margin(0.002));
  // The overlay at (8, 8), 2 pixels a font pixel at this width: its dark box (code 24) and white glyphs.
  CHECK(pixel(9, 9, 0) == Approx(srgb8_to_linear(24)).margin(1e-4));
  int white = 0;
  for (int y = 8; y < 8 + 14; ++y)
    for (int x = 8; x < 200; ++x) white += pixel(x, y, 0) == 1.0f && pixel(x, y, 1) == 1.0f;
  CHECK(white > 100);
}

TEST_CASE("viewer: without xvfb-run the viewer test is skipped, or fails when VKBTF_REQUIRE_XVFB=1", "[viewer]") {
  // This test program again, running only the viewer test, with a PATH that holds no xvfb-run
  // (the compact reporter: one line per message, unwrapped).
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string only = "viewer: frames under Xvfb*";  // the test above (a comma would split the filter)
  const test::CliResult skipped =
      test::run_program("env", {"-u", "VKBTF_REQUIRE_XVFB", "PATH=/nonexistent", self, only, "-r", "compact"});
  INFO("skipped:\n" << skipped.out << skipped.err);
  CHECK(skipped.exit_code == 0);
  CHECK(skipped.out.find("skipped: xvfb-run is not installed") != std::string::npos);
  const test::CliResult required =
      test::run_program("env", {"VKBTF_REQUIRE_XVFB=1", "PATH=/nonexistent", self, only, "-r", "compact"});
  INFO("required:\n" << required.out << required.err);
  CHECK(required.signal == 0);
  CHECK(required.exit_code != 0);
  CHECK(required.out.find("VKBTF_REQUIRE_XVFB=1 requires the viewer test") != std::string::npos);
}

TEST_CASE("viewer: --mapping triplanar draws a mesh without UVs, --mapping uv refuses it by name", "[viewer][gpu]") {
  if (!on_path("xvfb-run")) {
    if (xvfb_required()) FAIL("xvfb-run is not installed (Debian package xvfb) and VKBTF_REQUIRE_XVFB=1 requires it");
    WARN("skipped: xvfb-run is not installed (Debian package xvfb)");
    return;
  }
  test::ScratchDir dir("viewer-mapping");
  const auto mat = test::make_compressed_material(dir / "knit.exr", "knit", 16, test13(), 3, Storage::Half);
  // A 2 × 2 quad in the x = 0 plane facing +X (towards the viewer's default camera), no TEXCOORD_0.
  test::GltfWriter g;
  const int pos = g.vec3({0, -1, 1, 0, -1, -1, 0, 1, -1, 0, 1, 1});
  g.mesh({{"POSITION", pos}}, g.u16({0, 1, 2, 0, 2, 3}));
  g.node({{"mesh", 0}});
  g.scene({0});
  const auto mesh = dir / "no_uv.gltf";
  g.write_gltf(mesh);
  const auto run = [&](const std::string& mapping) {
    return test::run_program(
        "xvfb-run", {"-a", "-s", "-screen 0 640x480x24", VKBTF_VIEWER_PATH, "--material", mat.string(), "--mesh",
                     mesh.string(), "--mapping", mapping, "--width", "160", "--height", "120", "--frames", "2",
                     "--screenshot", (dir / (mapping + ".png")).string()});
  };
  const test::CliResult uv = run("uv");
  INFO("stderr (uv):\n" << uv.err);
  CHECK(uv.exit_code == kExitFailure);
  CHECK(uv.err.find("TEXCOORD_0") != std::string::npos);
  const test::CliResult box = run("triplanar");
  INFO("stdout:\n" << box.out << "\nstderr:\n" << box.err);
  REQUIRE(box.exit_code == 0);
  CHECK(box.out.find("validation messages: 0") != std::string::npos);
  const Image image = read_image_file(dir / "triplanar.png");
  // The centre is the lit material, not the clear colour (0.02, 0.02, 0.025).
  const std::size_t centre = (std::size_t(60) * 160 + 80) * 3;
  CHECK(image.rgb[centre] + image.rgb[centre + 1] + image.rgb[centre + 2] > 0.1f);
}

TEST_CASE("viewer: --env sky alone lights the sphere, a bad map is refused by name before any window",
          "[viewer][gpu]") {
  test::ScratchDir dir("viewer-env");
  const auto mat = test::make_compressed_material(dir / "leather.exr", "leather", 16, test13(), 3, Storage::Half);
  test::write_bytes(dir / "bad.exr", {'n', 'o', 't', ' ', 'a', 'n', ' ', 'e', 'x', 'r'});
  const test::CliResult bad = test::run_program(
      VKBTF_VIEWER_PATH, {"--material", mat.string(), "--env", (dir / "bad.exr").string(), "--frames", "2"});
  CHECK(bad.exit_code == kExitFailure);
  CHECK(bad.err.find("bad.exr") != std::string::npos);
  if (!on_path("xvfb-run")) {
    if (xvfb_required()) FAIL("xvfb-run is not installed (Debian package xvfb) and VKBTF_REQUIRE_XVFB=1 requires it");
    WARN("skipped: xvfb-run is not installed (Debian package xvfb)");
    return;
  }
  const auto shoot = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args = {"-a",
                                     "-s",
                                     "-screen 0 640x480x24",
                                     VKBTF_VIEWER_PATH,
                                     "--material",
                                     mat.string(),
                                     "--width",
                                     "160",
                                     "--height",
                                     "120",
                                     "--frames",
                                     "3",
                                     "--screenshot",
                                     (dir / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_program("xvfb-run", args);
  };
  const test::CliResult sky = shoot({"--env", "sky"}, "sky.png");
  INFO("stdout:\n" << sky.out << "\nstderr:\n" << sky.err);
  REQUIRE(sky.exit_code == 0);
  CHECK(sky.out.find("environment sky: 32 lights") != std::string::npos);
  CHECK(sky.out.find("validation messages: 0") != std::string::npos);
  // Dimmed to nothing, the environment (and no directional light) leaves the sphere black: the
  // lit sphere of the first shot is the environment's light alone.
  const test::CliResult dark = shoot({"--env", "sky", "--env-intensity", "0"}, "dark.png");
  REQUIRE(dark.exit_code == 0);
  const Image lit = read_image_file(dir / "sky.png"), black = read_image_file(dir / "dark.png");
  const std::size_t centre = (std::size_t(60) * 160 + 80) * 3;
  const float lit_sum = lit.rgb[centre] + lit.rgb[centre + 1] + lit.rgb[centre + 2];
  INFO("centre of the lit shot: RGB sum " << lit_sum);
  // Well above the clear colour's sum (0.065), which the black shot shows is not what the centre holds.
  CHECK(lit_sum > 0.2f);
  CHECK(black.rgb[centre] + black.rgb[centre + 1] + black.rgb[centre + 2] == 0.0f);
}

TEST_CASE("viewer: usage errors exit 2 before any window or device, --help exits 0", "[viewer]") {
  // Parsing happens before GLFW or Vulkan start, so these need no display.
  const test::CliResult unknown = test::run_program(VKBTF_VIEWER_PATH, {"--no-such-option"});
  CHECK(unknown.exit_code == kExitUsage);
  const test::CliResult bad_value = test::run_program(VKBTF_VIEWER_PATH, {"--shading", "sideways"});
  CHECK(bad_value.exit_code == kExitUsage);
  const test::CliResult bad_resize =
      test::run_program(VKBTF_VIEWER_PATH, {"--material", VKBTF_VIEWER_PATH, "--resize-to", "12by7", "--frames", "3"});
  CHECK(bad_resize.exit_code == kExitUsage);
  CHECK(bad_resize.err.find("--resize-to") != std::string::npos);
  const test::CliResult bad_mapping = test::run_program(VKBTF_VIEWER_PATH, {"--mapping", "spherical"});
  CHECK(bad_mapping.exit_code == kExitUsage);
  const test::CliResult help = test::run_program(VKBTF_VIEWER_PATH, {"--help"});
  CHECK(help.exit_code == kExitOk);
}
