// The synthesis feature space (docs/design.md §5): per texel one vector F(p) in R^D that holds every
// view's mean and eigen-texture values, each scaled by the square root of its weight, so that the
// overlap error of eq. (3) and the threshold of eq. (4) are plain RMS distances of feature vectors.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vkbtf::synth {

// A feature image: values[(y * width + x) * dims + d], row 0 at the top.
struct FeatureImage {
  int width = 0;
  int height = 0;
  int dims = 0;
  std::vector<float> values;

  [[nodiscard]] std::size_t texels() const { return static_cast<std::size_t>(width) * height; }
  [[nodiscard]] const float* at(std::size_t texel) const { return values.data() + texel * dims; }
  [[nodiscard]] const float* at(int x, int y) const { return at(static_cast<std::size_t>(y) * width + x); }
};

// One view of a compressed BTF as plain arrays (docs/design.md §4): the mean over lights and the C
// eigen-textures, each width * height * 3 floats (RGB interleaved, row 0 at the top), and the C
// eigenvalues λ_vk of the view's centred data (λ_k = Σ_l β_lk², the weights' squared norm).
struct ViewPca {
  std::span<const float> mean;
  std::vector<std::span<const float>> eigen_textures;
  std::span<const float> eigenvalues;
};

// Builds F(p) from a compressed BTF. `lights` is L, the light count the weights were computed
// over. `view_weights` are α_v; empty means α_v = 1/V. Layout of F(p), D = V·(C+1)·3:
//   for v: sqrt(α_v)·m_v(p).rgb, then for k = 1..C: sqrt(α_v·λ_vk / L)·E_vk(p).rgb
// so that |F(p) − F(q)|² = Σ_v α_v (1/L) Σ_l |x_vl(p) − x_vl(q)|² for the rank-C reconstruction
// x_vl = m_v + Σ_k β_vlk E_vk (exact when Σ_l β_lk = 0 and Σ_l β_lk β_lk' = λ_k δ_kk').
// Throws vkbtf::Error on inconsistent sizes (every view must have the same C), a negative
// eigenvalue or view weight, or L < 1.
[[nodiscard]] FeatureImage make_feature_image(int width, int height, int lights, std::span<const ViewPca> views,
                                              std::span<const double> view_weights = {});

// The same, one view at a time, for readers that stream a compressed file view by view:
// make_feature_image_storage allocates a zero image of D = views·(components+1)·3, and
// set_view_features fills view v's slice with weight α_v (checked like make_feature_image).
[[nodiscard]] FeatureImage make_feature_image_storage(int width, int height, int views, int components);
void set_view_features(FeatureImage& features, int view, int views, int lights, const ViewPca& pca, double alpha);

// A pair of exemplar texels compared by an overlap: a from the first patch, b from the second.
struct TexelPair {
  std::uint32_t a = 0;  // texel index y * width + x
  std::uint32_t b = 0;
};

// Eq. (3) and (4) over one overlap region of N = pairs.size() texels:
//   d = sqrt((1/N) Σ |F(a) − F(b)|²),  reference_rms = sqrt((1/N) Σ |F(a)|²),  d_max = ε·reference_rms.
struct OverlapError {
  double d = 0;
  double reference_rms = 0;
  double d_max = 0;
};

[[nodiscard]] OverlapError overlap_error(const FeatureImage& features, std::span<const TexelPair> pairs,
                                         double epsilon);

// Σ_d (a_d − b_d)² and Σ_d a_d² of two feature vectors (float lanes, summed in double).
void accumulate_distance(const float* a, const float* b, int dims, double& squared_difference, double& squared_norm);

// Feature gradient magnitude per texel (index y·width + x): sqrt(|F(x+1, y) − F(x, y)|² +
// |F(x, y+1) − F(x, y)|²), the forward differences of the quality measure; 0 on the last column
// and row, where it is undefined. `mean` is set to its mean over the (width − 1)·(height − 1)
// texels where it is defined (0 for an image of one row or column).
[[nodiscard]] std::vector<double> feature_gradient(const FeatureImage& features, double& mean);

// The ε at which two independent texels of a stationary exemplar sit right at the threshold on
// average: for texels a ≠ b drawn independently, E|F(a) − F(b)|² = 2·tr Σ and E|F(a)|² = |μ|² + tr Σ
// (μ, Σ the mean and covariance of F over the exemplar), so E[d²] = ε²·E[reference RMS²] for
//   ε = sqrt(2·tr Σ / (|μ|² + tr Σ)).
// Eq. (3) and (4) compare a patch with ε times its own RMS radiance: on an exemplar whose contrast
// makes this ε large, no pair of random patches meets a small ε. 0 for a constant image.
[[nodiscard]] double random_pair_epsilon(const FeatureImage& features);

// d / d_max with the degenerate cases made total: 0 when d = 0, +inf when d > 0 = d_max.
[[nodiscard]] double error_ratio(double d, double d_max);

}  // namespace vkbtf::synth
