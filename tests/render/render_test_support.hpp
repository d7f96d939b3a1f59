// Renderer test support: a small generated material compressed to a file (CPU backends, so the
// material is the same whatever the device), and image comparisons.
#pragma once
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "btf/generator/generator.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "core/image.hpp"

namespace vkbtf::test {

inline std::filesystem::path make_compressed_material(const std::filesystem::path& out, const std::string& name,
                                                      int size, const DirectionSet& dirs, int components,
                                                      Storage storage, std::uint32_t seed = 3) {
  GeneratedBtf btf(MaterialParams{name, seed, size}, dirs, dirs, gpu::ComputeBackend::Cpu);
  CompressOptions o;
  o.components = components;
  o.storage = storage;
  o.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(btf, o, out);
  return out;
}

// Per value, the magnitude of the terms of CompressedBtf::reconstruct(view, light) that are rounded
// to half on the GPU (layers and weights): |m| + Σ_k |β_k E_k|; the GPU reconstruction is within
// kHalfUnit of it.
inline Image stored_magnitude(const CompressedBtf& file, std::size_t view, std::size_t light) {
  const CompressedBtf::ViewBasis basis = file.read_view(view);
  Image m = basis.mean;
  for (float& v : m.rgb) v = std::abs(v);
  for (int k = 0; k < file.components(); ++k) {
    const float b = std::abs(file.weight(view, light, k));
    for (std::size_t i = 0; i < m.rgb.size(); ++i) m.rgb[i] += b * std::abs(basis.eigen[k].rgb[i]);
  }
  return m;
}

inline constexpr double kHalfUnit = 1.0 / 2048.0;  // 2^-11: half's relative rounding step

inline double max_abs_difference(const Image& a, const Image& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) m = std::max(m, std::abs(double(a.rgb[i]) - double(b.rgb[i])));
  return m;
}

inline double mean_value(const Image& a) {
  double s = 0;
  for (float v : a.rgb) s += v;
  return a.rgb.empty() ? 0.0 : s / static_cast<double>(a.rgb.size());
}

// PSNR in dB of `test` against `reference`, linear values, peak = the reference's maximum.
inline double psnr_linear(const Image& test, const Image& reference) {
  double se = 0, peak = 0;
  for (std::size_t i = 0; i < test.rgb.size(); ++i) {
    const double d = double(test.rgb[i]) - double(reference.rgb[i]);
    se += d * d;
    peak = std::max(peak, double(reference.rgb[i]));
  }
  const double mse = se / static_cast<double>(test.rgb.size());
  return 10.0 * std::log10(peak * peak / std::max(mse, 1e-30));
}

}  // namespace vkbtf::test
