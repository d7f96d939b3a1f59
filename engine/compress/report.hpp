// The compression report: measured and predicted error, per-image RMSE and PSNR, sizes and ratios,
// dropped components and time per stage; accumulated view by view while the compressor streams.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/image.hpp"

namespace vkbtf {

struct ViewPca;

struct CompressReport {
  int components = 0;
  std::size_t views = 0, lights = 0;
  int width = 0, height = 0;
  std::string storage;         // "half" | "float"
  std::string backend;         // "gpu" | "cpu" (what ran)
  std::string backend_reason;  // why: requested, or what auto found on the device
  std::string source;

  // Global ‖X − X̂‖_F / ‖X‖_F over the whole BTF, linear radiance, X̂ rebuilt from what is stored.
  double relative_error = 0;
  // sqrt(Σ_v Σ_{k not kept} λ_vk / Σ_v ‖X_v‖_F²): the error of the exact (unrounded) rank-C PCA;
  // ‖X_v‖_F² is the energy of the original images, means included (not the centred data).
  double predicted_relative_error = 0;
  // Per image (one view/light pair): RMSE over its W·H·3 values, linear radiance (peak 1).
  double rmse_linear_mean = 0, rmse_linear_max = 0;
  // Per image PSNR in sRGB: both images clamped to [0,1], sRGB-encoded, scaled to 0..255 (not
  // rounded), peak 255; an image reconstructed exactly counts as kPsnrCapDb.
  double psnr_srgb_mean = 0, psnr_srgb_min = 0;
  static constexpr double kPsnrCapDb = 200.0;
  // verified: every image rebuilt from what is stored (CompressOptions::verify); the errors above
  // are then measured, else the linear ones are derived from the Gram matrix per image and the
  // PSNR is over the `rebuilt_images` sampled ones.
  bool verified = false;
  std::size_t rebuilt_images = 0;
  // Over the rebuilt images: max |RMSE derived − RMSE measured| / RMSE measured (0 when both are 0).
  double derived_error_check = 0;

  // stored: V·(C+1)·W·H·3 values (mean + eigen-textures) at the storage width, plus V·L·C weights
  // at 4 bytes. raw: V·L·W·H·3 values at the same storage width. ratio = stored / raw.
  std::size_t stored_bytes = 0, raw_bytes = 0;
  double ratio = 0;
  double paper_ratio = 0;              // C / L, the paper's figure (eigen-textures only, per light)
  std::size_t file_bytes = 0;          // size of the written file (headers and eigenvalues included); 0 if unknown
  std::size_t dropped_components = 0;  // over all views

  struct Seconds {
    double read = 0, gram = 0, eigen = 0, project = 0, error = 0, write = 0, total = 0;
    double gram_kernel = 0;  // the Gram kernel alone, inside gram
  } seconds;
  double gram_gflops = 0;  // views · 2·P·L² / seconds.gram_kernel

  [[nodiscard]] std::string to_json() const;   // pretty-printed JSON object
  [[nodiscard]] std::string to_table() const;  // a text table for people
};

// Accumulates the error terms view by view (the compressor keeps no image beyond the current view).
class ReportAccumulator {
 public:
  // Compares the originals of one view with their reconstructions from `pca` (as stored).
  // Also records the view's energy and squared error in pca.energy and pca.squared_error.
  void add_view(const std::vector<Image>& originals, ViewPca& pca);
  // Takes the per-image errors derived from the Gram (pca.image_*) and rebuilds only the lights l
  // of view `view` with (l + view) % kSampleStride == 0 (PSNR, and the check of the derived error).
  void add_view_derived(const std::vector<Image>& originals, ViewPca& pca, std::size_t view);
  static constexpr std::size_t kSampleStride = 16;
  // Fills the error fields of `report` (sizes and times are the caller's).
  void finish(CompressReport& report) const;

 private:
  double sum_sq_data_ = 0, sum_sq_error_ = 0, sum_tail_ = 0;
  double sum_rmse_ = 0, max_rmse_ = 0, sum_psnr_ = 0, min_psnr_ = 0;
  std::size_t images_ = 0, dropped_ = 0;
  std::size_t rebuilt_ = 0, psnr_images_ = 0;
  double check_ = 0;
  bool verified_ = true;
};

}  // namespace vkbtf
