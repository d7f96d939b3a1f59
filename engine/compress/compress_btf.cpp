// The streaming compressor: reads one view, runs its PCA, measures its error from what is stored,
// writes its part, and moves on; at the end the weights part and the report.
#include <chrono>
#include <future>
#include <memory>

#include <nlohmann/json.hpp>

#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "compress/pca_kernels.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "gpu/context.hpp"
#include "vkbtf_version.hpp"

namespace vkbtf {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string settings_json(const CompressOptions& o, gpu::ComputeBackend ran) {
  nlohmann::json j;
  j["components"] = o.components;
  j["storage"] = to_string(o.storage);
  j["backend"] = to_string(ran);
  j["drop_ratio"] = o.drop_ratio;
  j["library_version"] = kVersion;
  return j.dump();
}

}  // namespace

CompressReport compress_btf(BtfSource& source, const CompressOptions& options, CompressedWriter& writer,
                            Progress* progress) {
  const auto start = Clock::now();
  const BtfInfo& info = source.info();
  check_components(options.components, info.lights.size());
  const CompressedHeader& h = writer.header();
  VKBTF_CHECK(h.components == options.components && h.storage == options.storage && h.info.width == info.width &&
                  h.info.height == info.height && h.info.views.size() == info.views.size() &&
                  h.info.lights.size() == info.lights.size(),
              writer.target().string() << ": the writer was opened for another BTF or other options");
  const pca_detail::ResolvedOptions resolved(options);
  const CompressOptions& run = resolved.run;
  const gpu::BackendChoice& choice = resolved.backend.choice;
  auto kernels = pca_detail::make_kernels(run);
  pca_detail::PcaWorkspace workspace;

  CompressReport report;
  report.components = options.components;
  report.views = info.views.size();
  report.lights = info.lights.size();
  report.width = info.width;
  report.height = info.height;
  report.storage = to_string(options.storage);
  report.backend = to_string(choice.backend);
  report.backend_reason = choice.reason;
  report.source = info.source;

  StageSeconds sec;
  ReportAccumulator acc;
  // Reading ahead, the next view is read on its own thread (std::async: an exception reaches
  // get(); a pending read is waited for when the loop is left by an error); only where the
  // source allows read_view on another thread.
  const bool ahead = options.read_ahead && source.concurrent_reads();
  std::future<std::vector<Image>> next;
  auto start_read = [&](std::size_t v) {
    next = std::async(std::launch::async, [&source, v] { return source.read_view(v); });
  };
  if (ahead && info.views.size() > 0) start_read(0);
  for (std::size_t v = 0; v < info.views.size(); ++v) {
    auto t = Clock::now();  // read: the time spent reading, or waiting for the read ahead
    const std::vector<Image> images = ahead ? next.get() : source.read_view(v);
    if (ahead && v + 1 < info.views.size()) start_read(v + 1);
    sec.read += seconds_since(t);
    const std::string where = info.source + " (view " + std::to_string(v) + ")";
    VKBTF_CHECK(images.size() == info.lights.size(),
                where << ": " << images.size() << " images read, expected " << info.lights.size());
    for (const Image& im : images)
      VKBTF_CHECK(im.width == info.width && im.height == info.height, where << ": an image is " << im.width << "x"
                                                                            << im.height << ", expected " << info.width
                                                                            << "x" << info.height);
    ViewPca pca = pca_detail::pca_view_with(*kernels, workspace, images, run, where, &sec);
    t = Clock::now();
    // The derived error needs the projection summed in double (the CPU kernels); the GPU's float
    // sums are too coarse where the error is small, so there every image is rebuilt.
    if (options.verify || run.backend == gpu::ComputeBackend::Gpu) acc.add_view(images, pca);
    else acc.add_view_derived(images, pca, v);
    sec.error += seconds_since(t);
    t = Clock::now();
    writer.write_view(v, pca);
    sec.write += seconds_since(t);
    if (progress) progress->advance();
  }
  acc.finish(report);

  const std::size_t w = storage_bytes(options.storage);
  const std::size_t p = info.texels() * 3;
  report.stored_bytes = report.views * (static_cast<std::size_t>(options.components) + 1) * p * w +
                        report.views * report.lights * static_cast<std::size_t>(options.components) * sizeof(float);
  report.raw_bytes = report.views * report.lights * p * w;
  report.ratio = static_cast<double>(report.stored_bytes) / static_cast<double>(report.raw_bytes);
  report.paper_ratio = static_cast<double>(options.components) / static_cast<double>(report.lights);
  report.seconds.read = sec.read;
  report.seconds.gram = sec.gram;
  report.seconds.eigen = sec.eigen;
  report.seconds.project = sec.project;
  report.seconds.error = sec.error;
  report.seconds.write = sec.write;
  report.seconds.gram_kernel = sec.gram_kernel;
  report.gram_gflops = sec.gram_kernel > 0
                           ? static_cast<double>(report.views) * 2.0 * static_cast<double>(p) *
                                 static_cast<double>(report.lights * report.lights) / sec.gram_kernel / 1e9
                           : 0.0;
  report.seconds.total = seconds_since(start);
  return report;
}

CompressReport compress_btf_to_file(BtfSource& source, const CompressOptions& options, const std::filesystem::path& out,
                                    Progress* progress) {
  const auto start = Clock::now();
  check_components(options.components, source.info().lights.size());
  CompressedHeader header;
  header.info = source.info();
  header.components = options.components;
  header.storage = options.storage;
  // The backend is resolved here for the file's settings; compress_btf runs on the same device.
  const pca_detail::ResolvedOptions resolved(options);
  header.settings = settings_json(options, resolved.backend.choice.backend);
  CompressedWriter writer(out, header);
  CompressReport report = compress_btf(source, resolved.run, writer, progress);
  report.backend_reason = resolved.backend.choice.reason;
  const auto t = Clock::now();
  report.file_bytes = writer.commit();
  report.seconds.write += seconds_since(t);
  report.seconds.total = seconds_since(start);
  return report;
}

}  // namespace vkbtf
