// `vkbtf bench --compression-table FILE.md`: compresses every built-in material (generated at
// bonn81, 81 × 81) at C = 1…16 and tabulates the measured error, the predicted one and PSNR,
// with the paper's figures beside them. The table in docs/performance.md is this command's output.
#include <cstdio>
#include <string>
#include <unistd.h>

#include "btf/generator/generator.hpp"
#include "commands.hpp"
#include "compress/pca.hpp"
#include "core/atomic_output.hpp"
#include "core/progress.hpp"
#include "gpu/context.hpp"

namespace vkbtf::cli {

int run_compression_table(const BenchOptions& o) {
  {
    AtomicOutput probe(o.compression_table);  // an unwritable path fails before the work
  }
  auto ctx = gpu::Context::create();
  const auto& materials = generator_material_names();
  constexpr int kMaxC = 16;
  std::string md;
  char line[512];
  std::snprintf(line, sizeof line,
                "Generated materials, %d² texels, bonn81 (81 views × 81 lights), seed 1, half storage, backend auto on "
                "%s. Relative error = ‖X − X̂‖_F / ‖X‖_F over the whole BTF in linear radiance, measured from "
                "the stored file; predicted = from the discarded eigenvalues; PSNR = mean over the 6561 images, "
                "8-bit sRGB scale, peak 255. Ratio = stored bytes (mean + C eigen-textures per view at half, "
                "weights at float) / raw bytes (all images at half); the paper's ratio is C/L.\n\n",
                o.table_size, ctx->device_name().c_str());
  md += line;
  md += "| C | paper's C/L |";
  for (const auto& m : materials) md += " " + m + " rel. error | " + m + " PSNR dB |";
  md += " ratio |\n|---|---|";
  for (std::size_t i = 0; i < materials.size(); ++i) md += "---|---|";
  md += "---|\n";
  std::vector<std::vector<CompressReport>> reports(materials.size());
  Progress progress("compression table", materials.size() * kMaxC, "compressions");
  const auto scratch = std::filesystem::temp_directory_path() / ("vkbtf-table-" + std::to_string(::getpid()) + ".exr");
  for (std::size_t m = 0; m < materials.size(); ++m) {
    GeneratedBtf source(MaterialParams{materials[m], 1, o.table_size}, bonn81(), bonn81(), gpu::ComputeBackend::Gpu,
                        ctx.get());
    for (int c = 1; c <= kMaxC; ++c) {
      CompressOptions opts;
      opts.components = c;
      opts.verify = true;  // PSNR over every image, as the table states
      opts.gpu_context = ctx.get();
      reports[m].push_back(compress_btf_to_file(source, opts, scratch));
      progress.advance();
    }
  }
  progress.finish();
  std::error_code ec;
  std::filesystem::remove(scratch, ec);
  for (int c = 1; c <= kMaxC; ++c) {
    std::snprintf(line, sizeof line, "| %d | %.2f %% |", c, 100.0 * c / 81.0);
    md += line;
    for (std::size_t m = 0; m < materials.size(); ++m) {
      const auto& r = reports[m][static_cast<std::size_t>(c - 1)];
      std::snprintf(line, sizeof line, " %.2f %% (pred. %.2f %%) | %.1f |", 100.0 * r.relative_error,
                    100.0 * r.predicted_relative_error, r.psnr_srgb_mean);
      md += line;
    }
    std::snprintf(line, sizeof line, " %.2f %% |\n", 100.0 * reports[0][static_cast<std::size_t>(c - 1)].ratio);
    md += line;
  }
  md += "\nThe paper (WOOL, IMPALLA): error under 2.22 % at C = 5, ratio 6.17 % (= 5/81).\n";
  write_file_atomically(o.compression_table, md.data(), md.size());
  std::fputs(md.c_str(), stdout);
  return 0;
}

}  // namespace vkbtf::cli
