// The realism rows of `vkbtf bench` (bench_realism.hpp): near-black shares and compression
// figures of the generated materials, the figures the generator's lighting model is held to.
#include "bench_realism.hpp"

#include <chrono>
#include <cstdio>
#include <string>

#include "btf/generator/generator.hpp"
#include "btf/generator/realism.hpp"
#include "compress/pca.hpp"
#include "gpu/context.hpp"

namespace vkbtf::cli {

nlohmann::json bench_realism(gpu::Context& ctx, bool quick, GeneratorLighting lighting, double camera_blur,
                             const std::filesystem::path& scratch) {
  nlohmann::json rows = nlohmann::json::array();
  const DirectionSet dirs = bonn81();
  std::size_t view0 = 0;
  for (std::size_t v = 0; v < dirs.size(); ++v)
    if (dirs[v].theta_deg < dirs[view0].theta_deg) view0 = v;
  std::printf(
      "\nrealism: bonn81, seed 1, %s lighting, camera blur σ %.2f; near-black = luminance < 2 %% of the image's 95th "
      "percentile, max over view θ %.0f° × light θ 60°–75°; compression GPU, half storage\n",
      lighting_name(lighting), camera_blur, dirs[view0].theta_deg);
  std::printf("%-9s %5s %12s %14s %12s %14s %12s %9s\n", "material", "size", "near-black", "rel.err C=5", "PSNR C=5",
              "rel.err C=16", "PSNR C=16", "gen. s");
  const std::vector<int> sizes = quick ? std::vector<int>{32} : std::vector<int>{64, 128};
  for (const auto& material : generator_material_names())
    for (const int size : sizes) {
      const auto t0 = std::chrono::steady_clock::now();
      GeneratedBtf source(MaterialParams{material, 1, size, lighting, camera_blur}, dirs, dirs,
                          gpu::ComputeBackend::Gpu, &ctx);
      NearBlackStats near_black;
      const std::vector<Image> images = source.read_view(view0);
      for (std::size_t l = 0; l < images.size(); ++l)
        if (NearBlackStats::counts(dirs[l])) near_black.add(images[l]);
      const double gen_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      nlohmann::json row = {{"material", material},
                            {"size", size},
                            {"lighting", lighting_name(lighting)},
                            {"camera_blur", camera_blur},
                            {"view_theta_deg", dirs[view0].theta_deg},
                            {"near_black_images", near_black.images()},
                            {"near_black_max_share", near_black.max()},
                            {"near_black_mean_share", near_black.mean()},
                            {"generate_view_seconds", gen_seconds}};
      double err[2] = {0, 0}, psnr[2] = {0, 0};
      const int components[2] = {5, 16};
      for (int i = 0; i < 2; ++i) {
        CompressOptions opts;
        opts.components = components[i];
        opts.verify = true;  // PSNR over every image, as the table states
        opts.gpu_context = &ctx;
        const CompressReport report = compress_btf_to_file(source, opts, scratch / "realism.exr");
        err[i] = report.relative_error;
        psnr[i] = report.psnr_srgb_mean;
        const std::string c = std::to_string(components[i]);
        row["relative_error_c" + c] = report.relative_error;
        row["psnr_srgb_mean_c" + c] = report.psnr_srgb_mean;
        row["psnr_srgb_min_c" + c] = report.psnr_srgb_min;
      }
      std::printf("%-9s %4d² %11.2f %% %12.2f %% %9.1f dB %12.2f %% %9.1f dB %9.2f\n", material.c_str(), size,
                  100.0 * near_black.max(), 100.0 * err[0], psnr[0], 100.0 * err[1], psnr[1], gen_seconds);
      rows.push_back(row);
    }
  return rows;
}

}  // namespace vkbtf::cli
