// The normalisation of the overlap error d (eq. 3) against its threshold d_max (eq. 4): both are
// per-texel RMS values over the same texel pairs in the same weighted feature space, so a patch
// compared with itself gives d = 0, and on i.i.d. noise of mean μ and covariance Σ
// E[d²] = ε²·E[d_max²/ε²] exactly at ε* = sqrt(2·tr Σ / (|μ|² + tr Σ)) (random_pair_epsilon).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "synth/search.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

constexpr int kDims = 6;
double mean_of(int d) { return 1.0 + 0.2 * d; }
double sigma_of(int d) { return 0.3 + 0.05 * d; }

// I.i.d. noise: dimension d uniform with mean μ_d and standard deviation σ_d.
FeatureImage iid_noise(int size, unsigned seed) {
  FeatureImage f{size, size, kDims, std::vector<float>(static_cast<std::size_t>(size) * size * kDims)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-std::sqrt(3.0), std::sqrt(3.0));  // variance 1
  for (std::size_t p = 0; p < f.texels(); ++p)
    for (int d = 0; d < kDims; ++d) f.values[p * kDims + d] = static_cast<float>(mean_of(d) + sigma_of(d) * uni(rng));
  return f;
}

double population_epsilon() {
  double trace = 0, mean_norm = 0;
  for (int d = 0; d < kDims; ++d) trace += sigma_of(d) * sigma_of(d), mean_norm += mean_of(d) * mean_of(d);
  return std::sqrt(2 * trace / (mean_norm + trace));
}

}  // namespace

TEST_CASE("synth overlap normalisation: a patch against itself has d = 0, a constant exemplar meets any epsilon",
          "[synth]") {
  const FeatureImage noise = iid_noise(48, 1);
  std::vector<TexelPair> same;
  for (std::uint32_t i = 0; i < 200; ++i) same.push_back({i * 7, i * 7});
  const OverlapError e = overlap_error(noise, same, 0.1);
  CHECK(e.d == 0.0);
  CHECK(e.reference_rms > 0.0);
  CHECK(error_ratio(e.d, e.d_max) == 0.0);

  FeatureImage flat{48, 48, kDims, std::vector<float>(48 * 48 * kDims, 0.75f)};
  CHECK(random_pair_epsilon(flat) == 0.0);
  const TileGeometry g(16, 2, 48, 48);
  CpuOverlapScorer scorer(flat, g, 1);
  const SearchResult r = search_diamonds(g, scorer, {1e-6, 16, 2});
  CHECK(r.accepted_count == 16);
  CHECK(r.max_ratio == 0.0);
  // The reference RMS is the RMS radiance of the first patch: sqrt(D) · 0.75 here.
  CHECK(r.scores.overlaps[0].reference_rms == Approx(std::sqrt(double(kDims)) * 0.75).epsilon(1e-6));
}

TEST_CASE("synth overlap normalisation: on i.i.d. noise d matches d_max on average at the random-pair epsilon",
          "[synth]") {
  const int size = 128;
  const FeatureImage noise = iid_noise(size, 7);
  const double eps_star = population_epsilon();
  // The sample's own moments give the same ε* to well within a percent.
  CHECK(random_pair_epsilon(noise) == Approx(eps_star).epsilon(0.01));

  const TileGeometry g(16, 2, size, size);
  CpuOverlapScorer scorer(noise, g, 2);
  std::vector<CandidateSet> sets;
  for (int i = 0; i < 64; ++i) sets.push_back(draw_candidate(g, 11, i));
  std::vector<OverlapScores> scores;
  scorer.score(sets, scores);
  double d2 = 0, ref2 = 0, ratio = 0;
  for (const OverlapScores& s : scores)
    for (const OverlapError& e : s.overlaps) {
      d2 += e.d * e.d;
      ref2 += e.reference_rms * e.reference_rms;
      ratio += e.d / (eps_star * e.reference_rms);
    }
  const double n = 64.0 * kOverlapCount;
  INFO("eps* = " << eps_star << ", mean d^2 = " << d2 / n << ", mean ref^2 = " << ref2 / n);
  // E[d²] = 2 tr Σ and E[ref²] = |μ|² + tr Σ: their ratio is ε*² (to sampling noise of ~1 %).
  CHECK(d2 / ref2 == Approx(eps_star * eps_star).epsilon(0.03));
  // Per overlap, d/d_max at ε* is about 1 (a little below: E sqrt ≤ sqrt E).
  CHECK(ratio / n == Approx(1.0).epsilon(0.05));
  // So twice ε* accepts every set and half of it none.
  CHECK(search_diamonds(g, scorer, {2 * eps_star, 64, 11}).accepted_count == 64);
  CHECK(search_diamonds(g, scorer, {0.5 * eps_star, 64, 11}).accepted_count == 0);
}
