// A tiny PCA-exact "compressed BTF" for synthesis tests: per view a mean and C eigen-textures with
// weights β (L × C) built so that Σ_l β_lk = 0 and Σ_l β_lk β_lk' = λ_k δ_kk' hold exactly (up to
// rounding), plus the brute-force reconstruction x_vl = m_v + Σ_k β_vlk E_vk.
#pragma once
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "synth/features.hpp"

namespace vkbtf::synth::test {

struct SyntheticBtf {
  int width = 0, height = 0, views = 0, lights = 0, components = 0;
  std::vector<std::vector<float>> mean;                   // [v] width*height*3
  std::vector<std::vector<std::vector<float>>> eigen;     // [v][k] width*height*3
  std::vector<std::vector<float>> eigenvalues;            // [v][k]
  std::vector<std::vector<std::vector<double>>> weights;  // [v][l][k]

  // Reconstructed RGB of texel p for view v, light l.
  [[nodiscard]] std::vector<double> radiance(int v, int l, std::size_t p) const {
    std::vector<double> rgb(3);
    for (int c = 0; c < 3; ++c) {
      double x = mean[v][p * 3 + c];
      for (int k = 0; k < components; ++k) x += weights[v][l][k] * eigen[v][k][p * 3 + c];
      rgb[c] = x;
    }
    return rgb;
  }

  [[nodiscard]] FeatureImage features() const {
    std::vector<ViewPca> pca(views);
    for (int v = 0; v < views; ++v) {
      pca[v].mean = mean[v];
      for (int k = 0; k < components; ++k) pca[v].eigen_textures.emplace_back(eigen[v][k]);
      pca[v].eigenvalues = eigenvalues[v];
    }
    return make_feature_image(width, height, lights, pca);
  }
};

inline SyntheticBtf make_synthetic_btf(int width, int height, int views, int lights, int components, unsigned seed) {
  SyntheticBtf b;
  b.width = width;
  b.height = height;
  b.views = views;
  b.lights = lights;
  b.components = components;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::size_t n = static_cast<std::size_t>(width) * height * 3;
  for (int v = 0; v < views; ++v) {
    std::vector<float> m(n);
    for (auto& x : m) x = static_cast<float>(0.2 + uni(rng));
    b.mean.push_back(m);
    std::vector<std::vector<float>> e(components, std::vector<float>(n));
    for (auto& img : e)
      for (auto& x : img) x = static_cast<float>(uni(rng) - 0.5);
    b.eigen.push_back(e);
    // Columns of β: centred random vectors, Gram-Schmidt orthonormalised (stay centred), scaled.
    std::vector<std::vector<double>> cols(components, std::vector<double>(lights));
    std::vector<float> lambda(components);
    for (int k = 0; k < components; ++k) {
      auto& c = cols[k];
      for (auto& x : c) x = uni(rng) - 0.5;
      double mean_c = 0;
      for (double x : c) mean_c += x;
      mean_c /= lights;
      for (auto& x : c) x -= mean_c;
      for (int j = 0; j < k; ++j) {
        double dot = 0;
        for (int l = 0; l < lights; ++l) dot += c[l] * cols[j][l];
        for (int l = 0; l < lights; ++l) c[l] -= dot * cols[j][l];
      }
      double norm = 0;
      for (double x : c) norm += x * x;
      norm = std::sqrt(norm);
      for (auto& x : c) x /= norm;
      lambda[k] = static_cast<float>(5.0 / (k + 1) + uni(rng));
    }
    std::vector<std::vector<double>> w(lights, std::vector<double>(components));
    for (int l = 0; l < lights; ++l)
      for (int k = 0; k < components; ++k) w[l][k] = cols[k][l] * std::sqrt(static_cast<double>(lambda[k]));
    b.weights.push_back(w);
    b.eigenvalues.push_back(lambda);
  }
  return b;
}

}  // namespace vkbtf::synth::test
