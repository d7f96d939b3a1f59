// Diamond-set search (docs/design.md §5): scores against an independent computation, acceptance, the
// kept set, warnings, determinism and bad settings.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "synth/search.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

FeatureImage noise_image(int size, int dims, unsigned seed, float offset) {
  FeatureImage f{size, size, dims, {}};
  f.values.resize(f.texels() * dims);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (std::size_t p = 0; p < f.texels(); ++p)
    for (int d = 0; d < dims; ++d) {
      // Noise whose amplitude varies over the image, so candidate sets differ in quality.
      const float amp = 0.05f + 0.5f * static_cast<float>(p % size) / size;
      f.values[p * dims + d] = offset + amp * uni(rng);
    }
  return f;
}

// A counting scorer wrapper: checks the batches it is given.
class CountingScorer final : public OverlapScorer {
 public:
  CountingScorer(OverlapScorer& inner, std::size_t batch) : inner_(inner), batch_(batch) {}
  void score(const std::vector<CandidateSet>& c, std::vector<OverlapScores>& s) override {
    ++calls;
    largest = std::max(largest, c.size());
    inner_.score(c, s);
  }
  [[nodiscard]] std::size_t preferred_batch() const override { return batch_; }
  int calls = 0;
  std::size_t largest = 0;

 private:
  OverlapScorer& inner_;
  std::size_t batch_;
};

}  // namespace

TEST_CASE("synth search: CPU scores equal an independent evaluation of the diamond formulas", "[synth]") {
  const int size = 40, T = 16;
  const FeatureImage f = noise_image(size, 3, 1, 1.0f);
  const TileGeometry g(T, 3, size, size);
  CpuOverlapScorer scorer(f, g);
  const CandidateSet set = draw_candidate(g, 5, 0);
  std::vector<OverlapScores> scores;
  scorer.score({set}, scores);
  REQUIRE(scores.size() == 1);
  for (Quadrant q : kQuadrants)
    for (int hc = 0; hc < 2; ++hc)
      for (int vc = 0; vc < 2; ++vc) {
        // Re-derive: a quadrant texel's tile position, then each diamond's patch position.
        double diff = 0, ref = 0;
        int n = 0;
        for (int b = 0; b < T / 2; ++b)
          for (int a = 0; a < T / 2; ++a) {
            if (std::abs(a - b) > std::min(3, T / 2 - 1 - std::max(a, b))) continue;
            const bool east = q == Quadrant::north_east || q == Quadrant::south_east;
            const bool north = q == Quadrant::north_east || q == Quadrant::north_west;
            const int x = east ? T / 2 + a : T / 2 - 1 - a;
            const int y = north ? T / 2 - 1 - b : T / 2 + b;
            const Texel hcen = set.horizontal[hc], vcen = set.vertical[vc];
            const int hx = hcen.x + x - T / 2, hy = hcen.y + (north ? y : y - T);
            const int vx = vcen.x + (east ? x - T : x), vy = vcen.y + y - T / 2;
            for (int d = 0; d < 3; ++d) {
              const double fa = f.at(hx, hy)[d], fb = f.at(vx, vy)[d];
              diff += (fa - fb) * (fa - fb);
              ref += fa * fa;
            }
            ++n;
          }
        const OverlapError& e = scores[0].overlaps[overlap_index(q, hc, vc)];
        CHECK(e.d == Approx(std::sqrt(diff / n)).epsilon(1e-12));
        CHECK(e.reference_rms == Approx(std::sqrt(ref / n)).epsilon(1e-12));
      }
}

TEST_CASE("synth search: candidates are valid, deterministic and independent of the batch size", "[synth]") {
  const FeatureImage f = noise_image(48, 2, 2, 1.0f);
  const TileGeometry g(32, 6, 48, 48);
  for (int i = 0; i < 50; ++i) {
    const CandidateSet c = draw_candidate(g, 9, i);
    for (const Texel& t : {c.horizontal[0], c.horizontal[1], c.vertical[0], c.vertical[1]}) CHECK(g.centre_valid(t));
    CHECK(c == draw_candidate(g, 9, i));
  }
  CHECK_FALSE(draw_candidate(g, 9, 0) == draw_candidate(g, 10, 0));
  CpuOverlapScorer cpu(f, g);
  CountingScorer small(cpu, 7), large(cpu, 100);
  const SearchSettings settings{0.2, 30, 4};
  const SearchResult a = search_diamonds(g, small, settings);
  const SearchResult b = search_diamonds(g, large, settings);
  CHECK(small.calls == 5);
  CHECK(small.largest == 7);
  CHECK(large.calls == 1);
  CHECK(a.diamonds == b.diamonds);
  CHECK(a.max_ratio == b.max_ratio);
  CHECK(a.kept_index == b.kept_index);
  // The thread count changes nothing, bit for bit.
  CpuOverlapScorer one(f, g, 1), three(f, g, 3);
  std::vector<CandidateSet> sets;
  for (int i = 0; i < 10; ++i) sets.push_back(draw_candidate(g, 4, i));
  std::vector<OverlapScores> s1, s3;
  one.score(sets, s1);
  three.score(sets, s3);
  REQUIRE(s1.size() == 10);
  REQUIRE(s3.size() == 10);
  for (int i = 0; i < 10; ++i)
    for (int k = 0; k < kOverlapCount; ++k) {
      CHECK(s1[i].overlaps[k].d == s3[i].overlaps[k].d);
      CHECK(s1[i].overlaps[k].reference_rms == s3[i].overlaps[k].reference_rms);
    }
}

TEST_CASE("synth search: the kept set is the accepted one with the smallest max d/d_max", "[synth]") {
  const int size = 40;
  const FeatureImage f = noise_image(size, 2, 3, 2.0f);
  const TileGeometry g(16, 2, size, size);
  CpuOverlapScorer cpu(f, g);
  const int tries = 40;
  std::vector<CandidateSet> all;
  for (int i = 0; i < tries; ++i) all.push_back(draw_candidate(g, 77, i));
  std::vector<OverlapScores> raw;
  cpu.score(all, raw);
  // Choose ε so that about half of the sets pass: the median of max(d / reference_rms).
  std::vector<double> needed;
  for (const auto& s : raw) {
    double worst = 0;
    for (const auto& e : s.overlaps) worst = std::max(worst, e.d / e.reference_rms);
    needed.push_back(worst);
  }
  std::vector<double> sorted = needed;
  std::sort(sorted.begin(), sorted.end());
  const double epsilon = 0.5 * (sorted[tries / 2 - 1] + sorted[tries / 2]);
  const SearchResult r = search_diamonds(g, cpu, {epsilon, tries, 77});
  int expected_accepted = 0, expected_kept = -1;
  for (int i = 0; i < tries; ++i)
    if (needed[i] < epsilon) {
      ++expected_accepted;
      if (expected_kept < 0 || needed[i] < needed[expected_kept]) expected_kept = i;
    }
  CHECK(r.accepted);
  CHECK(r.warning.empty());
  CHECK(r.accepted_count == expected_accepted);
  CHECK(r.kept_index == expected_kept);
  CHECK(r.diamonds == all[expected_kept]);
  CHECK(r.max_ratio == Approx(needed[expected_kept] / epsilon).epsilon(1e-9));
  for (const auto& e : r.scores.overlaps) {
    CHECK(e.d < e.d_max);
    CHECK(e.d_max == Approx(epsilon * e.reference_rms));
  }

  // A tolerance no set meets: the best seen is kept, with a warning stating its ratio.
  const SearchResult none = search_diamonds(g, cpu, {sorted.front() * 0.5, tries, 77});
  CHECK_FALSE(none.accepted);
  CHECK(none.accepted_count == 0);
  CHECK(none.kept_index == static_cast<int>(std::min_element(needed.begin(), needed.end()) - needed.begin()));
  CHECK(none.max_ratio == Approx(2.0).epsilon(1e-9));
  CHECK_THAT(none.warning, Catch::Contains("no diamond set of 40 tries") && Catch::Contains("max d/d_max = 2"));
}

TEST_CASE("synth search: a constant exemplar accepts the first set, bad settings are rejected", "[synth]") {
  FeatureImage flat{20, 20, 1, std::vector<float>(400, 0.3f)};
  const TileGeometry g(8, 1, 20, 20);
  CpuOverlapScorer cpu(flat, g);
  const SearchResult r = search_diamonds(g, cpu, {0.1, 10, 3});
  CHECK(r.accepted);
  CHECK(r.accepted_count == 10);
  CHECK(r.kept_index == 0);
  CHECK(r.max_ratio == 0);
  const SearchResult a = search_diamonds(g, cpu, {std::nullopt, 10, 3});  // automatic ε: r = 0 everywhere
  CHECK(a.accepted);
  CHECK(a.accepted_count == 10);
  CHECK(a.epsilon == kAutoEpsilonFloor);
  CHECK_THROWS_WITH(search_diamonds(g, cpu, {0.0, 10, 3}), Catch::Contains("epsilon 0 must be"));
  CHECK_THROWS_WITH(search_diamonds(g, cpu, {-1.0, 10, 3}), Catch::Contains("epsilon -1"));
  CHECK_THROWS_WITH(search_diamonds(g, cpu, {0.1, 0, 3}), Catch::Contains("tries 0 must be at least 1"));
  FeatureImage other{24, 20, 1, std::vector<float>(480, 0.3f)};
  CHECK_THROWS_WITH(CpuOverlapScorer(other, g), Catch::Contains("24x20 is not the 20x20 exemplar"));
}

TEST_CASE("synth search: the automatic epsilon is the nudged quarter quantile of max d/reference_rms", "[synth]") {
  // The rule on a plain list: nearest rank ⌈n/4⌉ (the 3rd smallest of 12), raised by 1e-9.
  const std::vector<double> r{0.9, 0.2, 0.7, 0.4, 1.1, 0.3, 0.8, 0.5, 0.6, 1.0, 0.35, 0.45};
  CHECK(auto_epsilon(r) == Approx(0.35 * (1 + kAutoEpsilonNudge)).epsilon(1e-15));
  CHECK(auto_epsilon({0.5}) > 0.5);
  CHECK(auto_epsilon({0.5}) < 0.5 * (1 + 1e-8));
  CHECK(auto_epsilon({0.0, 0.0, 0.0, 0.0}) == kAutoEpsilonFloor);  // a constant exemplar: every set still accepted
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(auto_epsilon({inf, inf, 0.5, inf, inf}) == Approx(0.5 * (1 + kAutoEpsilonNudge)));  // the finite ones
  CHECK(auto_epsilon({inf, inf}) == 1.0);
  CHECK_THROWS(auto_epsilon({}));

  // On a search: ε_auto of every scored set's r, a quarter accepted, the kept set the smallest r,
  // and a search given that ε by hand decides the same.
  const int size = 40, tries = 64;
  const FeatureImage f = noise_image(size, 2, 5, 2.0f);
  const TileGeometry g(16, 2, size, size);
  CpuOverlapScorer cpu(f, g);
  std::vector<CandidateSet> all;
  for (int i = 0; i < tries; ++i) all.push_back(draw_candidate(g, 21, i));
  std::vector<OverlapScores> raw;
  cpu.score(all, raw);
  std::vector<double> needed;
  for (const auto& s : raw) {
    double worst = 0;
    for (const auto& e : s.overlaps) worst = std::max(worst, e.d / e.reference_rms);
    needed.push_back(worst);
  }
  SearchSettings settings;
  settings.tries = tries;
  settings.seed = 21;
  REQUIRE_FALSE(settings.epsilon.has_value());  // auto is the default
  const SearchResult a = search_diamonds(g, cpu, settings);
  std::vector<double> sorted = needed;
  std::sort(sorted.begin(), sorted.end());
  REQUIRE(sorted[tries / 4 - 1] < sorted[tries / 4]);  // distinct around the quantile
  CHECK(a.epsilon_auto);
  CHECK(a.epsilon == Approx(sorted[tries / 4 - 1] * (1 + kAutoEpsilonNudge)).epsilon(1e-12));
  CHECK(a.accepted);
  CHECK(a.warning.empty());
  CHECK(a.accepted_count == tries / 4);
  const int smallest = static_cast<int>(std::min_element(needed.begin(), needed.end()) - needed.begin());
  CHECK(a.kept_index == smallest);
  CHECK(a.max_ratio == Approx(needed[smallest] / a.epsilon).epsilon(1e-9));
  for (const auto& e : a.scores.overlaps) CHECK(e.d_max == Approx(a.epsilon * e.reference_rms));
  const SearchResult given = search_diamonds(g, cpu, {a.epsilon, tries, 21});
  CHECK_FALSE(given.epsilon_auto);
  CHECK(given.epsilon == a.epsilon);
  CHECK(given.accepted_count == a.accepted_count);
  CHECK(given.kept_index == a.kept_index);
  CHECK(given.max_ratio == Approx(a.max_ratio).epsilon(1e-12));
}
