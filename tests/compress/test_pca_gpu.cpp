// GPU backend of the PCA = CPU backend within stated tolerances, compared by eigenvalues,
// subspaces and reconstructions (never by raw eigenvector signs); no validation messages.
#include <catch2/catch.hpp>

#include <Eigen/QR>
#include <cmath>

#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "gpu/gpu_test_context.hpp"
#include "support.hpp"
#include "synthetic_btf.hpp"

using namespace vkbtf;
using vkbtf::test::SyntheticBtf;
using vkbtf::test::SyntheticOptions;

namespace {

CompressOptions options_for(gpu::ComputeBackend backend, int c, Storage s) {
  CompressOptions o;
  o.components = c;
  o.storage = s;
  o.backend = backend;
  o.gpu_context = &vkbtf::test::gpu_context();
  return o;
}

double frobenius_sq(const std::vector<Image>& a) {
  double s = 0;
  for (const Image& im : a)
    for (float v : im.rgb) s += double(v) * v;
  return s;
}

// Tolerances: the GPU sums each invocation's 64 products in float before the double reduction,
// so its Gram matrix carries relative errors of order 1e-6 of ‖G‖; eigenvalues are compared
// against λ_1, the subspace of the C leading components (well separated from the rest) and the
// reconstructions relative to ‖X‖.
constexpr double kEigenvalueTol = 1e-5;      // |λ_gpu − λ_cpu| / λ_1
constexpr double kSubspaceTol = 5e-4;        // ‖P_gpu − P_cpu‖_F, P = projector onto span(E)
constexpr double kReconstructionTol = 1e-5;  // ‖X̂_gpu − X̂_cpu‖_F / ‖X‖_F

void compare_view(const std::vector<Image>& images, int c) {
  const ViewPca cpu = pca_view(images, options_for(gpu::ComputeBackend::Cpu, c, Storage::Float), "synthetic");
  const ViewPca gpu = pca_view(images, options_for(gpu::ComputeBackend::Gpu, c, Storage::Float), "synthetic");
  REQUIRE(gpu.eigenvalues.size() == cpu.eigenvalues.size());
  for (std::size_t j = 0; j < cpu.eigenvalues.size(); ++j)
    CHECK(std::abs(gpu.eigenvalues[j] - cpu.eigenvalues[j]) <= kEigenvalueTol * cpu.eigenvalues[0]);
  // Subspace distance ‖P_gpu − P_cpu‖_F = sqrt(2C − 2‖Q_gᵀQ_c‖_F²) (P = QQᵀ the orthogonal
  // projector onto span(E), Q an orthonormal basis of it, in double).
  const Eigen::Index p = static_cast<Eigen::Index>(cpu.mean.size());
  auto basis = [&](const ViewPca& v) {
    Eigen::MatrixXd e(p, c);
    for (int k = 0; k < c; ++k)
      for (Eigen::Index x = 0; x < p; ++x) e(x, k) = v.eigen[static_cast<std::size_t>(k * p + x)];
    Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(e).householderQ() * Eigen::MatrixXd::Identity(p, c);
    return q;
  };
  const double overlap = (basis(gpu).transpose() * basis(cpu)).squaredNorm();
  const double subspace = std::sqrt(std::max(0.0, 2.0 * c - 2.0 * overlap));
  INFO("subspace distance " << subspace << ", lambda_C / lambda_1 " << cpu.eigenvalues[c - 1] / cpu.eigenvalues[0]
                            << ", lambda_C+1 / lambda_1 " << cpu.eigenvalues[c] / cpu.eigenvalues[0]);
  CHECK(subspace < kSubspaceTol);
  double diff = 0;
  for (int l = 0; l < cpu.lights; ++l) {
    const Image a = cpu.reconstruct(l), b = gpu.reconstruct(l);
    for (std::size_t x = 0; x < a.rgb.size(); ++x) diff += std::pow(double(a.rgb[x]) - b.rgb[x], 2);
  }
  CHECK(std::sqrt(diff / frobenius_sq(images)) < kReconstructionTol);
}

}  // namespace

TEST_CASE("pca gpu: GPU = CPU in eigenvalues, subspace and reconstruction", "[compress][gpu]") {
  auto& ctx = vkbtf::test::gpu_context();
  SECTION("13 lights, P divisible by 4") {
    SyntheticBtf btf;
    compare_view(btf.read_view(1), 4);
  }
  SECTION("25 lights, P not divisible by 4 (padded texels), several tiles") {
    SyntheticOptions so;
    so.width = 10;
    so.height = 7;
    so.lights = make_ring_set("ring25", {{0, 1}, {20, 8}, {45, 8, 7.5}, {70, 8}});
    SyntheticBtf btf(so);
    compare_view(btf.read_view(2), 4);
  }
  SECTION("several chunks per column (P > 4 * 8192)") {
    SyntheticOptions so;
    so.width = 128;
    so.height = 96;
    SyntheticBtf btf(so);
    compare_view(btf.read_view(0), 4);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("pca gpu: C = L-1 is exact and the error matches the eigenvalue tail on the GPU", "[compress][gpu]") {
  auto& ctx = vkbtf::test::gpu_context();
  vkbtf::test::ScratchDir dir("pca-gpu");
  SyntheticOptions so;
  so.noise = 0.05;
  SyntheticBtf btf(so);
  const CompressReport exact =
      compress_btf_to_file(btf, options_for(gpu::ComputeBackend::Gpu, 12, Storage::Float), dir / "exact.exr");
  CHECK(exact.backend == "gpu");
  CHECK(exact.relative_error < 1e-6);
  for (int c : {2, 4, 8, 11}) {
    const CompressReport gpu =
        compress_btf_to_file(btf, options_for(gpu::ComputeBackend::Gpu, c, Storage::Half), dir / "gpu.exr");
    const CompressReport cpu =
        compress_btf_to_file(btf, options_for(gpu::ComputeBackend::Cpu, c, Storage::Half), dir / "cpu.exr");
    INFO("C = " << c << ": gpu " << gpu.relative_error << ", cpu " << cpu.relative_error);
    CHECK(gpu.relative_error == Approx(cpu.relative_error).epsilon(1e-3));
    CHECK(gpu.predicted_relative_error == Approx(cpu.predicted_relative_error).epsilon(1e-3));
    const CompressReport f =
        compress_btf_to_file(btf, options_for(gpu::ComputeBackend::Gpu, c, Storage::Float), dir / "f.exr");
    CHECK(std::abs(f.relative_error / f.predicted_relative_error - 1.0) < 0.01);
    // The file written on the GPU path reads back and decompresses like any other.
    CompressedBtfSource back(dir / "gpu.exr");
    CHECK(back.read_view(0).size() == 13);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("pca gpu: rounding noise of the GPU Gram matrix is never kept as a component", "[compress][gpu]") {
  auto& ctx = vkbtf::test::gpu_context();
  vkbtf::test::ScratchDir dir("pca-gpu-rank");
  SyntheticOptions so;
  so.noise = 0;
  so.textures = 2;  // centred data of rank 2: components 3..5 are float rounding noise in G
  so.width = 96;
  so.height = 64;
  SyntheticBtf btf(so);
  for (gpu::ComputeBackend backend : {gpu::ComputeBackend::Gpu, gpu::ComputeBackend::Cpu}) {
    INFO("backend " << to_string(backend));
    const CompressReport r = compress_btf_to_file(btf, options_for(backend, 5, Storage::Float), dir / "rank2.exr");
    CHECK(r.dropped_components == 3 * btf.info().views.size());
    CHECK(r.relative_error < 1e-6);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
