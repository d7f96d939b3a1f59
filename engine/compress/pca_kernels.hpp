// The two reductions over all P = W·H·3 values of a view that the PCA needs, behind one interface
// so the CPU (Eigen) and GPU (compute shader) backends are interchangeable. Internal to compress/.
#pragma once
#include <memory>

#include <Eigen/Core>

#include "compress/pca.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::pca_detail {

// A view's data: P × L, column l is the image under light l (interleaved RGB, Image::rgb order).
using ViewMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;

class PcaKernels {
 public:
  virtual ~PcaKernels() = default;
  // Makes the centred data X' of one view current (the GPU uploads it once per view). The
  // matrix must stay alive and unchanged until the next load_view().
  virtual void load_view(const ViewMatrix& centred) = 0;
  // G = X'ᵀ X' (L × L), the sums finished in double.
  [[nodiscard]] virtual Eigen::MatrixXd gram() = 0;
  // Whether gram() holds exact double sums of the float products (the CPU's; the GPU sums in
  // float): the PCA then takes ‖X'u_k‖² from G and forms E in the projection's pass.
  [[nodiscard]] virtual bool exact_gram() const { return false; }
  // B = Ẽᵀ X' (C × L) for the stored eigen-textures Ẽ (P × C), and S = ẼᵀẼ (C × C) in *eigen_gram.
  [[nodiscard]] virtual Eigen::MatrixXd project(const ViewMatrix& eigen, Eigen::MatrixXd* eigen_gram) = 0;
};

[[nodiscard]] std::unique_ptr<PcaKernels> make_cpu_kernels();
// The compute-shader kernels on `ctx` (null: a context created from the environment);
// vkbtf::Error when no Vulkan device can run them.
[[nodiscard]] std::unique_ptr<PcaKernels> make_gpu_kernels(gpu::Context* ctx);
// The options with the backend resolved (Gpu or Cpu, gpu::resolve) and its device, which
// `backend` owns when it was opened here (it must outlive the kernels).
struct ResolvedOptions {
  explicit ResolvedOptions(const CompressOptions& options);
  gpu::ResolvedBackend backend;
  CompressOptions run;
};

// options.backend Gpu or Cpu (not Auto: ResolvedOptions first).
[[nodiscard]] std::unique_ptr<PcaKernels> make_kernels(const CompressOptions& options);

// The buffers of one view's PCA, kept from view to view (same sizes: no allocation and no fresh
// pages for the next view; the centred data alone is P × L floats, 64 MiB at 256², 81 lights).
struct PcaWorkspace {
  ViewMatrix centred;     // X', P × L
  Eigen::MatrixXd eigen;  // E = X'U before normalisation and rounding, P × C (kernels without exact_gram())
};

// The PCA of one view with the given kernels (pca_view() creates its own kernels and workspace).
[[nodiscard]] ViewPca pca_view_with(PcaKernels& kernels, PcaWorkspace& workspace, const std::vector<Image>& images,
                                    const CompressOptions& options, const std::string& where, StageSeconds* seconds);

}  // namespace vkbtf::pca_detail
