// Feature space and overlap error (docs/design.md §5): feature-space d equals the brute-force RMS
// difference of the reconstructed BTF over all view/light pairs; d_max is ε times the RMS radiance.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "synthetic_btf.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

TEST_CASE("synth features: the weights satisfy the PCA identities", "[synth]") {
  const auto btf = test::make_synthetic_btf(4, 3, 2, 6, 3, 11);
  for (int v = 0; v < btf.views; ++v)
    for (int k = 0; k < btf.components; ++k)
      for (int k2 = 0; k2 < btf.components; ++k2) {
        double sum = 0, dot = 0;
        for (int l = 0; l < btf.lights; ++l) {
          sum += btf.weights[v][l][k];
          dot += btf.weights[v][l][k] * btf.weights[v][l][k2];
        }
        CHECK(std::abs(sum) < 1e-9);
        CHECK(dot == Approx(k == k2 ? btf.eigenvalues[v][k] : 0.0).margin(1e-9));
      }
}

TEST_CASE("synth features: feature-space overlap error equals brute force over views and lights", "[synth]") {
  const auto btf = test::make_synthetic_btf(9, 7, 3, 8, 4, 5);
  const FeatureImage f = btf.features();
  REQUIRE(f.dims == 3 * (4 + 1) * 3);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::uint32_t> texel(0, static_cast<std::uint32_t>(f.texels() - 1));
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<TexelPair> pairs(1 + trial * 7);
    for (auto& pair : pairs) pair = {texel(rng), texel(rng)};
    const double epsilon = 0.25;
    const OverlapError e = overlap_error(f, pairs, epsilon);
    // Brute force: mean over views of the per-view mean over lights of the mean over the region
    // of the squared RGB difference (summed over channels).
    double diff = 0, ref = 0;
    for (int v = 0; v < btf.views; ++v) {
      double view_diff = 0, view_ref = 0;
      for (int l = 0; l < btf.lights; ++l)
        for (const auto& pair : pairs) {
          const auto xa = btf.radiance(v, l, pair.a);
          const auto xb = btf.radiance(v, l, pair.b);
          for (int c = 0; c < 3; ++c) {
            view_diff += (xa[c] - xb[c]) * (xa[c] - xb[c]);
            view_ref += xa[c] * xa[c];
          }
        }
      diff += view_diff / btf.lights / static_cast<double>(pairs.size());
      ref += view_ref / btf.lights / static_cast<double>(pairs.size());
    }
    const double brute_d = std::sqrt(diff / btf.views);
    const double brute_ref = std::sqrt(ref / btf.views);
    CHECK(std::abs(e.d - brute_d) <= 1e-5 * brute_d);
    CHECK(std::abs(e.reference_rms - brute_ref) <= 1e-5 * brute_ref);
    CHECK(e.d_max == Approx(epsilon * e.reference_rms).epsilon(1e-12));
  }
}

TEST_CASE("synth features: explicit view weights scale each view's share", "[synth]") {
  const auto btf = test::make_synthetic_btf(3, 3, 2, 5, 2, 9);
  std::vector<ViewPca> pca(2);
  for (int v = 0; v < 2; ++v) {
    pca[v].mean = btf.mean[v];
    for (int k = 0; k < 2; ++k) pca[v].eigen_textures.emplace_back(btf.eigen[v][k]);
    pca[v].eigenvalues = btf.eigenvalues[v];
  }
  const std::vector<double> only_first{1.0, 0.0};
  const FeatureImage f = make_feature_image(3, 3, 5, pca, only_first);
  const std::vector<TexelPair> pairs{{0, 4}, {2, 7}};
  double diff = 0;
  for (int l = 0; l < 5; ++l)
    for (const auto& pair : pairs) {
      const auto xa = btf.radiance(0, l, pair.a), xb = btf.radiance(0, l, pair.b);
      for (int c = 0; c < 3; ++c) diff += (xa[c] - xb[c]) * (xa[c] - xb[c]);
    }
  CHECK(overlap_error(f, pairs, 1.0).d == Approx(std::sqrt(diff / 5 / 2)).epsilon(1e-5));
}

TEST_CASE("synth features: inconsistent compressed arrays are rejected", "[synth]") {
  const auto btf = test::make_synthetic_btf(3, 2, 2, 4, 2, 1);
  std::vector<ViewPca> pca(2);
  for (int v = 0; v < 2; ++v) {
    pca[v].mean = btf.mean[v];
    for (int k = 0; k < 2; ++k) pca[v].eigen_textures.emplace_back(btf.eigen[v][k]);
    pca[v].eigenvalues = btf.eigenvalues[v];
  }
  CHECK_THROWS_WITH(make_feature_image(3, 2, 0, pca), Catch::Contains("light count"));
  CHECK_THROWS_WITH(make_feature_image(4, 2, 4, pca), Catch::Contains("view 0 mean"));
  auto fewer = pca;
  fewer[1].eigen_textures.pop_back();
  CHECK_THROWS_WITH(make_feature_image(3, 2, 4, fewer), Catch::Contains("view 1 has 1 eigen-textures, expected 2"));
  const std::vector<float> negative{1.0f, -1.0f};
  auto bad = pca;
  bad[0].eigenvalues = negative;
  CHECK_THROWS_WITH(make_feature_image(3, 2, 4, bad), Catch::Contains("eigenvalue 2"));
  const std::vector<double> one_weight{1.0};
  CHECK_THROWS_WITH(make_feature_image(3, 2, 4, pca, one_weight), Catch::Contains("1 view weights for 2 views"));
  CHECK(error_ratio(0, 0) == 0);
  CHECK(std::isinf(error_ratio(1, 0)));
  CHECK(error_ratio(1, 4) == 0.25);
}

TEST_CASE("synth features: view-by-view filling equals the whole-BTF call", "[synth]") {
  const auto btf = test::make_synthetic_btf(5, 4, 3, 6, 2, 17);
  const FeatureImage whole = btf.features();
  FeatureImage streamed = make_feature_image_storage(5, 4, 3, 2);
  for (int v = 2; v >= 0; --v) {  // any order
    ViewPca pca;
    pca.mean = btf.mean[v];
    for (int k = 0; k < 2; ++k) pca.eigen_textures.emplace_back(btf.eigen[v][k]);
    pca.eigenvalues = btf.eigenvalues[v];
    set_view_features(streamed, v, 3, 6, pca, 1.0 / 3);
  }
  CHECK(streamed.dims == whole.dims);
  CHECK(streamed.values == whole.values);
  ViewPca wrong;
  wrong.mean = btf.mean[0];
  CHECK_THROWS_WITH(set_view_features(streamed, 0, 3, 6, wrong, 1.0), Catch::Contains("0 eigen-textures, expected 2"));
  CHECK_THROWS_WITH(set_view_features(streamed, 3, 3, 6, wrong, 1.0), Catch::Contains("view 3 of 3"));
}
