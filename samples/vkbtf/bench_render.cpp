// The render rows of `vkbtf bench` (bench_render.hpp).
#include "bench_render.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "btf/generator/generator.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "core/resources.hpp"
#include "gpu/context.hpp"
#include "io/image_io.hpp"
#include "io/mesh_builtin.hpp"
#include "io/mesh_triplanar.hpp"
#include "render/environment.hpp"
#include "render/environment_render.hpp"
#include "render/headless.hpp"
#include "synth/synthesize.hpp"
#include "synth/tileset_file.hpp"

namespace fs = std::filesystem;

namespace vkbtf::cli {
namespace {

using Shading = render::SceneParams::Shading;

// One timed configuration: a material drawn with a shader on the torus (or `mesh`).
struct Pass {
  const render::MaterialGpu* material;
  render::MeshShader shader;
  std::string label, key;
  Shading shading = Shading::Deferred;
  bool nearest_mip_level = false;
  const Mesh* mesh = nullptr;  // the torus with its UVs when null
};

// What every pass measured, in the order of the passes.
struct PassTimings {
  std::vector<Row> rows;
  std::vector<double> gpu_ms, cpu_ms;
  std::vector<render::FrameTiming> timings;
};

constexpr int kWarmup = 2;

// Each pass timed over `frames` frames after kWarmup: a row, its line and its JSON figures.
PassTimings time_passes(gpu::Context& ctx, const std::vector<Pass>& passes, const Mesh& torus,
                        const render::SceneParams& scene, int frames, const std::string& where, nlohmann::json& extra) {
  PassTimings out;
  for (const Pass& p : passes) {
    render::SceneParams pass_scene = scene;
    pass_scene.shading = p.shading;
    pass_scene.nearest_mip_level = p.nearest_mip_level;
    const render::FrameTiming t =
        render::time_mesh_frames(ctx, *p.material, p.mesh ? *p.mesh : torus, pass_scene, p.shader, kWarmup, frames);
    Row r;
    r.stage = "render";
    r.config = where + p.label;
    r.seconds = t.wall_ms * t.frames / 1000.0;
    r.rate = 1000.0 / t.wall_ms;
    r.unit = "fps";
    r.peak_bytes = peak_resident_bytes();
    extra["render_gpu_ms_" + p.key] = t.gpu_ms;
    extra["render_cpu_ms_" + p.key] = t.cpu_ms;
    out.gpu_ms.push_back(t.gpu_ms);
    out.cpu_ms.push_back(t.cpu_ms);
    out.timings.push_back(t);
    std::printf("render: %s: GPU %.2f ms per frame", p.key.c_str(), t.gpu_ms);
    if (t.geometry_gpu_ms >= 0) {
      std::printf(" (G-buffer pass %.2f, resolve %.2f)", t.geometry_gpu_ms, t.resolve_gpu_ms);
      extra["render_gpu_ms_geometry_" + p.key] = t.geometry_gpu_ms;
      extra["render_gpu_ms_resolve_" + p.key] = t.resolve_gpu_ms;
    }
    std::printf(", %.2f fps (frame %.2f ms), CPU time %.2f ms per frame\n", r.rate, t.wall_ms, t.cpu_ms);
    out.rows.push_back(r);
  }
  return out;
}

// Profile of the deferred tile-set frame: the same frame with the resolve cut after each part
// (DeferredOptions::Profile, shaders/glsl/btf_resolve_profile_*.frag). On a CPU device the parts
// are told apart by CPU time, which stays put when other programs share the cores (the GPU times
// are printed too). `full` is the whole frame's CPU time.
void profile_tile_set(gpu::Context& ctx, const render::MaterialGpu& tile_material, const Mesh& torus,
                      const render::SceneParams& scene, int frames, double full_cpu_ms, const std::string& load_before,
                      nlohmann::json& extra) {
  using Profile = render::DeferredOptions::Profile;
  const std::pair<Profile, const char*> variants[] = {
      {Profile::GeometryOnly, "geometry"}, {Profile::Locate, "locate"}, {Profile::Coefficients, "coefficients"}};
  std::vector<double> profile;
  std::string profile_gpu;
  for (const auto& [variant, key] : variants) {
    const render::FrameTiming t =
        render::time_mesh_frames(ctx, tile_material, torus, scene, render::MeshShader::Btf, kWarmup, frames, variant);
    extra[std::string("render_profile_gpu_ms_") + key] = t.gpu_ms;
    extra[std::string("render_profile_cpu_ms_") + key] = t.cpu_ms;
    profile.push_back(t.cpu_ms);
    profile_gpu += std::string(profile_gpu.empty() ? "" : ", ") + key + " " + std::to_string(std::lround(t.gpu_ms));
  }
  const std::string load_after = load_average();
  const double full = full_cpu_ms, geometry = profile[0], locate = profile[1] - profile[0],
               coefficients = profile[2] - profile[1], fetches = full - profile[2];
  std::printf(
      "render: profile of the deferred tile-set frame (CPU ms per frame): G-buffer pass %.1f, + resolve's"
      " G-buffer reads, tiling hash and locates %.1f, + light-combined weights %.1f, + layer fetches %.1f ="
      " %.1f (GPU ms of the variants: %s)\n",
      geometry, locate, coefficients, fetches, full, profile_gpu.c_str());
  const std::pair<double, const char*> parts[] = {{geometry, "the G-buffer pass (geometry and rasterisation)"},
                                                  {locate, "the tiling hash and the direction locates"},
                                                  {coefficients, "the weight fetches"},
                                                  {fetches, "the layer fetches (trilinear)"}};
  const auto* top = &parts[0];
  for (const auto& part : parts)
    if (part.first > top->first) top = &part;
  std::printf("render: limited by %s: %.0f %% of the tile-set frame's CPU time\n", top->second,
              100.0 * top->first / full);
  std::printf("render: load average %s before the render rows, %s after\n", load_before.c_str(), load_after.c_str());
  extra["render_limited_by"] = top->second;
  extra["render_peak_resident_bytes"] = peak_resident_bytes();
  extra["render_load_average"] = {load_before, load_after};
}

// The frame time, GPU time and CPU time of pass a over pass b (the plain baseline).
void print_ratios(const PassTimings& t, nlohmann::json& extra) {
  const auto ratios = [&](std::size_t a, std::size_t b, const std::string& key, const char* what) {
    extra["render_" + key + "_over_plain_frame_time"] = t.rows[b].rate / t.rows[a].rate;
    extra["render_" + key + "_over_plain_gpu_time"] = t.gpu_ms[a] / t.gpu_ms[b];
    extra["render_" + key + "_over_plain_cpu_time"] = t.cpu_ms[a] / t.cpu_ms[b];
    std::printf("render: %s / plain: frame time %.2f, GPU time %.2f, CPU time %.2f (same run)\n", what,
                t.rows[b].rate / t.rows[a].rate, t.gpu_ms[a] / t.gpu_ms[b], t.cpu_ms[a] / t.cpu_ms[b]);
  };
  ratios(0, 3, "tile_set", "tile set (deferred)");
  ratios(1, 3, "tile_set_forward", "tile set (forward)");
  ratios(4, 3, "tile_set_nearest_level", "tile set (deferred, nearest mip level)");
  ratios(5, 3, "tile_set_triplanar", "tile set (deferred, triplanar mapping)");
  extra["render_triplanar_over_uv_cpu_time"] = t.cpu_ms[5] / t.cpu_ms[0];
  std::printf("render: triplanar / UV mapping (tile set, deferred): CPU time %.2f (same run)\n",
              t.cpu_ms[5] / t.cpu_ms[0]);
}

// Image-based lighting (docs/environment.md): load and prepare a 512 × 256 map (the procedural
// sky, written first), then the tile-set frame lit by its light set alone, against the one-light
// frame `one_light`.
Row bench_environment(gpu::Context& ctx, const render::MaterialGpu& tile_material, const Mesh& torus,
                      const render::SceneParams& scene, int frames, const std::string& where,
                      const render::FrameTiming& one_light, const fs::path& scratch, nlohmann::json& extra) {
  write_exr(scratch / "render-sky.exr", render::generate_sky(512));
  const double env_start = now_seconds();
  const render::EnvironmentMap sky = render::load_environment(scratch / "render-sky.exr");
  const std::vector<render::EnvironmentLight> sky_lights = render::environment_lights(sky.image, {});
  const double env_prepare = now_seconds() - env_start;
  extra["env_prepare_seconds"] = env_prepare;
  render::SceneParams env_scene = scene;
  env_scene.lights.clear();
  const render::FrameTiming env_t =
      render::time_mesh_frames_lit(ctx, tile_material, torus, env_scene, sky_lights, kWarmup, frames);
  Row env_row;
  env_row.stage = "render";
  env_row.config =
      where + ", tile set under the procedural sky (" + std::to_string(sky_lights.size()) + " lights, one pass)";
  env_row.seconds = env_t.wall_ms * env_t.frames / 1000.0;
  env_row.rate = 1000.0 / env_t.wall_ms;
  env_row.unit = "fps";
  env_row.peak_bytes = peak_resident_bytes();
  extra["render_env_over_tile_set_frame_time"] = env_t.wall_ms / one_light.wall_ms;
  extra["render_env_over_tile_set_cpu_time"] = env_t.cpu_ms / one_light.cpu_ms;
  std::printf(
      "render: environment: load + prepare 512x256 %.3f s; sky frame %.2f ms = %.2f x the tile-set frame "
      "(CPU time %.2f x)\n",
      env_prepare, env_t.wall_ms, env_t.wall_ms / one_light.wall_ms, env_t.cpu_ms / one_light.cpu_ms);
  return env_row;
}

}  // namespace

// Rendering: the passes below, then the profile, the ratios and the environment. GPU time per
// pass from timestamps (2 warm-up frames, then the mean of the timed ones; each frame one
// submission and wait).
std::vector<Row> bench_render(gpu::Context& ctx, bool quick, const fs::path& scratch, nlohmann::json& extra) {
  reset_peak_resident();  // the render rows' peak: material, tile set, meshes and frames
  const int size = quick ? 32 : 128;
  const fs::path file = scratch / "render-material.exr";
  {
    GeneratedBtf source(MaterialParams{"leather", 1, size}, test13(), test13(), gpu::ComputeBackend::Cpu);
    CompressOptions co;
    co.components = 5;
    co.backend = gpu::ComputeBackend::Cpu;
    (void)compress_btf_to_file(source, co, file);
  }
  const CompressedBtf compressed(file);
  const render::MaterialGpu material = render::MaterialGpu::from_compressed(ctx, compressed);
  synth::SynthesizeOptions so;
  so.tile_size = quick ? 8 : 32;
  so.overlap = quick ? 1 : 4;
  so.tries = 16;
  so.backend = gpu::ComputeBackend::Cpu;
  so.pictures = false;
  so.quality = false;
  (void)synth::synthesize_tile_set(file, scratch / "render-tiles.exr", so);
  const synth::TileSet tiles(scratch / "render-tiles.exr");
  const render::MaterialGpu tile_material = render::MaterialGpu::from_tile_set(ctx, tiles);
  const Mesh torus = make_builtin_mesh("torus");
  Mesh torus_triplanar = torus;  // the same torus with the triplanar mapping (docs/gltf.md)
  apply_triplanar_mapping(torus_triplanar);
  render::SceneParams scene;
  scene.width = quick ? 320 : 1280;
  scene.height = quick ? 180 : 720;
  scene.camera = {30.0, 35.0, 3.2, 40.0, false, 1.0};
  scene.lights = {
      render::Light{render::LightType::Directional, render::direction_from_azimuth_elevation(40, 50), glm::vec3(1.0f)}};
  scene.uv_scale = 4.0f;
  const int frames = quick ? 2 : 8;
  const std::string where = std::to_string(scene.width) + "x" + std::to_string(scene.height) + ", torus " +
                            std::to_string(torus.triangle_count()) + " tris";
  // Row 0 is the headline (the tile set, deferred), row 3 the baseline.
  const std::vector<Pass> passes = {
      {&tile_material, render::MeshShader::Btf, ", BTF tile set T=" + std::to_string(so.tile_size) + " C=5",
       "tile_set"},
      {&tile_material, render::MeshShader::Btf, ", tile set, forward", "tile_set_forward", Shading::Forward},
      {&material, render::MeshShader::Btf, ", BTF compressed " + std::to_string(size) + "² C=5", "compressed"},
      {&material, render::MeshShader::Plain, ", plain texture", "plain", Shading::Forward},
      {&tile_material, render::MeshShader::Btf, ", tile set, nearest mip level", "tile_set_nearest_level",
       Shading::Deferred, true},
      {&tile_material, render::MeshShader::Btf, ", tile set, triplanar mapping", "tile_set_triplanar",
       Shading::Deferred, false, &torus_triplanar}};
  const std::string load_before = load_average();
  PassTimings t = time_passes(ctx, passes, torus, scene, frames, where, extra);
  profile_tile_set(ctx, tile_material, torus, scene, frames, t.cpu_ms[0], load_before, extra);
  print_ratios(t, extra);
  t.rows.push_back(bench_environment(ctx, tile_material, torus, scene, frames, where, t.timings[0], scratch, extra));
  extra["render_tile_set_gpu_bytes"] = tile_material.size().total_bytes();
  extra["render_materialised_1024_bytes"] = render::material_gpu_size(1024, 1024, 81, 81, 5).total_bytes();
  std::printf("render: tile-set material on the GPU %.2f MiB; a 1024² 81-view material at C=5 would need %.1f MiB\n",
              static_cast<double>(tile_material.size().total_bytes()) / (1 << 20),
              static_cast<double>(render::material_gpu_size(1024, 1024, 81, 81, 5).total_bytes()) / (1 << 20));
  return t.rows;
}

}  // namespace vkbtf::cli
