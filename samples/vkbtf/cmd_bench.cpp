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
#include "bench_render.hpp"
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

// The generator's throughput rows at `small`² (GPU and CPU backends; leather and pebbles, measured
// and direct lighting), appended to `rows`, and the ratios measured in the same run.
struct GeneratorFigures {
  double gpu_over_cpu = 0;
  double measured_over_direct[2] = {0, 0}, pebbles_measured_over_direct[2] = {0, 0};  // time, gpu and cpu
};
GeneratorFigures bench_generator(gpu::Context& ctx, int small, std::vector<Row>& rows) {
  const std::size_t all_views = bonn81().size();
  const std::size_t first = rows.size();
  GeneratorFigures g;
  rows.push_back(bench_generate(std::to_string(small) + "², 81x81, gpu, in memory", small, all_views,
                                gpu::ComputeBackend::Gpu, &ctx, nullptr));
  rows.push_back(bench_generate(std::to_string(small) + "², 81x81, cpu, in memory", small, all_views,
                                gpu::ComputeBackend::Cpu, nullptr, nullptr));
  g.gpu_over_cpu = rows[first].rate / rows[first + 1].rate;
  // The direct lighting model (the generator before the bounce) in the same run, for the cost of the bounce.
  rows.push_back(bench_generate(std::to_string(small) + "², 81x81, gpu, in memory, direct", small, all_views,
                                gpu::ComputeBackend::Gpu, &ctx, nullptr, GeneratorLighting::Direct));
  rows.push_back(bench_generate(std::to_string(small) + "², 81x81, cpu, in memory, direct", small, all_views,
                                gpu::ComputeBackend::Cpu, nullptr, nullptr, GeneratorLighting::Direct));
  g.measured_over_direct[0] = rows[first].seconds / rows[first + 2].seconds;
  g.measured_over_direct[1] = rows[first + 1].seconds / rows[first + 3].seconds;
  // Pebbles: the tallest relief, hence the widest margins and the costliest bounce.
  for (const auto lighting : {GeneratorLighting::Measured, GeneratorLighting::Direct})
    for (const auto backend : {gpu::ComputeBackend::Gpu, gpu::ComputeBackend::Cpu})
      rows.push_back(bench_generate(std::to_string(small) + "² pebbles, 81x81, " +
                                        (backend == gpu::ComputeBackend::Gpu ? "gpu" : "cpu") + ", in memory, " +
                                        lighting_name(lighting),
                                    small, all_views, backend, backend == gpu::ComputeBackend::Gpu ? &ctx : nullptr,
                                    nullptr, lighting, "pebbles"));
  g.pebbles_measured_over_direct[0] = rows[first + 4].seconds / rows[first + 6].seconds;
  g.pebbles_measured_over_direct[1] = rows[first + 5].seconds / rows[first + 7].seconds;

  return g;
}

// The compression rows: a `large`² PNG folder generated, decoded and compressed on every backend
// (bench_compress.hpp), and without `quick` a 512² folder compressed on auto for the memory
// bound; appended to `rows`. Returns the compression figures of the JSON.
nlohmann::json bench_compression(gpu::Context& ctx, bool quick, int large, const fs::path& scratch,
                                 std::vector<Row>& rows) {
  const std::size_t all_views = bonn81().size();
  const fs::path folder = scratch / "generated";
  nlohmann::json compress_figures;
  rows.push_back(bench_generate(std::to_string(large) + "², 81x81, gpu, PNG folder", large, all_views,
                                gpu::ComputeBackend::Gpu, &ctx, &folder));
  compress_figures = bench_compress_folder(ctx, folder, scratch, rows);
  std::error_code removed;
  fs::remove_all(folder, removed);
  if (!quick) {  // the memory bound at 512²: its own folder, compressed on the default backend
    const fs::path wide = scratch / "generated-512";
    rows.push_back(
        bench_generate("512², 81x81, gpu, PNG folder", 512, all_views, gpu::ComputeBackend::Gpu, &ctx, &wide));
    nlohmann::json wide_stages;
    rows.push_back(
        bench_compress_one(wide, scratch / "wide.exr", gpu::ComputeBackend::Auto, &ctx, wide_stages, "auto"));
    compress_figures["compress_512_peak_resident_bytes"] = rows.back().peak_bytes;
    compress_figures["compress_512_seconds"] = rows.back().seconds;
    compress_figures["compress_512_stages_seconds"] = wide_stages;
    fs::remove_all(wide, removed);
  }

  return compress_figures;
}

// The compression summary lines under the table.
void print_compression(const nlohmann::json& compress_figures, int large) {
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
  const bool everything = o.only.empty();  // --only render | compress: those rows alone
  const bool with_render = everything || o.only == "render";
  const bool with_compress = everything || o.only == "compress";
  const bool with_realism = everything || o.only == "realism";
  const bool with_generate = everything || o.only == "generate";
  const bool with_gltf = everything || o.only == "gltf";
  const bool with_synthesis = everything || o.only == "synthesis";
  std::fprintf(stderr, "bench: device %s\n", ctx->properties().deviceName);
  GeneratorFigures generator;
  if (with_generate) generator = bench_generator(*ctx, small, rows);
  const fs::path scratch = fs::temp_directory_path() / ("vkbtf-bench-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  nlohmann::json render_extra;
  if (with_render)
    for (Row& r : bench_render(*ctx, o.quick, scratch, render_extra)) rows.push_back(std::move(r));
  nlohmann::json synthesis, realism;
  nlohmann::json compress_figures;
  if (with_compress) compress_figures = bench_compression(*ctx, o.quick, large, scratch, rows);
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
    std::printf("generator GPU/CPU throughput ratio at %d²: %.2f (same run)\n", small, generator.gpu_over_cpu);
    std::printf(
        "generator time, measured / direct lighting at %d²: leather gpu %.2f, cpu %.2f; pebbles gpu %.2f, "
        "cpu %.2f (same run)\n",
        small, generator.measured_over_direct[0], generator.measured_over_direct[1],
        generator.pebbles_measured_over_direct[0], generator.pebbles_measured_over_direct[1]);
  }
  if (with_compress) print_compression(compress_figures, large);
  nlohmann::json j;
  j["vkbtf_version"] = kVersion;
  j["device"] = ctx->properties().deviceName;
  j["cpu_threads"] = static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN));
  j["quick"] = o.quick;
  if (!everything) j["only"] = o.only;
  for (const auto& [k, v] : render_extra.items()) j[k] = v;
  if (with_generate) {
    j["generator_gpu_over_cpu"] = generator.gpu_over_cpu;
    j["generator_measured_over_direct_seconds"] = {
        {"leather", {{"gpu", generator.measured_over_direct[0]}, {"cpu", generator.measured_over_direct[1]}}},
        {"pebbles",
         {{"gpu", generator.pebbles_measured_over_direct[0]}, {"cpu", generator.pebbles_measured_over_direct[1]}}}};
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
