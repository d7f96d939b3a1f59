// vkbtf_soak: a development tool (not installed) that renders frames headless for a long time,
// switching material and mesh every K frames (each switch releases the GPU copies and uploads the
// next ones), and reports resident memory and live Vulkan allocations at the start, after a
// warm-up and at the end, and after every segment's upload, frames and release. Exit 1 when a
// Vulkan allocation was not released, a resident-memory reading after the warm-up (the highest
// one, or the last) lies more than the margin above the reading after the warm-up, a frame came
// out empty or not finite, or a validation message arrived. The same margin holds on every device.
// Run by the [soak] test (1000 frames at 256 x 256) and by scripts/soak.sh (5000 at 1280 x 720).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/arguments.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/exit_codes.hpp"
#include "core/progress.hpp"
#include "core/resources.hpp"
#include "gpu/context.hpp"
#include "gpu/graphics.hpp"
#include "gpu/memory.hpp"
#include "render/headless.hpp"
#include "soak_scene.hpp"

using namespace vkbtf;
using nlohmann::json;

namespace {

struct Settings {
  int frames = 1000;
  std::uint32_t width = 256, height = 256;
  int switch_every = 100;
  int warmup_segments = 2;
  double rss_margin_mib = 16.0;
  std::string json_path;
};

int usage(const std::string& problem) {
  std::fprintf(stderr,
               "vkbtf_soak: %s\nusage: vkbtf_soak [--frames N] [--size WxH] [--switch-every K] [--warmup-segments S]\n"
               "                  [--rss-margin-mib M] [--json FILE]\n",
               problem.c_str());
  return 2;
}

bool parse_settings(int argc, char** argv, Settings& s, std::string& problem) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return problem = a + " needs a value", false;
    const std::string v = argv[++i];
    char* end = nullptr;
    if (a == "--size") {
      int w = 0, h = 0;
      if (!vkbtf::app::parse_size(v, w, h) || w <= 0 || h <= 0) return problem = "--size must be WxH", false;
      s.width = static_cast<unsigned>(w), s.height = static_cast<unsigned>(h);
    } else if (a == "--json") {
      s.json_path = v;
    } else if (a == "--rss-margin-mib") {
      s.rss_margin_mib = std::strtod(v.c_str(), &end);
      if (*end != 0 || !(s.rss_margin_mib >= 0)) return problem = "--rss-margin-mib must be a number >= 0", false;
    } else {
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end != 0 || n < 0 || n > 100000000) return problem = a + " must be a whole number", false;
      if (a == "--frames") s.frames = static_cast<int>(n);
      else if (a == "--switch-every") s.switch_every = static_cast<int>(n);
      else if (a == "--warmup-segments") s.warmup_segments = static_cast<int>(n);
      else return problem = "unknown option " + a, false;
    }
  }
  if (s.switch_every < 1 || s.frames < 1) return problem = "--frames and --switch-every must be at least 1", false;
  const int segments = (s.frames + s.switch_every - 1) / s.switch_every;
  if (segments <= s.warmup_segments) return problem = "the run must be longer than the warm-up segments", false;
  return true;
}

struct Reading {
  double rss_mib = 0;
  std::uint64_t vk_allocations = 0, vk_bytes = 0;
};

Reading read_now() {
  const gpu::LiveAllocations live = gpu::live_allocations();
  return {static_cast<double>(current_resident_bytes()) / (1024.0 * 1024.0), live.count, live.bytes};
}

json to_json(const Reading& r) {
  return {{"rss_mib", r.rss_mib}, {"vk_allocations", r.vk_allocations}, {"vk_bytes", r.vk_bytes}};
}

// Lit pixels of the frame (any positive channel); -1 if a value is not finite.
long lit_pixels(const std::vector<float>& rgba) {
  long lit = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(rgba[i + c])) return -1;
    if (rgba[i] > 0 || rgba[i + 1] > 0 || rgba[i + 2] > 0) ++lit;
  }
  return lit;
}

int run(const Settings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  auto ctx = gpu::Context::create();
  const soak::SoakContent content;
  constexpr VkFormat kColor = VK_FORMAT_R32G32B32A32_SFLOAT, kDepth = VK_FORMAT_D32_SFLOAT;
  render::RendererOptions options;
  options.color_format = kColor;
  options.depth_format = kDepth;
  options.frames_in_flight = 1;
  options.draws_per_frame = 1;
  render::Renderer renderer(*ctx, options);
  gpu::RenderTarget target(*ctx, s.width, s.height, kColor, kDepth, "soak target");
  const Reading initial = read_now();
  Reading after_warmup;
  double peak_rss_mib = 0;  // the highest reading after the warm-up
  int measured_frames = 0;
  json segments = json::array();
  std::vector<std::string> failures;
  const int segment_count = (s.frames + s.switch_every - 1) / s.switch_every;
  const auto t_frames = std::chrono::steady_clock::now();

  for (int seg = 0; seg < segment_count; ++seg) {
    if (seg == s.warmup_segments) after_warmup = read_now();
    const std::size_t m = static_cast<std::size_t>(seg) % content.material_count();
    const std::size_t g = static_cast<std::size_t>(seg) % content.mesh_count();
    long lit = 0;
    const Reading before_upload = read_now();
    Reading after_upload, after_frames;
    {
      const render::MaterialGpu material = content.upload_material(*ctx, m);
      const render::MeshGpu mesh = content.upload_mesh(*ctx, g);
      after_upload = read_now();
      render::DrawParams params;
      params.lights = {render::Light{render::LightType::Directional, render::direction_from_azimuth_elevation(40, 60),
                                     glm::vec3(1.0f)},
                       render::Light{render::LightType::Point, glm::vec3(2.0f, 3.0f, 1.0f), glm::vec3(4.0f)}};
      params.uv_scale = 2.0f;
      const int first = seg * s.switch_every, count = std::min(s.switch_every, s.frames - first);
      for (int f = first; f < first + count; ++f) {
        render::CameraParams camera;
        camera.azimuth_deg = 0.37 * f;
        camera.distance = 3.5;
        const render::CameraMatrices cam = render::camera_matrices(camera, s.width, s.height);
        params.view_projection = cam.view_projection;
        params.camera_position = cam.position;
        renderer.begin_frame(0);
        ctx->submit_and_wait([&](VkCommandBuffer cmd) {
          target.begin(cmd, {0.0f, 0.0f, 0.0f, 1.0f}, 1.0f);
          renderer.draw_mesh(cmd, material, mesh, params);
          target.end(cmd);
        });
      }
      after_frames = read_now();
      lit = lit_pixels(gpu::decode_rgba(kColor, target.readback_color(*ctx)));
      if (seg >= s.warmup_segments) measured_frames += count;
    }  // the material and the mesh are released here
    const Reading r = read_now();
    if (seg >= s.warmup_segments)
      peak_rss_mib =
          std::max({peak_rss_mib, before_upload.rss_mib, after_upload.rss_mib, after_frames.rss_mib, r.rss_mib});
    segments.push_back({{"segment", seg},
                        {"material", content.material_name(m)},
                        {"mesh", content.mesh_name(g)},
                        {"lit_pixels", lit},
                        {"after_upload", to_json(after_upload)},
                        {"after_frames", to_json(after_frames)},
                        {"after_release", to_json(r)}});
    if (lit <= 0)
      failures.push_back("segment " + std::to_string(seg) + " (" + content.material_name(m) + " on " +
                         content.mesh_name(g) + "): the last frame is " + (lit < 0 ? "not finite" : "empty"));
  }
  const double frame_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_frames).count();
  const Reading end = read_now();
  const std::size_t validation = ctx->validation_message_count();

  if (end.vk_allocations != after_warmup.vk_allocations || end.vk_bytes != after_warmup.vk_bytes)
    failures.push_back("live Vulkan allocations went from " + std::to_string(after_warmup.vk_allocations) + " (" +
                       std::to_string(after_warmup.vk_bytes) + " bytes) after the warm-up to " +
                       std::to_string(end.vk_allocations) + " (" + std::to_string(end.vk_bytes) + " bytes) at the end");
  const double growth_mib = end.rss_mib - after_warmup.rss_mib, peak_growth_mib = peak_rss_mib - after_warmup.rss_mib;
  // Under AddressSanitizer freed memory stays resident in its quarantine: reported, not checked.
  const bool rss_checked = kResidentMemoryFollowsFrees;
  if (rss_checked && growth_mib > s.rss_margin_mib)
    failures.push_back("resident memory grew by " + std::to_string(growth_mib) +
                       " MiB from the warm-up to the end (margin " + std::to_string(s.rss_margin_mib) + " MiB)");
  if (rss_checked && peak_growth_mib > s.rss_margin_mib)
    failures.push_back("resident memory reached " + std::to_string(peak_growth_mib) +
                       " MiB above the reading after the warm-up (margin " + std::to_string(s.rss_margin_mib) +
                       " MiB)");
  if (validation != 0) failures.push_back(std::to_string(validation) + " validation message(s)");

  const json report = {{"frames", s.frames},
                       {"width", s.width},
                       {"height", s.height},
                       {"switch_every", s.switch_every},
                       {"warmup_segments", s.warmup_segments},
                       {"rss_margin_mib", s.rss_margin_mib},
                       {"rss_checked", rss_checked},
                       {"device", ctx->device_name()},
                       {"validation_enabled", ctx->validation_enabled()},
                       {"validation_messages", validation},
                       {"frame_seconds", frame_seconds},
                       {"ms_per_frame", 1000.0 * frame_seconds / s.frames},
                       {"total_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
                       {"initial", to_json(initial)},
                       {"after_warmup", to_json(after_warmup)},
                       {"end", to_json(end)},
                       {"rss_growth_mib", growth_mib},
                       {"rss_peak_growth_mib", peak_growth_mib},
                       {"measured_frames", measured_frames},
                       {"rss_growth_kib_per_frame", measured_frames ? growth_mib * 1024.0 / measured_frames : 0.0},
                       {"segments", segments},
                       {"failures", failures},
                       {"passed", failures.empty()}};
  const std::string text = report.dump(1) + "\n";
  std::fputs(text.c_str(), stdout);
  if (!s.json_path.empty()) write_file_atomically(s.json_path, text.data(), text.size());
  for (const std::string& f : failures) std::fprintf(stderr, "vkbtf_soak: FAIL: %s\n", f.c_str());
  // Validation messages exit 3 as in every vkbtf program (docs/design.md §2); other failures 1.
  if (validation != 0) return kExitValidation;
  return failures.empty() ? kExitOk : kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  std::string problem;
  if (!parse_settings(argc, argv, s, problem)) return usage(problem);
  Progress::set_quiet(true);  // the materials are made quietly; the report is the output
  try {
    return run(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkbtf_soak: error: %s\n", e.what());
    return 1;
  }
}
