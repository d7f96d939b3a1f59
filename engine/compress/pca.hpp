// Per-view PCA compression (docs/design.md §4): options, the PCA of one view as it is stored, and the
// streaming compressor that turns a BtfSource into a compressed file one view at a time.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "btf/dataset.hpp"
#include "compress/report.hpp"
#include "core/image.hpp"
#include "gpu/compute_backend.hpp"

namespace vkbtf {

class Progress;
class CompressedWriter;

enum class Storage { Half, Float };

[[nodiscard]] std::string to_string(Storage s);  // "half" | "float"
// vkbtf::Error for any other name.
[[nodiscard]] Storage storage_from_string(const std::string& name);
// Bytes of one stored scalar: 2 for half, 4 for float.
[[nodiscard]] std::size_t storage_bytes(Storage s);
// Rounds a value to the storage precision (round to nearest even for half).
[[nodiscard]] float round_to_storage(float v, Storage s);

struct CompressOptions {
  int components = 5;  // C, 1 ≤ C ≤ L − 1
  Storage storage = Storage::Half;
  gpu::ComputeBackend backend = gpu::ComputeBackend::Auto;  // resolved by gpu::resolve
  double drop_ratio = 1e-7;                                 // components with λ_k < drop_ratio · λ_1 are dropped
  gpu::Context* gpu_context = nullptr;  // the device of the GPU backend; null: one from the environment
  // Reads view v + 1 on a second thread while view v is compressed (two views' images in memory
  // instead of one) where the source allows it (BtfSource::concurrent_reads: its read_view is then
  // called from that thread, one call at a time). false: always read on the calling thread.
  bool read_ahead = true;
  // false: the per-image error follows from the Gram matrix (‖x'‖² − 2β̃ᵀb + β̃ᵀSβ̃, exact for the
  // stored basis and weights) and a sample of images is rebuilt at storage precision (sRGB PSNR,
  // and the check of the derived error). true: every image is rebuilt from what is stored.
  bool verify = false;
};

// GFLOPS (2·rows·cols² per product) of the CPU Gram kernel's symmetric rank-k update in double
// precision on a rows × cols matrix, one call over all rows on every core: the peak the bench sets
// the compressor's Gram against. The best of `repeats` calls.
[[nodiscard]] double cpu_gram_peak_gflops(std::size_t rows, std::size_t cols, int repeats = 3);

// Throws vkbtf::Error "components must be in 1..L-1 (L = n)" when C is out of range.
void check_components(int components, std::size_t lights);

// The PCA of one view, exactly as stored (mean and eigen-textures rounded to the storage precision).
struct ViewPca {
  int width = 0, height = 0;
  int lights = 0;                   // L
  int components = 0;               // C (dropped components are stored as zeros)
  std::vector<float> mean;          // P = W·H·3 values, interleaved RGB like Image::rgb
  std::vector<float> eigen;         // C × P: eigen-texture k at eigen[k·P …]; orthonormal over P before rounding
  std::vector<float> weights;       // L × C: β(l, k) at weights[l·C + k]
  std::vector<double> eigenvalues;  // all L eigenvalues of the Gram matrix, descending (λ_L ≈ 0); the
                                    // kept ones refined in double as ‖X'u_k‖²
  double discarded = 0;             // Σ of the eigenvalues not kept = ‖X'‖_F² − Σ_{k kept} λ_k (double)
  int dropped = 0;                  // components k ≤ C with λ_k < drop_ratio · λ_1 (stored as zeros)
  double energy = 0;                // ‖X_v‖_F² of the original images (filled by the error stage)
  double squared_error = 0;         // ‖X_v − X̂_v‖_F², X̂ rebuilt from what is stored (error stage)
  // Per light l, in double: ‖x_l‖² of the original image, and ‖x_l − x̂_l‖² derived from the Gram
  // diagonal and the projection (‖x'_l‖² − 2β̃_lᵀb_l + β̃_lᵀSβ̃_l with the stored β̃, b = Ẽᵀx'_l,
  // S = ẼᵀẼ): exact for what is stored, up to the float arithmetic of the reconstruction.
  std::vector<double> image_energy, image_squared_error;

  [[nodiscard]] std::size_t values() const { return mean.size(); }
  // x̂_l = m + Σ_k β(l, k) E_k, in float (the decompressor's arithmetic).
  [[nodiscard]] Image reconstruct(int light) const;
};

// Seconds spent in each stage of the compressor (summed over views).
// gram: the centring pass and the Gram kernel; gram_kernel: the kernel alone (its GFLOPS).
struct StageSeconds {
  double read = 0, gram = 0, eigen = 0, project = 0, error = 0, write = 0;
  double gram_kernel = 0;
};

// The PCA of one view (L images of equal size) on the chosen backend. `where` names the source
// in errors (sizes differ, non-finite values).
[[nodiscard]] ViewPca pca_view(const std::vector<Image>& images, const CompressOptions& options,
                               const std::string& where, StageSeconds* seconds = nullptr);

// Compresses every view of `source` into `writer` (opened for source.info() and options), one view
// in memory at a time, then writes the weights part. Does not commit the writer. Returns the report
// (relative error measured from what is stored, predicted error, sizes, times).
[[nodiscard]] CompressReport compress_btf(BtfSource& source, const CompressOptions& options, CompressedWriter& writer,
                                          Progress* progress = nullptr);

// Opens a writer on `out` (atomic: temporary then rename), compresses, commits. On any error
// the target is untouched and no temporary is left.
CompressReport compress_btf_to_file(BtfSource& source, const CompressOptions& options, const std::filesystem::path& out,
                                    Progress* progress = nullptr);

}  // namespace vkbtf
