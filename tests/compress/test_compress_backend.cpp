// The compressor on its backends (auto: compute shaders on a hardware GPU, CPU kernels on a
// software device, gpu/compute_backend.hpp) and the report's per-image errors derived from the
// Gram matrix, against the same errors measured by rebuilding every image (CompressOptions::verify).
#include <catch2/catch.hpp>

#include <cmath>

#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/gpu_test_context.hpp"
#include "support.hpp"
#include "synthetic_btf.hpp"

using namespace vkbtf;
using vkbtf::test::SyntheticBtf;
using vkbtf::test::SyntheticOptions;

TEST_CASE("compress backend: the options default to auto", "[compress]") {
  CHECK(CompressOptions{}.backend == gpu::ComputeBackend::Auto);
}

TEST_CASE("compress backend: auto on a software device runs the CPU kernels, gpu still runs and agrees",
          "[compress][gpu]") {
  auto& ctx = vkbtf::test::gpu_context();
  const bool software = ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  const gpu::BackendChoice choice = gpu::choose_backend(gpu::ComputeBackend::Auto, &ctx);
  CHECK(choice.backend == (software ? gpu::ComputeBackend::Cpu : gpu::ComputeBackend::Gpu));
  CHECK(choice.reason.find(ctx.device_name()) != std::string::npos);
  if (software) CHECK(choice.reason.find("software") != std::string::npos);
  CHECK(gpu::choose_backend(gpu::ComputeBackend::Gpu, &ctx).backend == gpu::ComputeBackend::Gpu);

  vkbtf::test::ScratchDir dir("compress-backend");
  SyntheticBtf btf;
  CompressOptions o;
  o.components = 3;
  o.gpu_context = &ctx;
  const CompressReport automatic = compress_btf_to_file(btf, o, dir / "auto.exr");
  CHECK(automatic.backend == to_string(choice.backend));
  CHECK(automatic.backend_reason == choice.reason);
  CHECK(automatic.to_table().find(choice.reason) != std::string::npos);
  const CompressedBtf file(dir / "auto.exr");
  CHECK(file.header().settings.find("\"backend\":\"" + automatic.backend + "\"") != std::string::npos);

  o.backend = gpu::ComputeBackend::Gpu;
  const CompressReport gpu = compress_btf_to_file(btf, o, dir / "gpu.exr");
  o.backend = gpu::ComputeBackend::Cpu;
  const CompressReport cpu = compress_btf_to_file(btf, o, dir / "cpu.exr");
  CHECK(gpu.backend == "gpu");
  CHECK(cpu.backend == "cpu");
  CHECK(gpu.backend_reason.find("requested") != std::string::npos);
  // The same PCA on both: errors equal to well within the float Gram's rounding.
  REQUIRE(cpu.relative_error > 1e-3);
  CHECK(std::abs(gpu.relative_error / cpu.relative_error - 1.0) < 1e-3);
  CHECK(std::abs(gpu.predicted_relative_error / cpu.predicted_relative_error - 1.0) < 1e-3);
  CHECK(gpu.verified);  // on the GPU every image is rebuilt (float projection sums)
  CHECK_FALSE(cpu.verified);
}

TEST_CASE("compress report: the per-image error from the Gram equals the rebuilt one, and --verify agrees",
          "[compress]") {
  SyntheticOptions so;
  so.noise = 0.05;
  so.views = make_ring_set("test5", {{0, 1}, {30, 2}, {60, 2}});
  SyntheticBtf btf(so);
  for (const Storage storage : {Storage::Half, Storage::Float}) {
    INFO("storage " << to_string(storage));
    CompressOptions o;
    o.components = 4;
    o.storage = storage;
    o.backend = gpu::ComputeBackend::Cpu;
    // Per image, from one view's PCA: the derived error against the float reconstruction in double.
    const std::vector<Image> images = btf.read_view(1);
    const ViewPca pca = pca_view(images, o, "synthetic view 1");
    REQUIRE(pca.image_squared_error.size() == images.size());
    REQUIRE(pca.image_energy.size() == images.size());
    for (std::size_t l = 0; l < images.size(); ++l) {
      const Image rebuilt = pca.reconstruct(static_cast<int>(l));
      double sq = 0, energy = 0;
      for (std::size_t i = 0; i < rebuilt.rgb.size(); ++i) {
        const double d = static_cast<double>(images[l].rgb[i]) - rebuilt.rgb[i];
        sq += d * d;
        energy += static_cast<double>(images[l].rgb[i]) * images[l].rgb[i];
      }
      INFO("light " << l << ": derived " << pca.image_squared_error[l] << ", rebuilt " << sq);
      REQUIRE(sq > 1e-6 * energy);  // an error well above the float arithmetic
      CHECK(std::abs(pca.image_squared_error[l] - sq) <= 1e-5 * sq);
      CHECK(std::abs(pca.image_energy[l] - energy) <= 1e-12 * energy);
    }

    // The whole BTF: the report without and with verify.
    vkbtf::test::ScratchDir dir("compress-derived");
    const CompressReport derived = compress_btf_to_file(btf, o, dir / "derived.exr");
    o.verify = true;
    const CompressReport verified = compress_btf_to_file(btf, o, dir / "verified.exr");
    CHECK_FALSE(derived.verified);
    CHECK(verified.verified);
    CHECK(verified.rebuilt_images == 5 * 13);
    // Lights l with (l + v) % 16 == 0 for v = 0..4 over 13 lights: v = 0 → l = 0, v = 4 → l = 12.
    CHECK(derived.rebuilt_images == 2);
    CHECK(std::abs(derived.relative_error / verified.relative_error - 1.0) < 1e-6);
    CHECK(std::abs(derived.rmse_linear_mean / verified.rmse_linear_mean - 1.0) < 1e-5);
    CHECK(std::abs(derived.rmse_linear_max / verified.rmse_linear_max - 1.0) < 1e-5);
    CHECK(derived.derived_error_check < 1e-5);
    CHECK(verified.derived_error_check < 1e-5);
    CHECK(std::abs(derived.predicted_relative_error / verified.predicted_relative_error - 1.0) < 1e-9);
    // The sample is a subset of every image: its worst PSNR is no worse.
    CHECK(derived.psnr_srgb_min >= verified.psnr_srgb_min);
    // The stored arrays are the same: verify only changes the report.
    const CompressedBtf a(dir / "derived.exr"), b(dir / "verified.exr");
    for (std::size_t v = 0; v < 5; ++v)
      for (std::size_t l = 0; l < 13; l += 4) CHECK(a.reconstruct(v, l).rgb == b.reconstruct(v, l).rgb);
  }
}
