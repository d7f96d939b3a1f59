// The PCA kernels on their own: the GPU's tiled, chunked inner products (Gram matrix X'ᵀX' and the
// projection ẼᵀX', ẼᵀẼ) equal the same products summed in double on the CPU, on sizes that fill
// neither the 8 × 8 column tiles nor the texel chunks; and the report's sRGB PSNR (a table)
// equals its definition evaluated per value with the engine's sRGB encoder (io/srgb.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "compress/pca_kernels.hpp"
#include "compress/report.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/srgb.hpp"
#include "synthetic_btf.hpp"

using namespace vkbtf;
using vkbtf::pca_detail::ViewMatrix;
using vkbtf::test::hash_uniform;

namespace {

// A P × n matrix of values in [-1, 1) plus a per-column offset (so that columns correlate).
ViewMatrix random_columns(Eigen::Index p, Eigen::Index n, std::uint64_t seed) {
  ViewMatrix m(p, n);
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index i = 0; i < p; ++i)
      m(i, c) =
          static_cast<float>(2.0 * hash_uniform(seed, static_cast<std::uint64_t>(c), static_cast<std::uint64_t>(i)) -
                             1.0 + 0.3 * std::sin(0.01 * static_cast<double>(i) + static_cast<double>(c)));
  return m;
}

// |got − want| ≤ tol · sqrt(Σ a_i² · Σ b_j²), the Cauchy–Schwarz bound of Σ |a_i b_j| (float sums).
void check_products(const Eigen::MatrixXd& got, const ViewMatrix& a, const ViewMatrix& b, double tol) {
  const Eigen::MatrixXd ad = a.cast<double>(), bd = b.cast<double>();
  const Eigen::MatrixXd want = ad.transpose() * bd;
  REQUIRE(got.rows() == want.rows());
  REQUIRE(got.cols() == want.cols());
  double worst = 0;
  for (Eigen::Index i = 0; i < want.rows(); ++i)
    for (Eigen::Index j = 0; j < want.cols(); ++j) {
      const double bound = std::sqrt(ad.col(i).squaredNorm() * bd.col(j).squaredNorm());
      worst = std::max(worst, std::abs(got(i, j) - want(i, j)) / bound);
    }
  INFO("worst error / Cauchy-Schwarz bound: " << worst);
  CHECK(worst < tol);
}

}  // namespace

TEST_CASE("pca kernels: the GPU's tiled Gram and projection equal double sums on odd sizes", "[compress][gpu]") {
  auto& ctx = vkbtf::test::gpu_context();
  auto gpu = pca_detail::make_gpu_kernels(&ctx);
  auto cpu = pca_detail::make_cpu_kernels();
  // P = W·H·3 values: not a multiple of 4 (padded texels), of a chunk (1024 texels) or below one;
  // L = 13, 81, 151 lights: tiles of 8 columns never filled.
  struct Size {
    Eigen::Index p, lights;
    int components;
  };
  const Size sizes[] = {{3 * 7 * 5, 13, 4}, {3 * 61 * 47, 13, 5}, {3 * 45 * 37, 81, 5}, {3 * 23 * 19, 151, 9}};
  std::uint64_t seed = 10;
  for (const Size& s : sizes) {
    INFO("P = " << s.p << ", L = " << s.lights << ", C = " << s.components);
    const ViewMatrix x = random_columns(s.p, s.lights, ++seed);
    const ViewMatrix e = random_columns(s.p, s.components, ++seed);
    gpu->load_view(x);
    cpu->load_view(x);
    const Eigen::MatrixXd g = gpu->gram();
    CHECK(g == g.transpose());  // mirrored exactly
    check_products(g, x, x, 1e-5);
    check_products(cpu->gram(), x, x, 1e-12);
    Eigen::MatrixXd s_gpu, s_cpu;
    const Eigen::MatrixXd b_gpu = gpu->project(e, &s_gpu);
    const Eigen::MatrixXd b_cpu = cpu->project(e, &s_cpu);
    check_products(b_gpu, e, x, 1e-5);
    check_products(s_gpu, e, e, 1e-5);
    check_products(b_cpu, e, x, 1e-12);
    check_products(s_cpu, e, e, 1e-12);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("pca report: per-image RMSE and sRGB PSNR equal their definitions", "[compress]") {
  // One view of 3 lights, C = 2, values over the whole sRGB curve: below 0, the linear part near
  // 0, the power law, above 1; one light reconstructed exactly (it counts as the 200 dB cap).
  const int w = 19, h = 7, lights = 3;
  ViewPca pca;
  pca.width = w;
  pca.height = h;
  pca.lights = lights;
  pca.components = 2;
  const std::size_t p = static_cast<std::size_t>(w) * h * 3;
  pca.mean.resize(p);
  pca.eigen.resize(2 * p);
  for (std::size_t i = 0; i < p; ++i) {
    pca.mean[i] = static_cast<float>(1.3 * hash_uniform(1, 0, i) - 0.15);
    pca.eigen[i] = static_cast<float>(0.1 * (hash_uniform(2, 0, i) - 0.5));
    pca.eigen[p + i] = static_cast<float>(0.02 * (hash_uniform(3, 0, i) - 0.5));
  }
  pca.mean[0] = 0.001f;  // linear part of the curve
  pca.mean[1] = 0.0031f;
  pca.weights = {0.5f, -0.25f, 0.0f, 0.0f, 1.0f, 2.0f};
  std::vector<Image> originals;
  for (int l = 0; l < lights; ++l) originals.push_back(pca.reconstruct(l));
  for (std::size_t i = 0; i < p; ++i) {  // lights 0 and 2 differ from their reconstructions
    originals[0].rgb[i] += static_cast<float>(0.01 * (hash_uniform(4, 0, i) - 0.5));
    originals[2].rgb[i] += static_cast<float>(0.002 * (hash_uniform(5, 0, i) - 0.5));
  }
  ReportAccumulator acc;
  acc.add_view(originals, pca);
  CompressReport r;
  acc.finish(r);

  double rmse_sum = 0, rmse_max = 0, psnr_sum = 0, psnr_min = 1e9, data = 0, error = 0;
  for (int l = 0; l < lights; ++l) {
    const Image rec = pca.reconstruct(l);
    double sq = 0, sq_srgb = 0;
    for (std::size_t i = 0; i < p; ++i) {
      const double x = originals[static_cast<std::size_t>(l)].rgb[i], y = rec.rgb[i];
      data += x * x;
      sq += (x - y) * (x - y);
      const double d = 255.0 * (linear_to_srgb_exact(x) - linear_to_srgb_exact(y));
      sq_srgb += d * d;
    }
    error += sq;
    const double rmse = std::sqrt(sq / static_cast<double>(p));
    const double psnr = sq_srgb > 0 ? 10 * std::log10(255.0 * 255.0 / (sq_srgb / static_cast<double>(p))) : 200.0;
    rmse_sum += rmse;
    rmse_max = std::max(rmse_max, rmse);
    psnr_sum += psnr;
    psnr_min = std::min(psnr_min, psnr);
  }
  CHECK(psnr_min < 60);  // the case is not trivial: light 0 has a visible error
  CHECK(r.rmse_linear_mean == Approx(rmse_sum / lights).epsilon(1e-12));
  CHECK(r.rmse_linear_max == Approx(rmse_max).epsilon(1e-12));
  CHECK(r.relative_error == Approx(std::sqrt(error / data)).epsilon(1e-12));
  CHECK(std::abs(r.psnr_srgb_mean - psnr_sum / lights) < 1e-4);  // dB
  CHECK(std::abs(r.psnr_srgb_min - psnr_min) < 1e-4);
}
