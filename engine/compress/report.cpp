// The compression report: error terms accumulated per view, JSON and text output.
#include "compress/report.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/parallel_for.hpp"
#include "compress/pca.hpp"
#include "core/error.hpp"
#include "io/srgb.hpp"

namespace vkbtf {

namespace {

// 255 · linear_to_srgb_exact (the engine's sRGB encoder, io/srgb.hpp) of a float through a table
// indexed by the float's exponent and top 10 mantissa bits (1024 segments per octave, linearly
// interpolated in the remaining bits), from 2^-9 up to 1; up to the toe's end (kSrgbLinearToeEnd)
// the encoder itself runs. Relative segment width ≤ 2^-10 gives an interpolation error below 3e-8
// of the value (the power law's h²/8 · |f''| / f = (2^-10)² / 8 · 0.417 · 0.583), under 1e-5 of
// one 8-bit level; the table (147 KiB) stays in cache, where std::pow per value would dominate the
// compressor's time. The segments are built from the power law alone (srgb_power_law, also below
// the toe's end, never used there), so no segment straddles the curve's kink. Equal inputs give
// equal outputs.
class SrgbTable {
 public:
  SrgbTable() : segments_(kSegments) {
    auto power_law = [](std::uint32_t bits) { return 255.0 * srgb_power_law(std::bit_cast<float>(bits)); };
    for (std::uint32_t i = 0; i < kSegments; ++i) {
      const std::uint32_t first = (kFirstIndex + i) << kFractionBits;
      const double start = power_law(first), end = power_law(first + (1u << kFractionBits));
      segments_[i] = {start, end - start};
    }
  }
  [[nodiscard]] double operator()(float linear) const {
    if (linear >= 1.0f) return 255.0;
    if (!(static_cast<double>(linear) > kSrgbLinearToeEnd))
      return linear > 0.0f ? 255.0 * linear_to_srgb_exact(linear) : 0.0;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(linear);
    const Segment& s = segments_[(bits >> kFractionBits) - kFirstIndex];
    constexpr double kScale = 1.0 / (1u << kFractionBits);
    return s.start + static_cast<double>(bits & ((1u << kFractionBits) - 1)) * kScale * s.rise;
  }

 private:
  struct Segment {
    double start, rise;
  };
  static constexpr std::uint32_t kFractionBits = 13;               // 23 mantissa bits − 10 index bits
  static constexpr std::uint32_t kFirstIndex = (127u - 9u) << 10;  // exponent of 2^-9 < kSrgbLinearToeEnd
  static constexpr std::uint32_t kSegments = 9u << 10;             // the octaves [2^-9, 1)
  std::vector<Segment> segments_;
};

struct ImageError {
  double data = 0, sq = 0, rmse = 0, psnr = 0;
};

// The error of light `light`'s reconstruction, rebuilt block by block with exactly the float
// arithmetic of ViewPca::reconstruct (mean, then + β_k E_k for k = 0.., zero weights skipped).
ImageError image_error(const Image& original, const ViewPca& pca, int light, const SrgbTable& srgb) {
  const std::vector<float>& a = original.rgb;
  const std::size_t p = pca.mean.size();
  constexpr std::size_t kBlock = 2048;
  float rebuilt[kBlock];
  // Four interleaved partial sums per quantity (added at the end) so the additions do not wait
  // on each other; the order is fixed, so the result is the same on every run.
  struct Sums {
    double data = 0, sq = 0, sq_srgb = 0;
    void add(float original_value, float rebuilt_value, const SrgbTable& table) {
      const double x = original_value, y = rebuilt_value;
      const double d = table(original_value) - table(rebuilt_value);
      data += x * x;
      sq += (x - y) * (x - y);
      sq_srgb += d * d;
    }
  } s0, s1, s2, s3;
  for (std::size_t begin = 0; begin < p; begin += kBlock) {
    const std::size_t n = std::min(kBlock, p - begin);
    Eigen::Map<Eigen::ArrayXf> block(rebuilt, static_cast<Eigen::Index>(n));
    block = Eigen::Map<const Eigen::ArrayXf>(pca.mean.data() + begin, static_cast<Eigen::Index>(n));
    for (int k = 0; k < pca.components; ++k) {
      const float b = pca.weights[static_cast<std::size_t>(light) * pca.components + k];
      if (b == 0.0f) continue;
      const float* column = pca.eigen.data() + static_cast<std::size_t>(k) * p + begin;
      block += b * Eigen::Map<const Eigen::ArrayXf>(column, static_cast<Eigen::Index>(n));  // float, no FMA
    }
    const float* x = a.data() + begin;
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      s0.add(x[i], rebuilt[i], srgb);
      s1.add(x[i + 1], rebuilt[i + 1], srgb);
      s2.add(x[i + 2], rebuilt[i + 2], srgb);
      s3.add(x[i + 3], rebuilt[i + 3], srgb);
    }
    for (; i < n; ++i) s0.add(x[i], rebuilt[i], srgb);
  }
  ImageError e;
  e.data = (s0.data + s1.data) + (s2.data + s3.data);
  e.sq = (s0.sq + s1.sq) + (s2.sq + s3.sq);
  const double sum_sq_srgb = (s0.sq_srgb + s1.sq_srgb) + (s2.sq_srgb + s3.sq_srgb);
  const double n = static_cast<double>(a.size());
  e.rmse = std::sqrt(e.sq / n);
  const double mse_srgb = sum_sq_srgb / n;
  e.psnr = mse_srgb > 0 ? std::min(CompressReport::kPsnrCapDb, 10.0 * std::log10(255.0 * 255.0 / mse_srgb))
                        : CompressReport::kPsnrCapDb;
  return e;
}

}  // namespace

namespace {

// |RMSE derived − RMSE measured| / RMSE measured for one image (0 when both are 0).
double derived_difference(double derived_sq, double measured_sq) {
  const double measured = std::sqrt(measured_sq), derived = std::sqrt(derived_sq);
  if (measured == 0) return derived == 0 ? 0.0 : 1.0;
  return std::abs(derived - measured) / measured;
}

}  // namespace

void ReportAccumulator::add_view(const std::vector<Image>& originals, ViewPca& pca) {
  static const SrgbTable srgb;
  std::vector<ImageError> errors(originals.size());
  parallel_for(originals.size(), hardware_threads(),
               [&](std::size_t l) { errors[l] = image_error(originals[l], pca, static_cast<int>(l), srgb); });
  const bool derived = pca.image_squared_error.size() == originals.size();
  double view_data = 0, view_error = 0;
  for (std::size_t l = 0; l < errors.size(); ++l) {  // in light order: deterministic
    const ImageError& e = errors[l];
    sum_rmse_ += e.rmse;
    max_rmse_ = std::max(max_rmse_, e.rmse);
    sum_psnr_ += e.psnr;
    min_psnr_ = psnr_images_ == 0 ? e.psnr : std::min(min_psnr_, e.psnr);
    ++psnr_images_;
    ++images_;
    ++rebuilt_;
    if (derived) check_ = std::max(check_, derived_difference(pca.image_squared_error[l], e.sq));
    view_data += e.data;
    view_error += e.sq;
  }
  // The rank-C PCA of the centred data X' leaves exactly Σ_{k not kept} λ_k = ‖X' − X̂'‖_F²
  // (Eckart–Young; the λ are the eigenvalues of G = X'ᵀX'). The mean is added back unchanged,
  // so this is also ‖X − X̂‖_F², while the denominator is the energy of the uncentred data
  // ‖X‖_F² = Σ_l ‖x_l‖² (means included): predicted = sqrt(Σ_v tail_v / Σ_v ‖X_v‖_F²).
  // tail_v = pca.discarded, evaluated as trace(G) − Σ_{k kept} λ_k in double (see pca.cpp).
  sum_tail_ += pca.discarded;
  dropped_ += static_cast<std::size_t>(pca.dropped);
  sum_sq_data_ += view_data;
  sum_sq_error_ += view_error;
  pca.energy = view_data;
  pca.squared_error = view_error;
}

void ReportAccumulator::add_view_derived(const std::vector<Image>& originals, ViewPca& pca, std::size_t view) {
  static const SrgbTable srgb;
  VKBTF_CHECK(pca.image_squared_error.size() == originals.size() && pca.image_energy.size() == originals.size(),
              "report: the view's PCA carries no per-image errors");
  verified_ = false;
  std::vector<std::size_t> sample;
  for (std::size_t l = 0; l < originals.size(); ++l)
    if ((l + view) % kSampleStride == 0) sample.push_back(l);
  std::vector<ImageError> errors(sample.size());
  parallel_for(sample.size(), hardware_threads(), [&](std::size_t i) {
    errors[i] = image_error(originals[sample[i]], pca, static_cast<int>(sample[i]), srgb);
  });
  for (std::size_t i = 0; i < sample.size(); ++i) {
    sum_psnr_ += errors[i].psnr;
    min_psnr_ = psnr_images_ == 0 ? errors[i].psnr : std::min(min_psnr_, errors[i].psnr);
    ++psnr_images_;
    ++rebuilt_;
    check_ = std::max(check_, derived_difference(pca.image_squared_error[sample[i]], errors[i].sq));
  }
  const double values = static_cast<double>(pca.values());
  double view_data = 0, view_error = 0;
  for (std::size_t l = 0; l < originals.size(); ++l) {  // in light order: deterministic
    const double rmse = std::sqrt(pca.image_squared_error[l] / values);
    sum_rmse_ += rmse;
    max_rmse_ = std::max(max_rmse_, rmse);
    ++images_;
    view_data += pca.image_energy[l];
    view_error += pca.image_squared_error[l];
  }
  sum_tail_ += pca.discarded;  // as in add_view
  dropped_ += static_cast<std::size_t>(pca.dropped);
  sum_sq_data_ += view_data;
  sum_sq_error_ += view_error;
  pca.energy = view_data;
  pca.squared_error = view_error;
}

void ReportAccumulator::finish(CompressReport& r) const {
  const double n = static_cast<double>(std::max<std::size_t>(images_, 1));
  r.relative_error = sum_sq_data_ > 0 ? std::sqrt(sum_sq_error_ / sum_sq_data_) : 0.0;
  r.predicted_relative_error = sum_sq_data_ > 0 ? std::sqrt(sum_tail_ / sum_sq_data_) : 0.0;
  r.rmse_linear_mean = sum_rmse_ / n;
  r.rmse_linear_max = max_rmse_;
  r.psnr_srgb_mean = sum_psnr_ / static_cast<double>(std::max<std::size_t>(psnr_images_, 1));
  r.psnr_srgb_min = min_psnr_;
  r.dropped_components = dropped_;
  r.verified = verified_;
  r.rebuilt_images = rebuilt_;
  r.derived_error_check = check_;
}

std::string CompressReport::to_json() const {
  nlohmann::json j;
  j["components"] = components;
  j["views"] = views;
  j["lights"] = lights;
  j["width"] = width;
  j["height"] = height;
  j["storage"] = storage;
  j["backend"] = backend;
  j["backend_reason"] = backend_reason;
  j["source"] = source;
  j["relative_error"] = relative_error;
  j["predicted_relative_error"] = predicted_relative_error;
  j["error_space"] = "linear radiance; PCA on linear values";
  j["rmse_linear_mean"] = rmse_linear_mean;
  j["rmse_linear_max"] = rmse_linear_max;
  j["psnr_srgb_mean"] = psnr_srgb_mean;
  j["psnr_srgb_min"] = psnr_srgb_min;
  j["verified"] = verified;
  j["rebuilt_images"] = rebuilt_images;
  j["derived_error_check"] = derived_error_check;
  j["error_method"] = verified ? "every image rebuilt from what is stored"
                               : "linear errors per image from the Gram matrix and the projection (exact for what is "
                                 "stored); PSNR over the rebuilt sample";
  j["psnr_space"] = "sRGB after clamping to [0,1], peak 255, per image; exact images count as 200 dB";
  j["stored_bytes"] = stored_bytes;
  j["raw_bytes"] = raw_bytes;
  j["ratio"] = ratio;
  j["ratio_counts"] =
      "stored = mean + C eigen-textures per view at the storage width + weights at 4 bytes; "
      "raw = every image at the storage width";
  j["paper_ratio"] = paper_ratio;
  j["file_bytes"] = file_bytes;
  j["dropped_components"] = dropped_components;
  j["seconds"] = {{"read", seconds.read},   {"gram", seconds.gram},
                  {"eigen", seconds.eigen}, {"project", seconds.project},
                  {"error", seconds.error}, {"write", seconds.write},
                  {"total", seconds.total}, {"gram_kernel", seconds.gram_kernel}};
  j["gram_gflops"] = gram_gflops;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);  // a non-UTF-8 source: U+FFFD
}

std::string CompressReport::to_table() const {
  std::string out;
  char line[256];
  auto row = [&](const char* name, const std::string& value) {
    std::snprintf(line, sizeof line, "  %-26s %s\n", name, value.c_str());
    out += line;
  };
  auto num = [](const char* fmt, double v) {
    char b[64];
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  out += "compression report\n";
  row("source", source);
  row("size", std::to_string(width) + " x " + std::to_string(height) + ", " + std::to_string(views) + " views x " +
                  std::to_string(lights) + " lights");
  row("components / storage", std::to_string(components) + " / " + storage + " (backend " + backend + ")");
  row("backend", backend + ": " + backend_reason);
  row("relative error", num("%.4f %%", 100 * relative_error) +
                            (verified ? " (linear, every image rebuilt from what is stored)"
                                      : " (linear, per image from the Gram matrix, exact for what is stored)"));
  row("predicted relative error", num("%.4f %%", 100 * predicted_relative_error) + " (discarded eigenvalues)");
  row("RMSE per image", num("mean %.6g", rmse_linear_mean) + num(", max %.6g linear (peak 1)", rmse_linear_max));
  row("PSNR per image", num("mean %.2f dB", psnr_srgb_mean) + num(", min %.2f dB sRGB, peak 255", psnr_srgb_min) +
                            (verified ? "" : " (over " + std::to_string(rebuilt_images) + " rebuilt images)"));
  row("derived error check", num("%.2e", derived_error_check) +
                                 " (max relative RMSE difference, derived vs rebuilt, over " +
                                 std::to_string(rebuilt_images) + " images)");
  row("stored / raw bytes", std::to_string(stored_bytes) + " / " + std::to_string(raw_bytes) + " (both at " + storage +
                                " width; weights at float)");
  row("ratio", num("%.3f %%", 100 * ratio) + num(" (paper's C/L: %.3f %%)", 100 * paper_ratio));
  if (file_bytes) row("file bytes", std::to_string(file_bytes));
  row("dropped components", std::to_string(dropped_components));
  row("seconds", num("read %.3f", seconds.read) + num(", gram %.3f", seconds.gram) +
                     num(", eigen %.3f", seconds.eigen) + num(", project %.3f", seconds.project) +
                     num(", error %.3f", seconds.error) + num(", write %.3f", seconds.write) +
                     num(", total %.3f", seconds.total));
  if (gram_gflops > 0)
    row("gram kernel", num("%.3f s", seconds.gram_kernel) + num(", %.1f GFLOPS (2·P·L² per view)", gram_gflops));
  return out;
}

}  // namespace vkbtf
