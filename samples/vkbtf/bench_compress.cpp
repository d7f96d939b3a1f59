// The compression rows of `vkbtf bench` (docs/performance.md): decode-only, compress per backend,
// compress_over_decode, the Gram's GFLOPS against its measured peak, peak resident memory.
#include "bench_compress.hpp"

#include <chrono>
#include <cstdio>
#include <future>

#include "btf/image_folder.hpp"
#include "compress/pca.hpp"
#include "core/resources.hpp"
#include "gpu/context.hpp"

namespace fs = std::filesystem;

namespace vkbtf::cli {
namespace {

std::string folder_label(const ImageFolderSource& source) {
  return std::to_string(source.info().width) + "², " + std::to_string(source.info().views.size()) + "x" +
         std::to_string(source.info().lights.size()) + " PNG";
}

// Every view decoded by the compressor's reader, the next view read ahead on its own thread while
// the current one is handed over, exactly as compress_btf does, with no arithmetic.
Row bench_decode(const fs::path& folder) {
  reset_peak_resident();
  ImageFolderSource source(folder);
  const std::size_t views = source.info().views.size();
  const double t0 = now_seconds();
  std::future<std::vector<Image>> next = std::async(std::launch::async, [&source] { return source.read_view(0); });
  std::size_t values = 0;
  for (std::size_t v = 0; v < views; ++v) {
    const std::vector<Image> images = next.get();
    if (v + 1 < views) next = std::async(std::launch::async, [&source, v] { return source.read_view(v + 1); });
    for (const Image& im : images) values += im.rgb.size();
  }
  const double t = now_seconds() - t0;
  Row r;
  r.stage = "decode";
  r.config = folder_label(source) + ", compressor's reader";
  r.seconds = t;
  r.rate = static_cast<double>(source.info().image_count()) / t;
  r.unit = "images/s";
  r.peak_bytes = peak_resident_bytes();
  return values > 0 ? r : Row{};
}

}  // namespace

Row bench_compress_one(const fs::path& folder, const fs::path& out, gpu::ComputeBackend backend, gpu::Context* ctx,
                       nlohmann::json& stages, const std::string& key) {
  reset_peak_resident();
  ImageFolderSource source(folder);
  CompressOptions opts;
  opts.components = 5;
  opts.backend = backend;
  opts.gpu_context = ctx;
  const double t0 = now_seconds();
  const CompressReport report = compress_btf_to_file(source, opts, out);
  const double t = now_seconds() - t0;
  Row r;
  r.stage = "compress";
  r.config = folder_label(source) + ", C=5, " + to_string(backend) +
             (backend == gpu::ComputeBackend::Auto ? " (" + report.backend + ")" : "");
  r.seconds = t;
  r.rate = static_cast<double>(source.info().image_count()) / t;
  r.unit = "images/s";
  r.peak_bytes = peak_resident_bytes();
  stages[key] = {{"backend", report.backend},
                 {"backend_reason", report.backend_reason},
                 {"read", report.seconds.read},
                 {"gram", report.seconds.gram},
                 {"gram_kernel", report.seconds.gram_kernel},
                 {"gram_gflops", report.gram_gflops},
                 {"eigen", report.seconds.eigen},
                 {"project", report.seconds.project},
                 {"error", report.seconds.error},
                 {"write", report.seconds.write},
                 {"total", t},
                 {"relative_error", report.relative_error},
                 {"derived_error_check", report.derived_error_check},
                 {"peak_resident_bytes", r.peak_bytes}};
  return r;
}

nlohmann::json bench_compress_folder(gpu::Context& ctx, const fs::path& folder, const fs::path& scratch,
                                     std::vector<Row>& rows) {
  nlohmann::json j, stages;
  // Decode-only first and last around the compressions, so a change of load shows as a spread.
  const Row decode_before = bench_decode(folder);
  rows.push_back(decode_before);
  const Row automatic =
      bench_compress_one(folder, scratch / "auto.exr", gpu::ComputeBackend::Auto, &ctx, stages, "auto");
  rows.push_back(automatic);
  const Row cpu = bench_compress_one(folder, scratch / "cpu.exr", gpu::ComputeBackend::Cpu, nullptr, stages, "cpu");
  rows.push_back(cpu);
  const Row gpu = bench_compress_one(folder, scratch / "gpu.exr", gpu::ComputeBackend::Gpu, &ctx, stages, "gpu");
  rows.push_back(gpu);
  const Row decode_after = bench_decode(folder);
  rows.push_back(decode_after);
  const double decode = 0.5 * (decode_before.seconds + decode_after.seconds);

  ImageFolderSource source(folder);
  const std::size_t p = source.info().texels() * 3, lights = source.info().lights.size();
  const double peak = cpu_gram_peak_gflops(p, lights);
  const double gram = stages["cpu"]["gram_gflops"].get<double>();
  j["compress_stages_seconds"] = stages;
  j["compress_decode_seconds"] = {decode_before.seconds, decode_after.seconds};
  j["compress_over_decode"] = automatic.seconds / decode;
  j["compress_cpu_over_decode"] = cpu.seconds / decode;
  j["compress_gpu_over_decode"] = gpu.seconds / decode;
  j["compress_cpu_seconds_over_gpu_seconds"] = cpu.seconds / gpu.seconds;
  j["compress_gram_gflops"] = gram;
  j["compress_gram_peak_gflops"] = peak;
  j["compress_gram_fraction_of_peak"] = peak > 0 ? gram / peak : 0.0;
  j["compress_peak_resident_bytes"] = automatic.peak_bytes;
  j["compress_backend_auto"] = stages["auto"]["backend"];
  std::printf(
      "compress: decode alone %.2f s before, %.2f s after; compress (auto → %s) %.2f s: compress_over_decode "
      "%.2f (cpu %.2f, gpu %.2f; same run)\n",
      decode_before.seconds, decode_after.seconds, stages["auto"]["backend"].get<std::string>().c_str(),
      automatic.seconds, automatic.seconds / decode, cpu.seconds / decode, gpu.seconds / decode);
  std::printf(
      "compress: CPU Gram %.1f GFLOPS against a measured peak of %.1f GFLOPS (double-precision rank-k update "
      "of %zu x %zu, every core): %.0f %%\n",
      gram, peak, p, lights, 100.0 * (peak > 0 ? gram / peak : 0.0));
  std::printf("compress: auto chose %s: %s\n", stages["auto"]["backend"].get<std::string>().c_str(),
              stages["auto"]["backend_reason"].get<std::string>().c_str());
  return j;
}

}  // namespace vkbtf::cli
