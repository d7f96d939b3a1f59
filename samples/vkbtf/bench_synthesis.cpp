// `vkbtf bench` synthesis rows: 128² leather, bonn81 × bonn81, C = 5 compressed, 16 tiles of 64²
// (quick: 64², test13, 32²); the overlap errors of the same 256 candidate sets scored on the GPU
// and on the CPU in this run; quality of knit, leather, pebbles, weave (128², test13, T = 32).
#include "bench_synthesis.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>

#include "btf/generator/generator.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "gpu/context.hpp"
#include "synth/compressed_features.hpp"
#include "synth/gpu_overlap_scorer.hpp"
#include "synth/synthesize.hpp"

namespace fs = std::filesystem;

namespace vkbtf::cli {
namespace {

double wall() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

fs::path make_input(gpu::Context& ctx, const std::string& material, int size, const DirectionSet& dirs,
                    const fs::path& out) {
  GeneratedBtf source(MaterialParams{material, 1, size}, dirs, dirs, gpu::ComputeBackend::Gpu, &ctx);
  CompressOptions options;
  options.components = 5;
  options.backend = gpu::ComputeBackend::Gpu;
  options.gpu_context = &ctx;
  (void)compress_btf_to_file(source, options, out);
  return out;
}

}  // namespace

nlohmann::json bench_synthesis(gpu::Context& ctx, bool quick, const fs::path& scratch) {
  nlohmann::json j;
  const int size = quick ? 64 : 128;
  const DirectionSet dirs = quick ? test13() : bonn81();
  double t = wall();
  const fs::path input = make_input(ctx, "leather", size, dirs, scratch / "leather.exr");
  const double setup = wall() - t;

  // The defaults of `vkbtf synthesize`: T = 32, overlap 4 at 64²; T = 64, overlap 8 at 128²; ε auto.
  synth::SynthesizeOptions o = synth::resolve_synthesize_options(synth::SynthesizeOptions{}, size, size);
  const int tile = o.tile_size, overlap = o.overlap;
  o.backend = gpu::ComputeBackend::Gpu;
  o.gpu_context = &ctx;
  const synth::SynthesisReport r = synth::synthesize_tile_set(input, scratch / "tiles.exr", o);
  const std::string config = std::to_string(size) + "², " + dirs.name() + ", C = 5, T = " + std::to_string(tile) +
                             ", " + std::to_string(o.tries) + " tries, gpu scorer";

  // The error evaluation alone, both scorers on the same candidate sets, in this run.
  const CompressedBtf file(input);
  const synth::FeatureImage features = synth::compressed_feature_image(file, synth::ViewWeighting::uniform);
  const synth::TileGeometry geometry(tile, overlap, size, size);
  std::vector<synth::CandidateSet> sets;
  for (int i = 0; i < o.tries; ++i) sets.push_back(synth::draw_candidate(geometry, 9, i));
  std::vector<synth::OverlapScores> scores;
  synth::GpuOverlapScorer gpu_scorer(ctx, features, geometry);
  gpu_scorer.score({sets.begin(), sets.begin() + 8}, scores);  // pipeline warm-up
  double c = cpu();
  t = wall();
  gpu_scorer.score(sets, scores);
  const double gpu_wall = wall() - t, gpu_cpu = cpu() - c;
  synth::CpuOverlapScorer cpu_scorer(features, geometry);
  c = cpu();
  t = wall();
  cpu_scorer.score(sets, scores);
  const double cpu_wall = wall() - t, cpu_cpu = cpu() - c;

  std::printf("\nsynthesis: %s (input generated and compressed in %.2f s, not counted)\n", config.c_str(), setup);
  std::printf(
      "  seconds: features %.2f, search %.2f, seams %.2f, interiors %.2f, atlas %.2f, write %.2f, quality %.2f, "
      "pictures %.2f; whole stage %.2f\n",
      r.seconds.features, r.seconds.search, r.seconds.seams, r.seconds.interiors, r.seconds.atlas, r.seconds.write,
      r.seconds.quality, r.seconds.pictures, r.seconds.total);
  // Building the tile set, from the compressed exemplar (read into memory) to the tile set in
  // memory: features, search, seams, interiors, atlas; not the file write, the quality figures or
  // the pictures. The whole stage adds those three.
  const double build = r.seconds.features + r.seconds.search + r.seconds.seams + r.seconds.interiors + r.seconds.atlas;
  std::printf("  synthesize_%d_seconds (build the 16 tiles; no write, quality or pictures) %.2f; whole stage %.2f\n",
              size, build, r.seconds.total);
  std::printf("  search: %d of %d accepted, max d/d_max %.3f at epsilon %g%s (random-pair epsilon %.3f)\n",
              r.accepted_count, r.tries, r.max_ratio, r.epsilon, r.epsilon_auto ? " (auto)" : "",
              r.random_pair_epsilon);
  std::printf(
      "  overlap errors of %d sets: GPU %.3f s wall (%.3f CPU s), CPU %.3f s wall (%.3f CPU s): GPU/CPU time ratio "
      "%.3f\n",
      o.tries, gpu_wall, gpu_cpu, cpu_wall, cpu_cpu, gpu_wall / cpu_wall);
  j["config"] = config;
  j["rows"] = {{"synthesize_" + std::to_string(size) + "_seconds", build},
               {"synthesize_" + std::to_string(size) + "_stage_seconds", r.seconds.total}};
  j["setup_seconds"] = setup;
  j["seconds"] = nlohmann::json::parse(r.to_json())["seconds"];
  j["search"] = nlohmann::json::parse(r.to_json())["search"];
  j["scoring"] = {{"sets", o.tries},
                  {"gpu_wall_seconds", gpu_wall},
                  {"gpu_process_cpu_seconds", gpu_cpu},
                  {"cpu_wall_seconds", cpu_wall},
                  {"cpu_process_cpu_seconds", cpu_cpu},
                  {"gpu_over_cpu_time", gpu_wall / cpu_wall},
                  {"gpu_timestamp_seconds", gpu_scorer.gpu_seconds()}};

  // Quality of every material (the gates of the tests apply to leather and pebbles only).
  std::printf(
      "  quality (%d², test13, T = 32, 512² tiling, 16 pairs): material, seam ratio, edge ratio, autocorrelation at T "
      "(same-source fraction), histogram distance\n",
      quick ? 64 : 128);
  for (const std::string material : {"knit", "leather", "pebbles", "weave"}) {
    const fs::path in = make_input(ctx, material, quick ? 64 : 128, test13(), scratch / (material + "-q.exr"));
    synth::SynthesizeOptions q;
    q.tile_size = 32;
    q.overlap = 4;
    q.tries = 64;
    q.seed = 3;
    q.backend = gpu::ComputeBackend::Gpu;
    q.gpu_context = &ctx;
    q.pictures = false;
    const synth::QualityReport qr = synth::synthesize_tile_set(in, scratch / (material + "-tiles.exr"), q).quality;
    std::printf("    %-8s %.3f %.3f %.3f (%.3f) %.3f%s\n", material.c_str(), qr.seam_gradient_ratio.mean,
                qr.edge_gradient_ratio.mean, qr.autocorrelation.mean, qr.same_source_fraction,
                qr.histogram_distance.mean,
                material == "knit" || material == "weave" ? "  (structured: reported, not gated)" : "");
    j["quality"][material] = {{"seam_gradient_ratio", qr.seam_gradient_ratio.mean},
                              {"edge_gradient_ratio", qr.edge_gradient_ratio.mean},
                              {"autocorrelation_lag_T", qr.autocorrelation.mean},
                              {"same_source_fraction_lag_T", qr.same_source_fraction},
                              {"histogram_distance", qr.histogram_distance.mean}};
  }
  return j;
}

}  // namespace vkbtf::cli
