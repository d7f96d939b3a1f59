// Per-view PCA (docs/design.md §4) by the method of snapshots: mean, Gram matrix, eigen-decomposition,
// eigen-textures with a fixed sign, rounding to the storage precision, and the projection of the
// lights onto the eigen-textures as stored.
#include "compress/pca.hpp"

#include <Imath/half.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "core/parallel_for.hpp"
#include "compress/pca_kernels.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"

namespace vkbtf {

std::string to_string(Storage s) { return s == Storage::Half ? "half" : "float"; }

Storage storage_from_string(const std::string& name) {
  if (name == "half") return Storage::Half;
  if (name == "float") return Storage::Float;
  throw Error("storage must be half or float, not '" + name + "'");
}

std::size_t storage_bytes(Storage s) { return s == Storage::Half ? 2 : 4; }

float round_to_storage(float v, Storage s) { return s == Storage::Half ? static_cast<float>(Imath::half(v)) : v; }

void check_components(int components, std::size_t lights) {
  VKBTF_CHECK(lights >= 2, "a BTF needs at least 2 lights for PCA (L = " << lights << ")");
  VKBTF_CHECK(components >= 1 && static_cast<std::size_t>(components) <= lights - 1,
              "components must be in 1.." << lights - 1 << " (L = " << lights << "), not " << components);
}

Image ViewPca::reconstruct(int light) const {
  Image out(width, height);
  const std::size_t p = mean.size();
  std::copy(mean.begin(), mean.end(), out.rgb.begin());
  for (int k = 0; k < components; ++k) {
    const float b = weights[static_cast<std::size_t>(light) * components + k];
    if (b == 0.0f) continue;
    const float* e = eigen.data() + static_cast<std::size_t>(k) * p;
    for (std::size_t i = 0; i < p; ++i) out.rgb[i] += b * e[i];
  }
  return out;
}

namespace pca_detail {

ResolvedOptions::ResolvedOptions(const CompressOptions& options)
    : backend(gpu::resolve(options.backend, options.gpu_context)), run(options) {
  run.backend = backend.choice.backend;
  run.gpu_context = backend.device;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void check_images(const std::vector<Image>& images, const std::string& where) {
  VKBTF_CHECK(!images.empty(), where << ": the view has no images");
  const int w = images[0].width, h = images[0].height;
  VKBTF_CHECK(w > 0 && h > 0, where << ": image size is " << w << "x" << h);
  for (std::size_t l = 0; l < images.size(); ++l) {
    const Image& im = images[l];
    VKBTF_CHECK(
        im.width == w && im.height == h && im.rgb.size() == im.texels() * 3,
        where << ": image of light " << l << " is " << im.width << "x" << im.height << ", expected " << w << "x" << h);
  }
}

// Called when the centring pass met a non-finite sum: names the lowest light with a non-finite
// value (in parallel over lights; parallel_for rethrows the failure of the lowest light).
void throw_first_non_finite(const std::vector<Image>& images, const std::string& where) {
  parallel_for(images.size(), hardware_threads(), [&](std::size_t l) {
    for (float v : images[l].rgb)
      VKBTF_CHECK(std::isfinite(v), where << ": image of light " << l << " has a non-finite value");
  });
  throw Error(where + ": the view has a non-finite value");  // not reached: a sum was not finite
}

// Row ranges of a view processed separately (on the available cores) and combined in order.
constexpr std::size_t kParts = 8;
// Rows per block inside a part: the block's working set stays in cache.
constexpr Eigen::Index kBlockRows = 4096;

// Runs fn(begin, n) over the blocks of rows of each part, the parts on the available cores.
template <class Fn>
void for_row_blocks(Eigen::Index rows, Fn&& fn) {
  parallel_for(kParts, hardware_threads(), [&](std::size_t part) {
    const auto [begin, end] = part_range(static_cast<std::size_t>(rows), kParts, part);
    for (auto r = static_cast<Eigen::Index>(begin); r < static_cast<Eigen::Index>(end); r += kBlockRows)
      fn(part, r, std::min(kBlockRows, static_cast<Eigen::Index>(end) - r));
  });
}

// One pass over X' for a G of exact double sums: per block, E = X'U (double), Ẽ = E · scale rounded
// to storage into `stored`, and the projection's sums B = ẼᵀX' and S = ẼᵀẼ in double, per part
// and then in part order (the rows and blocks of the CPU kernels' project()).
Eigen::MatrixXd round_and_project(const ViewMatrix& x, const Eigen::MatrixXd& u, const Eigen::VectorXd& scale,
                                  Storage storage, Eigen::Map<ViewMatrix>& stored, Eigen::MatrixXd& s) {
  const Eigen::Index kept = u.cols(), lights = x.cols();
  std::vector<Eigen::MatrixXd> part_b(kParts, Eigen::MatrixXd::Zero(kept, lights));
  std::vector<Eigen::MatrixXd> part_s(kParts, Eigen::MatrixXd::Zero(kept, kept));
  for_row_blocks(x.rows(), [&](std::size_t part, Eigen::Index r, Eigen::Index n) {
    const Eigen::MatrixXd xb = x.middleRows(r, n).cast<double>();
    Eigen::MatrixXd eb = xb * u;
    for (Eigen::Index k = 0; k < kept; ++k)
      for (Eigen::Index i = 0; i < n; ++i) {
        const float v = round_to_storage(static_cast<float>(scale(k) * eb(i, k)), storage);
        stored(r + i, k) = v;
        eb(i, k) = v;
      }
    part_b[part].noalias() += eb.transpose() * xb;
    part_s[part].noalias() += eb.transpose() * eb;
  });
  for (std::size_t i = 1; i < kParts; ++i) {
    part_b[0] += part_b[i];
    part_s[0] += part_s[i];
  }
  s = part_s[0];
  return part_b[0];
}

}  // namespace

ViewPca pca_view_with(PcaKernels& kernels, PcaWorkspace& workspace, const std::vector<Image>& images,
                      const CompressOptions& options, const std::string& where, StageSeconds* seconds) {
  StageSeconds local;
  StageSeconds& sec = seconds ? *seconds : local;
  check_images(images, where);
  const Eigen::Index lights = static_cast<Eigen::Index>(images.size());
  check_components(options.components, images.size());
  const int c = options.components;

  ViewPca out;
  out.width = images[0].width;
  out.height = images[0].height;
  out.lights = static_cast<int>(lights);
  out.components = c;
  const Eigen::Index p = static_cast<Eigen::Index>(images[0].rgb.size());

  // Mean over lights (double), rounded to storage; the data is centred on the mean as stored, so
  // the PCA minimises the error of what the decompressor actually adds back.
  auto t = Clock::now();
  ViewMatrix& x = workspace.centred;
  x.resize(p, lights);  // no reallocation when the size is the previous view's
  out.mean.resize(static_cast<std::size_t>(p));
  // Per part and light, in double: ‖x_l‖² of the originals and ‖x'_l‖² of the centred data.
  Eigen::MatrixXd part_image_energy = Eigen::MatrixXd::Zero(lights, kParts);
  Eigen::MatrixXd part_centred_energy = Eigen::MatrixXd::Zero(lights, kParts);
  Eigen::MatrixXd part_centred_sum = Eigen::MatrixXd::Zero(lights, kParts);  // Σ_p x'_l(p)
  // A value that is NaN or ±Inf makes its texel's sum over lights non-finite (finite floats
  // cannot overflow a double sum of L of them), so the sums check the data on the way.
  std::atomic<bool> non_finite{false};
  for_row_blocks(p, [&](std::size_t part, Eigen::Index r, Eigen::Index n) {
    double sum[kBlockRows];
    std::fill_n(sum, n, 0.0);
    for (Eigen::Index l = 0; l < lights; ++l) {
      const float* src = images[static_cast<std::size_t>(l)].rgb.data() + r;
      for (Eigen::Index i = 0; i < n; ++i) sum[i] += src[i];
    }
    bool finite = true;
    for (Eigen::Index i = 0; i < n; ++i) finite &= std::isfinite(sum[i]);
    if (!finite) {
      non_finite = true;
      return;
    }
    float* mean = out.mean.data() + r;
    for (Eigen::Index i = 0; i < n; ++i)
      mean[i] = round_to_storage(static_cast<float>(sum[i] / static_cast<double>(lights)), options.storage);
    for (Eigen::Index l = 0; l < lights; ++l) {
      const float* src = images[static_cast<std::size_t>(l)].rgb.data() + r;
      float* dst = x.col(l).data() + r;
      for (Eigen::Index i = 0; i < n; ++i) dst[i] = src[i] - mean[i];
      const auto block = x.col(l).segment(r, n).cast<double>();
      part_centred_energy(l, static_cast<Eigen::Index>(part)) += block.squaredNorm();
      part_centred_sum(l, static_cast<Eigen::Index>(part)) += block.sum();
      part_image_energy(l, static_cast<Eigen::Index>(part)) +=
          Eigen::Map<const Eigen::VectorXf>(src, n).cast<double>().squaredNorm();
    }
  });
  if (non_finite) throw_first_non_finite(images, where);
  // In part order: deterministic.
  const Eigen::VectorXd image_energy = part_image_energy.rowwise().sum();
  const Eigen::VectorXd centred_image_energy = part_centred_energy.rowwise().sum();
  const Eigen::VectorXd centred_sum = part_centred_sum.rowwise().sum();
  kernels.load_view(x);
  const auto kernel_start = Clock::now();
  const Eigen::MatrixXd g = kernels.gram();
  sec.gram_kernel += seconds_since(kernel_start);
  sec.gram += seconds_since(t);

  // Eigen-decomposition, λ descending (Eigen returns ascending order); round-off negatives → 0.
  t = Clock::now();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(g);
  VKBTF_CHECK(solver.info() == Eigen::Success, where << ": eigen-decomposition of the Gram matrix failed");
  out.eigenvalues.resize(static_cast<std::size_t>(lights));
  Eigen::MatrixXd u(lights, c);
  for (Eigen::Index j = 0; j < lights; ++j) {
    const Eigen::Index src = lights - 1 - j;
    out.eigenvalues[static_cast<std::size_t>(j)] = std::max(0.0, solver.eigenvalues()(src));
    if (j < c) u.col(j) = solver.eigenvectors().col(src);
  }
  // Candidates: the first C components with λ_k > 0 in the Gram matrix as computed.
  int candidates = 0;
  while (candidates < c && out.eigenvalues[static_cast<std::size_t>(candidates)] > 0) ++candidates;

  // E_k = X' u_k / sqrt(λ_k). The refinement below needs per column ‖E_k‖² and Σ_p E_k(p). Where
  // the kernels' G holds exact double sums of the float products (the CPU's), both follow from G
  // and the centring pass's per-light sums: ‖E_k‖² = u_kᵀ G u_k / λ_k and Σ_p E_k = (Σ_p x'_l)ᵀ u_k /
  // √λ_k, and E is formed in the projection's pass (round_and_project). Otherwise (the GPU's float
  // G) one pass over the data forms E in double and sums both per part, combined in part order.
  // ‖X'‖_F² is the centring pass's (the per-light energies summed).
  for (int k = 0; k < candidates; ++k) u.col(k) /= std::sqrt(out.eigenvalues[static_cast<std::size_t>(k)]);
  const bool from_gram = kernels.exact_gram();
  const double centred_energy = centred_image_energy.sum();
  Eigen::VectorXd norm_sq = Eigen::VectorXd::Zero(candidates), column_sum = Eigen::VectorXd::Zero(candidates);
  Eigen::MatrixXd& e_exact = workspace.eigen;
  if (from_gram) {
    for (int k = 0; k < candidates; ++k) {
      norm_sq(k) = u.col(k).dot(g * u.col(k));
      column_sum(k) = centred_sum.dot(u.col(k));
    }
  } else {
    e_exact.resize(p, candidates);
    std::vector<Eigen::VectorXd> part_norm(kParts, Eigen::VectorXd::Zero(candidates));
    std::vector<Eigen::VectorXd> part_sum(kParts, Eigen::VectorXd::Zero(candidates));
    const Eigen::MatrixXd u_candidates = u.leftCols(candidates);
    for_row_blocks(p, [&](std::size_t part, Eigen::Index r, Eigen::Index n) {
      auto e = e_exact.middleRows(r, n);
      e.noalias() = x.middleRows(r, n).cast<double>() * u_candidates;
      for (int k = 0; k < candidates; ++k) {
        part_norm[part](k) += e.col(k).squaredNorm();
        part_sum[part](k) += e.col(k).sum();
      }
    });
    for (std::size_t part = 0; part < kParts; ++part) {
      norm_sq += part_norm[part];
      column_sum += part_sum[part];
    }
  }
  // The Gram matrix may carry float rounding (GPU), so the candidates' eigenvalues are refined in
  // double (from the data, or from the exact G): λ_k = ‖X'u_k‖² (a Rayleigh quotient: its error
  // is second order in the eigenvector's), and E_k is normalised exactly. Components are dropped on the refined values
  // (λ_k < drop_ratio · λ_1), so rounding noise in G never passes for a component. The
  // discarded energy is Σ_{k>kept} λ_k = trace(G) − Σ_{k≤kept} λ_k = ‖X'‖_F² − ‖X'U‖_F²
  // (U orthonormal), with ‖X'‖_F² summed in double from the data: the exact error of the
  // unrounded rank-C reconstruction with these eigenvectors, whatever the precision of G.
  for (int k = 0; k < candidates; ++k) out.eigenvalues[static_cast<std::size_t>(k)] *= norm_sq(k);
  const double lambda1 = out.eigenvalues[0];
  int kept = 0;
  while (kept < candidates && lambda1 > 0 &&
         out.eigenvalues[static_cast<std::size_t>(kept)] >= options.drop_ratio * lambda1)
    ++kept;
  out.dropped = c - kept;
  double captured = 0;
  Eigen::VectorXd scale(kept);
  for (int k = 0; k < kept; ++k) {  // normalised, with the sign rule Σ_p E_k(p) > 0
    captured += out.eigenvalues[static_cast<std::size_t>(k)];
    scale(k) = (column_sum(k) < 0 ? -1.0 : 1.0) / std::sqrt(norm_sq(k));
  }
  out.discarded = std::max(0.0, centred_energy - captured);
  out.eigen.assign(static_cast<std::size_t>(p) * c, 0.0f);
  Eigen::Map<ViewMatrix> e_stored(out.eigen.data(), p, c);
  if (!from_gram) {
    for_row_blocks(p, [&](std::size_t, Eigen::Index r, Eigen::Index n) {
      for (int k = 0; k < kept; ++k)
        for (Eigen::Index i = r; i < r + n; ++i)
          e_stored(i, k) = round_to_storage(static_cast<float>(scale(k) * e_exact(i, k)), options.storage);
    });
  }
  sec.eigen += seconds_since(t);

  // Weights: the least-squares projection onto the eigen-textures as stored. After rounding the
  // stored basis Ẽ is only nearly orthonormal, so β_l = (ẼᵀẼ)⁻¹ Ẽᵀ x'_l rather than the plain
  // inner products Ẽᵀ x'_l: it is the β that minimises ‖x'_l − Ẽ β_l‖ for the basis actually
  // stored (docs/design.md §4), and equals the inner products when Ẽ is exactly orthonormal. The costly
  // part, Ẽᵀ X' and ẼᵀẼ (reductions over P), runs on the kernels, or (exact G) in the pass that
  // forms and rounds Ẽ; the C × C solve on the CPU.
  t = Clock::now();
  out.weights.assign(static_cast<std::size_t>(lights) * c, 0.0f);
  if (kept > 0) {
    Eigen::MatrixXd s, b;  // kept × kept, kept × L
    if (from_gram) {
      const Eigen::MatrixXd u_kept = u.leftCols(kept);
      b = round_and_project(x, u_kept, scale, options.storage, e_stored, s);
    } else {
      const ViewMatrix e_kept = e_stored.leftCols(kept);
      b = kernels.project(e_kept, &s);
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(s);
    VKBTF_CHECK(ldlt.info() == Eigen::Success, where << ": the stored eigen-textures are degenerate");
    const Eigen::MatrixXd beta = ldlt.solve(b);
    for (Eigen::Index l = 0; l < lights; ++l)
      for (int k = 0; k < kept; ++k) out.weights[static_cast<std::size_t>(l) * c + k] = static_cast<float>(beta(k, l));
    // ‖x'_l − Ẽβ̃_l‖² = ‖x'_l‖² − 2β̃_lᵀb_l + β̃_lᵀSβ̃_l with the weights as stored (float).
    out.image_squared_error.resize(static_cast<std::size_t>(lights));
    for (Eigen::Index l = 0; l < lights; ++l) {
      Eigen::VectorXd stored(kept);
      for (int k = 0; k < kept; ++k) stored(k) = out.weights[static_cast<std::size_t>(l) * c + k];
      const double sq = centred_image_energy(l) - 2.0 * stored.dot(b.col(l)) + stored.dot(s * stored);
      out.image_squared_error[static_cast<std::size_t>(l)] = std::max(0.0, sq);
    }
  } else {
    out.image_squared_error.assign(centred_image_energy.data(), centred_image_energy.data() + lights);
  }
  out.image_energy.assign(image_energy.data(), image_energy.data() + lights);
  sec.project += seconds_since(t);
  return out;
}

}  // namespace pca_detail

ViewPca pca_view(const std::vector<Image>& images, const CompressOptions& options, const std::string& where,
                 StageSeconds* seconds) {
  const pca_detail::ResolvedOptions resolved(options);
  auto kernels = pca_detail::make_kernels(resolved.run);
  pca_detail::PcaWorkspace workspace;
  return pca_detail::pca_view_with(*kernels, workspace, images, resolved.run, where, seconds);
}

}  // namespace vkbtf
