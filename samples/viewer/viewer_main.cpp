// `vkbtf-viewer`: the interactive BTF viewer's command line (CLI11, this file only) and errors.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "app/arguments.hpp"
#include "core/error.hpp"
#include "core/exit_codes.hpp"
#include "viewer_app.hpp"

int main(int argc, char** argv) {
  vkbtf::viewer::ViewerOptions o;
  CLI::App app{
      "vkbtf-viewer: real-time BTF viewer.\n"
      "Left drag: orbit; scroll: zoom; middle or shift-left drag: pan; F: frame the mesh;\n"
      "right drag or arrow keys: light; M / N: next material / mesh;\n"
      "B: light blend cosine / paper; + / -: exposure; [ / ]: turn the environment; L: light on / off;\n"
      "drop an .exr or .hdr on the window: light by it; Esc: quit."};
  app.add_option("--material", o.materials, "compressed BTF or tile-set file (repeat to switch with M)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--mesh", o.meshes, "builtin:plane|sphere|torus|knot|bunny or a .gltf/.glb (repeat to switch with N)");
  app.add_option("--mapping", o.mapping,
                 "auto (UVs when the mesh has them, else triplanar) | uv (TEXCOORD_0 required) | triplanar (three "
                 "planar projections in each node's space blended by the normal)")
      ->check(CLI::IsMember({"auto", "uv", "triplanar"}));
  app.add_option("--env", o.env,
                 "environment: sky | studio | an equirectangular .exr or .hdr (or drop a file on the window)");
  app.add_option("--env-rotate", o.env_rotate, "environment rotation about up, degrees ([ and ] turn it)");
  app.add_option("--env-intensity", o.env_intensity, "environment radiance scale")->check(CLI::NonNegativeNumber);
  app.add_option("--width", o.width, "window width")->check(CLI::Range(16u, 8192u));
  app.add_option("--height", o.height, "window height")->check(CLI::Range(16u, 8192u));
  app.add_option("--exposure", o.exposure, "exposure in stops (display = radiance x 2^E, clamped)");
  app.add_option("--uv-scale", o.uv_scale, "material repeats per mesh uv unit")->check(CLI::PositiveNumber);
  app.add_option("--uv-rotate", o.uv_rotate, "material rotation in degrees");
  app.add_option("--light-intensity", o.light_intensity, "directional light intensity")->check(CLI::NonNegativeNumber);
  app.add_option("--frames", o.frames, "exit after N frames (0: run until closed)");
  app.add_option("--cycle", o.cycle, "every N frames switch to the next material and mesh (0: keys only)");
  app.add_option("--screenshot", o.screenshot, "write the last frame as PNG (needs --frames)");
  std::string resize;
  app.add_option("--resize-to", resize, "WxH: resize the window half-way through --frames (exercises resizing)");
  app.add_option("--frames-in-flight", o.frames_in_flight, "frame slots")->check(CLI::Range(1u, 4u));
  std::string shading = "deferred";
  app.add_option("--shading", shading, "deferred (G-buffer, then BTF shading once per pixel) | forward")
      ->check(CLI::IsMember({"deferred", "forward"}));
  std::string light_blend = "cosine";
  app.add_option("--light-blend", light_blend, "cosine (exact foreshortening) | paper (the paper's blend); B toggles")
      ->check(CLI::IsMember({"cosine", "paper"}));
  bool no_vsync = false;
  app.add_flag("--no-vsync", no_vsync, "present with mailbox/immediate mode when available");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and exit 0; every other parse error is a usage error (exit 2).
    const int rc = app.exit(e);
    return rc == 0 ? vkbtf::kExitOk : vkbtf::kExitUsage;
  }
  o.vsync = !no_vsync;
  o.deferred = shading == "deferred";
  o.paper_light_blend = light_blend == "paper";
  int resize_w = 0, resize_h = 0;
  if (!resize.empty() &&
      (!vkbtf::app::parse_size(resize, resize_w, resize_h) || resize_w < 16 || resize_h < 16 || o.frames == 0)) {
    std::fprintf(stderr, "vkbtf-viewer: --resize-to must be WxH (at least 16x16) and needs --frames N\n");
    return vkbtf::kExitUsage;
  }
  o.resize_width = static_cast<std::uint32_t>(resize_w), o.resize_height = static_cast<std::uint32_t>(resize_h);
  if (!o.screenshot.empty() && o.frames == 0) {
    std::fprintf(stderr, "vkbtf-viewer: --screenshot needs --frames N\n");
    return vkbtf::kExitUsage;
  }
  try {
    return vkbtf::viewer::run_viewer(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkbtf-viewer: %s\n", e.what());
    return vkbtf::kExitFailure;
  }
}
