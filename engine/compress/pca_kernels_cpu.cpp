// CPU kernels of the PCA: the Gram matrix by OpenBLAS's double-precision symmetric rank-k update
// (its kernels picked at run time for the CPU) on cache-sized blocks of rows cast to double (the
// products of floats are exact in double, so G is as exact as plain double sums and the tail
// eigenvalues stay at rounding level); the projection in double (Eigen; compress itself forms,
// rounds and projects E in one pass where exact_gram(), pca.cpp); both over fixed row
// ranges on the available cores, OpenBLAS itself single-threaded.
#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include <cblas.h>

#include "core/parallel_for.hpp"
#include "compress/pca_kernels.hpp"
#include "core/error.hpp"

namespace vkbtf::pca_detail {
namespace {

// Rows per block: a block is cast to double (L · 4096 · 8 bytes) so the sums are double throughout.
constexpr Eigen::Index kBlockRows = 4096;
// Row ranges summed separately (on the available cores) and then in order.
constexpr std::size_t kParts = 8;

class CpuKernels final : public PcaKernels {
 public:
  void load_view(const ViewMatrix& centred) override { x_ = &centred; }
  [[nodiscard]] bool exact_gram() const override { return true; }

  Eigen::MatrixXd gram() override {
    VKBTF_CHECK(x_, "PCA kernels: no view loaded");
    const Eigen::Index l = x_->cols();
    std::vector<Eigen::MatrixXd> parts(kParts, Eigen::MatrixXd::Zero(l, l));
    parallel_for(kParts, hardware_threads(), [&](std::size_t part) {
      const auto [begin, end] = part_range(static_cast<std::size_t>(x_->rows()), kParts, part);
      Eigen::MatrixXd block;
      for (auto r = static_cast<Eigen::Index>(begin); r < static_cast<Eigen::Index>(end); r += kBlockRows) {
        const Eigen::Index n = std::min(kBlockRows, static_cast<Eigen::Index>(end) - r);
        block = x_->middleRows(r, n).cast<double>();
        // parts[part] += blockᵀ block (lower triangle).
        cblas_dsyrk(CblasColMajor, CblasLower, CblasTrans, static_cast<int>(l), static_cast<int>(n), 1.0, block.data(),
                    static_cast<int>(n), 1.0, parts[part].data(), static_cast<int>(l));
      }
    });
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(l, l);
    for (const auto& part : parts) g += part;  // in part order: deterministic
    return g.selfadjointView<Eigen::Lower>();
  }

  Eigen::MatrixXd project(const ViewMatrix& eigen, Eigen::MatrixXd* eigen_gram) override {
    VKBTF_CHECK(x_, "PCA kernels: no view loaded");
    const Eigen::Index c = eigen.cols();
    std::vector<Eigen::MatrixXd> b(kParts, Eigen::MatrixXd::Zero(c, x_->cols()));
    std::vector<Eigen::MatrixXd> s(kParts, Eigen::MatrixXd::Zero(c, c));
    parallel_for(kParts, hardware_threads(), [&](std::size_t part) {
      const auto [begin, end] = part_range(static_cast<std::size_t>(x_->rows()), kParts, part);
      Eigen::MatrixXd eb, xb;
      for (auto r = static_cast<Eigen::Index>(begin); r < static_cast<Eigen::Index>(end); r += kBlockRows) {
        const Eigen::Index n = std::min(kBlockRows, static_cast<Eigen::Index>(end) - r);
        eb = eigen.middleRows(r, n).cast<double>();
        xb = x_->middleRows(r, n).cast<double>();
        b[part].noalias() += eb.transpose() * xb;
        s[part].noalias() += eb.transpose() * eb;
      }
    });
    for (std::size_t i = 1; i < kParts; ++i) {
      b[0] += b[i];
      s[0] += s[i];
    }
    if (eigen_gram) *eigen_gram = s[0];
    return b[0];
  }

 private:
  const ViewMatrix* x_ = nullptr;
};

}  // namespace

std::unique_ptr<PcaKernels> make_cpu_kernels() {
  // The parts run on our threads, one OpenBLAS call each at a time: OpenBLAS itself single-threaded.
  openblas_set_num_threads(1);
  return std::make_unique<CpuKernels>();
}

std::unique_ptr<PcaKernels> make_kernels(const CompressOptions& options) {
  VKBTF_CHECK(options.backend != gpu::ComputeBackend::Auto,
              "PCA kernels: the backend is to be resolved first (gpu::resolve)");
  return options.backend == gpu::ComputeBackend::Cpu ? make_cpu_kernels() : make_gpu_kernels(options.gpu_context);
}

}  // namespace vkbtf::pca_detail

namespace vkbtf {

double cpu_gram_peak_gflops(std::size_t rows, std::size_t cols, int repeats) {
  VKBTF_CHECK(rows > 0 && cols > 0 && repeats > 0, "gram peak: empty shape");
  Eigen::MatrixXd a(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  std::mt19937 random(1);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = uniform(random);
  Eigen::MatrixXd c(a.cols(), a.cols());
  const int threads_before = openblas_get_num_threads();
  openblas_set_num_threads(static_cast<int>(hardware_threads()));  // one call over every core
  double best = 0;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    cblas_dsyrk(CblasColMajor, CblasLower, CblasTrans, static_cast<int>(cols), static_cast<int>(rows), 1.0, a.data(),
                static_cast<int>(rows), 0.0, c.data(), static_cast<int>(cols));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, 2.0 * static_cast<double>(rows) * static_cast<double>(cols * cols) / s / 1e9);
  }
  openblas_set_num_threads(threads_before);
  return best;
}

}  // namespace vkbtf
