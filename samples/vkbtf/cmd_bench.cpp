// `vkbtf bench`: measures each stage, prints a table and writes JSON. Ratios (GPU path vs CPU
// path) are measured in the same run; the machine and device are recorded beside the figures.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "bench_compress.hpp"
#include "bench_realism.hpp"
#include "bench_synthesis.hpp"
#include "btf/generator/generator.hpp"
#include "btf/image_folder.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "io/gltf_mesh.hpp"
#include "io/gltf_write.hpp"
#include "io/mesh_builtin.hpp"
#include "io/mesh_triplanar.hpp"
#include "io/image_io.hpp"
#include "io/mesh_vase.hpp"
#include "render/environment.hpp"
#include "render/environment_render.hpp"
#include "render/headless.hpp"
#include "synth/synthesize.hpp"
#include "synth/tileset_file.hpp"
#include "commands.hpp"
#include "core/atomic_output.hpp"
#include "core/resources.hpp"
#include "gpu/context.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;

namespace vkbtf::cli {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The 1, 5 and 15 minute load averages of the machine (what else ran beside the figures).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

// Generates `views` views of a material and returns the time; the images are dropped (or written when sink != null).
Row bench_generate(const std::string& label, int size, std::size_t views_to_run, gpu::ComputeBackend backend,
                   gpu::Context* ctx, const fs::path* folder, GeneratorLighting lighting = GeneratorLighting::Measured,
                   const std::string& material = "leather") {
  const DirectionSet dirs = bonn81();
  GeneratedBtf source(MaterialParams{material, 1, size, lighting}, dirs, dirs, backend, ctx);
  std::unique_ptr<ImageFolderWriter> writer;
  if (folder) writer = std::make_unique<ImageFolderWriter>(*folder, source.info(), ImageFolderFormat::Png8);
  // Warm-up (pipeline compilation, bounce table, light maps) is part of a real run: it is included.
  const double t0 = now_seconds();
  std::size_t images = 0;
  for (std::size_t v = 0; v < views_to_run; ++v) {
    const auto view_images = source.read_view(v);
    images += view_images.size();
    if (writer) writer->write_view(v, view_images);
  }
  if (writer) writer->finish();
  const double t = now_seconds() - t0;
  Row r;
  r.stage = "generate";
  r.config = label;
  r.seconds = t;
  r.rate = static_cast<double>(images) / t;
  r.unit = "images/s";
  r.peak_bytes = peak_resident_bytes();
  return r;
}

// Rendering: frames per second of the BTF shader (deferred, the default of `vkbtf render`, and
// forward, the path a host embeds) and, in the same run, of a one-fetch Lambert shader on the
// same mesh and view; GPU time per pass from timestamps (2 warm-up frames, then the mean of the
// timed ones; each frame one submission and wait); then the profile of the deferred tile-set
// frame from resolve variants cut after each part.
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
  const int warmup = 2, frames = quick ? 2 : 8;
  std::vector<Row> rows;
  const std::string where = std::to_string(scene.width) + "x" + std::to_string(scene.height) + ", torus " +
                            std::to_string(torus.triangle_count()) + " tris";
  using Shading = render::SceneParams::Shading;
  struct Pass {
    const render::MaterialGpu* material;
    render::MeshShader shader;
    std::string label, key;
    Shading shading = Shading::Deferred;
    bool nearest_mip_level = false;
    const Mesh* mesh = nullptr;  // the torus with its UVs when null
  };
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
  std::vector<double> gpu_ms, cpu_ms;
  std::vector<render::FrameTiming> timings;
  for (const Pass& p : passes) {
    render::SceneParams pass_scene = scene;
    pass_scene.shading = p.shading;
    pass_scene.nearest_mip_level = p.nearest_mip_level;
    const render::FrameTiming t =
        render::time_mesh_frames(ctx, *p.material, p.mesh ? *p.mesh : torus, pass_scene, p.shader, warmup, frames);
    Row r;
    r.stage = "render";
    r.config = where + p.label;
    r.seconds = t.wall_ms * t.frames / 1000.0;
    r.rate = 1000.0 / t.wall_ms;
    r.unit = "fps";
    r.peak_bytes = peak_resident_bytes();
    extra["render_gpu_ms_" + p.key] = t.gpu_ms;
    extra["render_cpu_ms_" + p.key] = t.cpu_ms;
    gpu_ms.push_back(t.gpu_ms);
    cpu_ms.push_back(t.cpu_ms);
    timings.push_back(t);
    std::printf("render: %s: GPU %.2f ms per frame", p.key.c_str(), t.gpu_ms);
    if (t.geometry_gpu_ms >= 0) {
      std::printf(" (G-buffer pass %.2f, resolve %.2f)", t.geometry_gpu_ms, t.resolve_gpu_ms);
      extra["render_gpu_ms_geometry_" + p.key] = t.geometry_gpu_ms;
      extra["render_gpu_ms_resolve_" + p.key] = t.resolve_gpu_ms;
    }
    std::printf(", %.2f fps (frame %.2f ms), CPU time %.2f ms per frame\n", r.rate, t.wall_ms, t.cpu_ms);
    rows.push_back(r);
  }
  // Profile of the deferred tile-set frame: the same frame with the resolve cut after each part
  // (DeferredOptions::Profile, shaders/glsl/btf_resolve_profile_*.frag). On a CPU device the parts
  // are told apart by CPU time, which stays put when other programs share the cores (the GPU times
  // are printed too).
  using Profile = render::DeferredOptions::Profile;
  const std::pair<Profile, const char*> variants[] = {
      {Profile::GeometryOnly, "geometry"}, {Profile::Locate, "locate"}, {Profile::Coefficients, "coefficients"}};
  std::vector<double> profile;
  std::string profile_gpu;
  for (const auto& [variant, key] : variants) {
    const render::FrameTiming t =
        render::time_mesh_frames(ctx, tile_material, torus, scene, render::MeshShader::Btf, warmup, frames, variant);
    extra[std::string("render_profile_gpu_ms_") + key] = t.gpu_ms;
    extra[std::string("render_profile_cpu_ms_") + key] = t.cpu_ms;
    profile.push_back(t.cpu_ms);
    profile_gpu += std::string(profile_gpu.empty() ? "" : ", ") + key + " " + std::to_string(std::lround(t.gpu_ms));
  }
  const std::string load_after = load_average();
  const double full = cpu_ms[0], geometry = profile[0], locate = profile[1] - profile[0],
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
  const auto ratios = [&](std::size_t a, std::size_t b, const std::string& key, const char* what) {
    extra["render_" + key + "_over_plain_frame_time"] = rows[b].rate / rows[a].rate;
    extra["render_" + key + "_over_plain_gpu_time"] = gpu_ms[a] / gpu_ms[b];
    extra["render_" + key + "_over_plain_cpu_time"] = cpu_ms[a] / cpu_ms[b];
    std::printf("render: %s / plain: frame time %.2f, GPU time %.2f, CPU time %.2f (same run)\n", what,
                rows[b].rate / rows[a].rate, gpu_ms[a] / gpu_ms[b], cpu_ms[a] / cpu_ms[b]);
  };
  ratios(0, 3, "tile_set", "tile set (deferred)");
  ratios(1, 3, "tile_set_forward", "tile set (forward)");
  ratios(4, 3, "tile_set_nearest_level", "tile set (deferred, nearest mip level)");
  ratios(5, 3, "tile_set_triplanar", "tile set (deferred, triplanar mapping)");
  extra["render_triplanar_over_uv_cpu_time"] = cpu_ms[5] / cpu_ms[0];
  std::printf("render: triplanar / UV mapping (tile set, deferred): CPU time %.2f (same run)\n", cpu_ms[5] / cpu_ms[0]);
  // Image-based lighting (docs/environment.md): load and prepare a 512 × 256 map (the procedural
  // sky, written first), then the tile-set frame lit by its light set alone, against row 0's
  // one-light frame.
  write_exr(scratch / "render-sky.exr", render::generate_sky(512));
  const double env_start = now_seconds();
  const render::EnvironmentMap sky = render::load_environment(scratch / "render-sky.exr");
  const std::vector<render::EnvironmentLight> sky_lights = render::environment_lights(sky.image, {});
  const double env_prepare = now_seconds() - env_start;
  extra["env_prepare_seconds"] = env_prepare;
  render::SceneParams env_scene = scene;
  env_scene.lights.clear();
  const render::FrameTiming env_t =
      render::time_mesh_frames_lit(ctx, tile_material, torus, env_scene, sky_lights, warmup, frames);
  Row env_row;
  env_row.stage = "render";
  env_row.config =
      where + ", tile set under the procedural sky (" + std::to_string(sky_lights.size()) + " lights, one pass)";
  env_row.seconds = env_t.wall_ms * env_t.frames / 1000.0;
  env_row.rate = 1000.0 / env_t.wall_ms;
  env_row.unit = "fps";
  env_row.peak_bytes = peak_resident_bytes();
  rows.push_back(env_row);
  extra["render_env_over_tile_set_frame_time"] = env_t.wall_ms / timings[0].wall_ms;
  extra["render_env_over_tile_set_cpu_time"] = env_t.cpu_ms / timings[0].cpu_ms;
  std::printf(
      "render: environment: load + prepare 512x256 %.3f s; sky frame %.2f ms = %.2f x the tile-set frame "
      "(CPU time %.2f x)\n",
      env_prepare, env_t.wall_ms, env_t.wall_ms / timings[0].wall_ms, env_t.cpu_ms / timings[0].cpu_ms);
  extra["render_tile_set_gpu_bytes"] = tile_material.size().total_bytes();
  extra["render_materialised_1024_bytes"] = render::material_gpu_size(1024, 1024, 81, 81, 5).total_bytes();
  std::printf("render: tile-set material on the GPU %.2f MiB; a 1024² 81-view material at C=5 would need %.1f MiB\n",
              static_cast<double>(tile_material.size().total_bytes()) / (1 << 20),
              static_cast<double>(render::material_gpu_size(1024, 1024, 81, 81, 5).total_bytes()) / (1 << 20));
  return rows;
}

// Loading and preparing a 1-million-triangle .glb (the vase at 1024 × 490 segments, written here
// without tangents): parse, accessors, node transform, validation and tangent generation; with
// `triplanar` the triplanar mapping's node frames replace the file's UVs (no tangents).
Row bench_gltf_load(const fs::path& scratch, bool triplanar, std::size_t* triangles) {
  const fs::path file = scratch / "vase_1m.glb";
  if (!fs::exists(file)) {
    GlbNode node;
    node.translation = {0, 0.1, 0};
    node.write_tangents = false;
    write_glb(make_vase_mesh(1024, 490), file, node);
  }
  const double t0 = now_seconds();
  const Mesh m = load_gltf_mesh(file, {triplanar ? MeshMapping::Triplanar : MeshMapping::Uv});
  const double t = now_seconds() - t0;
  *triangles = m.triangle_count();
  Row r;
  r.stage = "gltf_load";
  r.config =
      std::to_string(m.triangle_count()) + " tri .glb, " + (triplanar ? "triplanar node frames" : "UVs + tangents");
  r.seconds = t;
  r.rate = static_cast<double>(m.triangle_count()) / t / 1e6;
  r.unit = "Mtri/s";
  r.peak_bytes = peak_resident_bytes();
  return r;
}

}  // namespace

int run_bench(const BenchOptions& o) {
  // Line-buffered: the table's lines and the progress lines (stderr) of the stages interleave
  // whole even when both go to one file.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  {
    AtomicOutput probe(o.out_json);  // an unwritable JSON path fails before the minutes of work
  }
  auto ctx = gpu::Context::create();
  std::vector<Row> rows;
  const int small = o.quick ? 32 : 64;
  const int large = o.quick ? 64 : 256;
  const std::size_t all_views = bonn81().size();
  const bool everything = o.only.empty();  // --only render | compress: those rows alone
  const bool with_render = everything || o.only == "render";
  const bool with_compress = everything || o.only == "compress";
  const bool with_realism = everything || o.only == "realism";
  const bool with_generate = everything || o.only == "generate";
  const bool with_gltf = everything || o.only == "gltf";
  const bool with_synthesis = everything || o.only == "synthesis";
  std::fprintf(stderr, "bench: device %s\n", ctx->properties().deviceName);
  double ratio = 0;
  double measured_over_direct[2] = {0, 0}, pebbles_measured_over_direct[2] = {0, 0};  // time, gpu and cpu
  if (with_generate) {
    rows.push_back(bench_generate(std::to_string(small) + "², 81x81, gpu, in memory", small, all_views,
                                  gpu::ComputeBackend::Gpu, ctx.get(), nullptr));
    rows.push_back(bench_generate(std::to_string(small) + "², 81x81, cpu, in memory", small, all_views,
                                  gpu::ComputeBackend::Cpu, nullptr, nullptr));
    ratio = rows[0].rate / rows[1].rate;
    // The direct lighting model (the generator before the bounce) in the same run, for the cost of the bounce.
    rows.push_back(bench_generate(std::to_string(small) + "², 81x81, gpu, in memory, direct", small, all_views,
                                  gpu::ComputeBackend::Gpu, ctx.get(), nullptr, GeneratorLighting::Direct));
    rows.push_back(bench_generate(std::to_string(small) + "², 81x81, cpu, in memory, direct", small, all_views,
                                  gpu::ComputeBackend::Cpu, nullptr, nullptr, GeneratorLighting::Direct));
    measured_over_direct[0] = rows[0].seconds / rows[2].seconds;
    measured_over_direct[1] = rows[1].seconds / rows[3].seconds;
    // Pebbles: the tallest relief, hence the widest margins and the costliest bounce.
    for (const auto lighting : {GeneratorLighting::Measured, GeneratorLighting::Direct})
      for (const auto backend : {gpu::ComputeBackend::Gpu, gpu::ComputeBackend::Cpu})
        rows.push_back(bench_generate(
            std::to_string(small) + "² pebbles, 81x81, " + (backend == gpu::ComputeBackend::Gpu ? "gpu" : "cpu") +
                ", in memory, " + lighting_name(lighting),
            small, all_views, backend, backend == gpu::ComputeBackend::Gpu ? ctx.get() : nullptr, nullptr, lighting,
            "pebbles"));
    pebbles_measured_over_direct[0] = rows[4].seconds / rows[6].seconds;
    pebbles_measured_over_direct[1] = rows[5].seconds / rows[7].seconds;
  }
  const fs::path scratch = fs::temp_directory_path() / ("vkbtf-bench-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const fs::path folder = scratch / "generated";
  nlohmann::json render_extra;
  if (with_render)
    for (Row& r : bench_render(*ctx, o.quick, scratch, render_extra)) rows.push_back(std::move(r));
  nlohmann::json synthesis, realism;
  nlohmann::json compress_figures;
  if (with_compress) {
    rows.push_back(bench_generate(std::to_string(large) + "², 81x81, gpu, PNG folder", large, all_views,
                                  gpu::ComputeBackend::Gpu, ctx.get(), &folder));
    compress_figures = bench_compress_folder(*ctx, folder, scratch, rows);
    std::error_code removed;
    fs::remove_all(folder, removed);
    if (!o.quick) {  // the memory bound at 512²: its own folder, compressed on the default backend
      const fs::path wide = scratch / "generated-512";
      rows.push_back(
          bench_generate("512², 81x81, gpu, PNG folder", 512, all_views, gpu::ComputeBackend::Gpu, ctx.get(), &wide));
      nlohmann::json wide_stages;
      rows.push_back(
          bench_compress_one(wide, scratch / "wide.exr", gpu::ComputeBackend::Auto, ctx.get(), wide_stages, "auto"));
      compress_figures["compress_512_peak_resident_bytes"] = rows.back().peak_bytes;
      compress_figures["compress_512_seconds"] = rows.back().seconds;
      compress_figures["compress_512_stages_seconds"] = wide_stages;
      fs::remove_all(wide, removed);
    }
  }
  if (with_realism) realism = bench_realism(*ctx, o.quick, lighting_by_name(o.lighting), o.camera_blur, scratch);
  double gltf_seconds = 0, gltf_triplanar_seconds = 0;
  std::size_t gltf_triangles = 0;
  if (with_gltf) {
    rows.push_back(bench_gltf_load(scratch, false, &gltf_triangles));
    gltf_seconds = rows.back().seconds;
    rows.push_back(bench_gltf_load(scratch, true, &gltf_triangles));
    gltf_triplanar_seconds = rows.back().seconds;
  }
  if (with_synthesis) {
    const fs::path synth_scratch = scratch / "synthesis";
    fs::create_directories(synth_scratch);
    synthesis = bench_synthesis(*ctx, o.quick, synth_scratch);
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);

  std::printf("%-10s %-40s %10s %14s %12s\n", "stage", "configuration", "seconds", "rate", "peak RSS");
  for (const auto& r : rows)
    std::printf("%-10s %-40s %10.2f %10.1f %s %9.0f MiB\n", r.stage.c_str(), r.config.c_str(), r.seconds, r.rate,
                r.unit.c_str(), static_cast<double>(r.peak_bytes) / (1 << 20));
  if (with_generate) {
    std::printf("generator GPU/CPU throughput ratio at %d²: %.2f (same run)\n", small, ratio);
    std::printf(
        "generator time, measured / direct lighting at %d²: leather gpu %.2f, cpu %.2f; pebbles gpu %.2f, "
        "cpu %.2f (same run)\n",
        small, measured_over_direct[0], measured_over_direct[1], pebbles_measured_over_direct[0],
        pebbles_measured_over_direct[1]);
  }
  if (with_compress) {
    std::printf("compress stages (s):");
    for (const auto& [key, st] : compress_figures["compress_stages_seconds"].items())
      std::printf("  %s (%s): read %.2f gram %.2f (kernel %.2f) eigen %.2f project %.2f error %.2f write %.2f;",
                  key.c_str(), st["backend"].get<std::string>().c_str(), st["read"].get<double>(),
                  st["gram"].get<double>(), st["gram_kernel"].get<double>(), st["eigen"].get<double>(),
                  st["project"].get<double>(), st["error"].get<double>(), st["write"].get<double>());
    std::printf(
        "\ncompress_over_decode at %d²: %.2f; CPU Gram %.1f of a measured %.1f GFLOPS (%.0f %%); CPU / GPU "
        "backend time %.2f (same run)\n",
        large, compress_figures["compress_over_decode"].get<double>(),
        compress_figures["compress_gram_gflops"].get<double>(),
        compress_figures["compress_gram_peak_gflops"].get<double>(),
        100.0 * compress_figures["compress_gram_fraction_of_peak"].get<double>(),
        compress_figures["compress_cpu_seconds_over_gpu_seconds"].get<double>());
    if (compress_figures.contains("compress_512_peak_resident_bytes"))
      std::printf("compress at 512²: %.1f s, peak resident %.0f MiB\n",
                  compress_figures["compress_512_seconds"].get<double>(),
                  compress_figures["compress_512_peak_resident_bytes"].get<double>() / (1 << 20));
  }
  nlohmann::json j;
  j["vkbtf_version"] = kVersion;
  j["device"] = ctx->properties().deviceName;
  j["cpu_threads"] = static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN));
  j["quick"] = o.quick;
  if (!everything) j["only"] = o.only;
  for (const auto& [k, v] : render_extra.items()) j[k] = v;
  if (with_generate) {
    j["generator_gpu_over_cpu"] = ratio;
    j["generator_measured_over_direct_seconds"] = {
        {"leather", {{"gpu", measured_over_direct[0]}, {"cpu", measured_over_direct[1]}}},
        {"pebbles", {{"gpu", pebbles_measured_over_direct[0]}, {"cpu", pebbles_measured_over_direct[1]}}}};
  }
  if (with_synthesis) {
    for (const auto& [k, v] : synthesis["rows"].items()) j[k] = v;  // the rows at the top, as the others
    synthesis.erase("rows");
    j["synthesis"] = synthesis;
  }
  if (with_compress)
    for (const auto& [k, v] : compress_figures.items()) j[k] = v;
  if (with_realism) j["realism"] = realism;
  if (with_gltf) {
    j["gltf_load_1m_seconds"] = gltf_seconds;
    j["gltf_load_1m_triplanar_seconds"] = gltf_triplanar_seconds;
    j["gltf_load_1m_triangles"] = gltf_triangles;
  }
  for (const auto& r : rows)
    j["rows"].push_back({{"stage", r.stage},
                         {"config", r.config},
                         {"seconds", r.seconds},
                         {"rate", r.rate},
                         {"unit", r.unit},
                         {"peak_resident_bytes", r.peak_bytes}});
  const std::string text = j.dump(2) + "\n";
  write_file_atomically(o.out_json, text.data(), text.size());
  return 0;
}

}  // namespace vkbtf::cli
