// The synthesis feature space and the overlap error of eq. (3)/(4) (docs/design.md §5), CPU reference.
#include "synth/features.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace vkbtf::synth {

namespace {

void check_view(const ViewPca& view, int v, std::size_t texels, std::size_t components) {
  VKBTF_CHECK(view.mean.size() == texels * 3,
              "feature image: view " << v << " mean has " << view.mean.size() << " floats, expected " << texels * 3);
  VKBTF_CHECK(view.eigen_textures.size() == components, "feature image: view "
                                                            << v << " has " << view.eigen_textures.size()
                                                            << " eigen-textures, expected " << components);
  VKBTF_CHECK(view.eigenvalues.size() == components, "feature image: view " << v << " has " << view.eigenvalues.size()
                                                                            << " eigenvalues for " << components
                                                                            << " eigen-textures");
  for (std::size_t k = 0; k < components; ++k) {
    VKBTF_CHECK(view.eigen_textures[k].size() == texels * 3,
                "feature image: view " << v << " eigen-texture " << k + 1 << " has " << view.eigen_textures[k].size()
                                       << " floats, expected " << texels * 3);
    VKBTF_CHECK(view.eigenvalues[k] >= 0 && std::isfinite(view.eigenvalues[k]),
                "feature image: view " << v << " eigenvalue " << k + 1 << " = " << view.eigenvalues[k]
                                       << " is not a finite non-negative number");
  }
}

}  // namespace

FeatureImage make_feature_image_storage(int width, int height, int views, int components) {
  VKBTF_CHECK(width > 0 && height > 0, "feature image: size " << width << "x" << height << " is empty");
  VKBTF_CHECK(views >= 1, "feature image: no views");
  VKBTF_CHECK(components >= 0, "feature image: " << components << " components");
  FeatureImage f;
  f.width = width;
  f.height = height;
  f.dims = views * (components + 1) * 3;
  f.values.assign(f.texels() * static_cast<std::size_t>(f.dims), 0.0f);
  return f;
}

void set_view_features(FeatureImage& f, int v, int views, int lights, const ViewPca& pca, double alpha) {
  VKBTF_CHECK(lights >= 1, "feature image: light count L = " << lights << " must be at least 1");
  VKBTF_CHECK(views >= 1 && f.dims % (3 * views) == 0 && v >= 0 && v < views,
              "feature image: view " << v << " of " << views << " does not fit " << f.dims << " dimensions");
  VKBTF_CHECK(alpha >= 0 && std::isfinite(alpha),
              "feature image: view weight " << v << " = " << alpha << " is negative or not finite");
  const std::size_t per_view = static_cast<std::size_t>(f.dims / views);
  const std::size_t components = per_view / 3 - 1;
  const std::size_t texels = f.texels();
  check_view(pca, v, texels, components);
  std::vector<float> scale(components + 1);
  scale[0] = static_cast<float>(std::sqrt(alpha));
  for (std::size_t k = 0; k < components; ++k)
    scale[k + 1] = static_cast<float>(std::sqrt(alpha * pca.eigenvalues[k] / lights));
  for (std::size_t p = 0; p < texels; ++p) {
    float* out = f.values.data() + p * f.dims + v * per_view;
    for (int c = 0; c < 3; ++c) out[c] = scale[0] * pca.mean[p * 3 + c];
    for (std::size_t k = 0; k < components; ++k)
      for (int c = 0; c < 3; ++c) out[(k + 1) * 3 + c] = scale[k + 1] * pca.eigen_textures[k][p * 3 + c];
  }
}

FeatureImage make_feature_image(int width, int height, int lights, std::span<const ViewPca> views,
                                std::span<const double> view_weights) {
  VKBTF_CHECK(lights >= 1, "feature image: light count L = " << lights << " must be at least 1");
  VKBTF_CHECK(!views.empty(), "feature image: no views");
  VKBTF_CHECK(view_weights.empty() || view_weights.size() == views.size(),
              "feature image: " << view_weights.size() << " view weights for " << views.size() << " views");
  const int count = static_cast<int>(views.size());
  FeatureImage f = make_feature_image_storage(width, height, count, static_cast<int>(views[0].eigen_textures.size()));
  for (int v = 0; v < count; ++v)
    set_view_features(f, v, count, lights, views[v], view_weights.empty() ? 1.0 / count : view_weights[v]);
  return f;
}

std::vector<double> feature_gradient(const FeatureImage& f, double& mean) {
  std::vector<double> gradient(f.texels(), 0.0);
  double sum = 0;
  for (int y = 0; y + 1 < f.height; ++y)
    for (int x = 0; x + 1 < f.width; ++x) {
      const float *here = f.at(x, y), *right = f.at(x + 1, y), *below = f.at(x, y + 1);
      double s = 0;
      for (int d = 0; d < f.dims; ++d) {
        const double gx = static_cast<double>(right[d]) - here[d], gy = static_cast<double>(below[d]) - here[d];
        s += gx * gx + gy * gy;
      }
      const double m = std::sqrt(s);
      gradient[static_cast<std::size_t>(y) * f.width + x] = m;
      sum += m;
    }
  const double defined = static_cast<double>(f.width - 1) * (f.height - 1);
  mean = defined > 0 ? sum / defined : 0.0;
  return gradient;
}

void accumulate_distance(const float* a, const float* b, int dims, double& squared_difference, double& squared_norm) {
  // Eight independent float lanes let the compiler vectorise without reassociating one sum.
  constexpr int kLanes = 8;
  float diff[kLanes] = {}, norm[kLanes] = {};
  int d = 0;
  for (; d + kLanes <= dims; d += kLanes)
    for (int j = 0; j < kLanes; ++j) {
      const float delta = a[d + j] - b[d + j];
      diff[j] += delta * delta;
      norm[j] += a[d + j] * a[d + j];
    }
  double sum_diff = 0, sum_norm = 0;
  for (; d < dims; ++d) {
    const double delta = static_cast<double>(a[d]) - b[d];
    sum_diff += delta * delta;
    sum_norm += static_cast<double>(a[d]) * a[d];
  }
  for (int j = 0; j < kLanes; ++j) {
    sum_diff += diff[j];
    sum_norm += norm[j];
  }
  squared_difference += sum_diff;
  squared_norm += sum_norm;
}

OverlapError overlap_error(const FeatureImage& features, std::span<const TexelPair> pairs, double epsilon) {
  OverlapError e;
  if (pairs.empty()) return e;
  double diff = 0, ref = 0;
  const std::size_t texels = features.texels();
  for (const TexelPair& pair : pairs) {
    if (pair.a >= texels || pair.b >= texels)
      VKBTF_FATAL("overlap pair (" << pair.a << ", " << pair.b << ") outside a " << texels << "-texel image");
    accumulate_distance(features.at(pair.a), features.at(pair.b), features.dims, diff, ref);
  }
  const double n = static_cast<double>(pairs.size());
  e.d = std::sqrt(diff / n);
  e.reference_rms = std::sqrt(ref / n);
  e.d_max = epsilon * e.reference_rms;
  return e;
}

double random_pair_epsilon(const FeatureImage& f) {
  VKBTF_CHECK(f.texels() > 0 && f.dims > 0 && f.values.size() == f.texels() * static_cast<std::size_t>(f.dims),
              "random-pair epsilon: feature image of " << f.width << "x" << f.height << "x" << f.dims << " holds "
                                                       << f.values.size() << " values");
  const double n = static_cast<double>(f.texels());
  const auto dims = static_cast<std::size_t>(f.dims);
  // Texel by texel (the feature image is texel-major), each dimension's sums in texel order.
  std::vector<double> mean(dims, 0.0), var(dims, 0.0);
  for (std::size_t p = 0; p < f.texels(); ++p) {
    const float* v = f.at(p);
    for (std::size_t d = 0; d < dims; ++d) mean[d] += v[d];
  }
  for (double& m : mean) m /= n;
  for (std::size_t p = 0; p < f.texels(); ++p) {
    const float* v = f.at(p);
    for (std::size_t d = 0; d < dims; ++d) var[d] += (v[d] - mean[d]) * (v[d] - mean[d]);
  }
  double mean_norm = 0, trace = 0;
  for (std::size_t d = 0; d < dims; ++d) {
    mean_norm += mean[d] * mean[d];
    trace += var[d] / n;
  }
  return mean_norm + trace > 0 ? std::sqrt(2 * trace / (mean_norm + trace)) : 0.0;
}

double error_ratio(double d, double d_max) {
  if (d == 0) return 0;
  if (d_max <= 0) return std::numeric_limits<double>::infinity();
  return d / d_max;
}

}  // namespace vkbtf::synth
