// Diamond-set search: candidate draws, the CPU overlap scorer, keeping the best accepted set.
#include "synth/search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "synth/edge_strips.hpp"
#include "synth/random.hpp"

namespace vkbtf::synth {

double OverlapScores::max_ratio() const {
  double worst = 0;
  for (const OverlapError& e : overlaps) worst = std::max(worst, error_ratio(e.d, e.d_max));
  return worst;
}

bool OverlapScores::accepted() const {
  return std::all_of(overlaps.begin(), overlaps.end(), [](const OverlapError& e) { return e.d < e.d_max; });
}

std::vector<TexelPair> overlap_pairs(const TileGeometry& g, const DiamondSet& diamonds, Quadrant q,
                                     int horizontal_colour, int vertical_colour) {
  TileColours c;
  (horizontal_edge(q) == Edge::north ? c.north : c.south) = horizontal_colour;
  (vertical_edge(q) == Edge::east ? c.east : c.west) = vertical_colour;
  std::vector<TexelPair> pairs;
  pairs.reserve(g.band().size());
  for (const LocalTexel& l : g.band()) {
    const Texel p = g.tile_texel(q, l);
    pairs.push_back({g.source_texel(diamonds, c, p, Side::horizontal), g.source_texel(diamonds, c, p, Side::vertical)});
  }
  return pairs;
}

CpuOverlapScorer::CpuOverlapScorer(const FeatureImage& features, const TileGeometry& geometry, unsigned threads)
    : features_(features), geometry_(geometry), threads_(threads == 0 ? std::thread::hardware_concurrency() : threads) {
  threads_ = std::max(1u, threads_);
  VKBTF_CHECK(features.width == geometry.exemplar_width() && features.height == geometry.exemplar_height(),
              "overlap scorer: feature image " << features.width << "x" << features.height << " is not the "
                                               << geometry.exemplar_width() << "x" << geometry.exemplar_height()
                                               << " exemplar of the tile geometry");
}

void CpuOverlapScorer::score(const std::vector<CandidateSet>& candidates, std::vector<OverlapScores>& scores) {
  scores.assign(candidates.size(), {});
  auto score_range = [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i)
      for (Quadrant q : kQuadrants)
        for (int hc = 0; hc < 2; ++hc)
          for (int vc = 0; vc < 2; ++vc)
            scores[i].overlaps[overlap_index(q, hc, vc)] =
                overlap_error(features_, overlap_pairs(geometry_, candidates[i], q, hc, vc), 0.0);
  };
  const std::size_t workers = std::min<std::size_t>(threads_, candidates.size());
  if (workers <= 1) {
    score_range(0, candidates.size());
    return;
  }
  // Each set is scored by exactly one thread with the same arithmetic: results are identical.
  std::vector<std::thread> pool;
  const std::size_t per = (candidates.size() + workers - 1) / workers;
  for (std::size_t w = 0; w < workers; ++w) {
    const std::size_t first = w * per, last = std::min(candidates.size(), first + per);
    if (first < last) pool.emplace_back(score_range, first, last);
  }
  for (std::thread& t : pool) t.join();
}

CandidateSet draw_candidate(const TileGeometry& g, std::uint64_t seed, int index) {
  SplitMix64 rng(hash_ints(seed, index, 0x6469616d6f6e64));  // "diamond"
  CandidateSet c;
  auto draw = [&] {
    return Texel{rng.uniform(g.centre_min(), g.centre_max_x()), rng.uniform(g.centre_min(), g.centre_max_y())};
  };
  c.horizontal[0] = draw();
  c.horizontal[1] = draw();
  c.vertical[0] = draw();
  c.vertical[1] = draw();
  return c;
}

double relative_error(const OverlapScores& s) {
  double worst = 0;
  for (const OverlapError& e : s.overlaps)
    worst = std::max(worst, e.reference_rms > 0 ? e.d / e.reference_rms : std::numeric_limits<double>::infinity());
  return worst;
}

double auto_epsilon(std::vector<double> r) {
  VKBTF_CHECK(!r.empty(), "automatic epsilon: no scored sets");
  // Sets of infinite r (a zero reference somewhere) are never accepted; they still count as
  // scored sets, so they sort last and can only push the quantile up.
  const auto n = static_cast<double>(r.size());
  const std::size_t rank = static_cast<std::size_t>(std::max(1.0, std::ceil(kAutoEpsilonQuantile * n))) - 1;
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(rank), r.end());
  double q = r[rank];
  if (!std::isfinite(q)) {
    // Fewer than a quarter of the sets are finite: take the largest finite r, if any.
    double finite = -1;
    for (double x : r)
      if (std::isfinite(x)) finite = std::max(finite, x);
    if (finite < 0) return 1.0;
    q = finite;
  }
  return std::max(q * (1 + kAutoEpsilonNudge), kAutoEpsilonFloor);
}

SearchResult search_diamonds(const TileGeometry& g, OverlapScorer& scorer, const SearchSettings& settings,
                             const EdgeStripFilter* filter) {
  if (settings.epsilon)
    VKBTF_CHECK(*settings.epsilon > 0 && std::isfinite(*settings.epsilon),
                "epsilon " << *settings.epsilon << " must be a finite number greater than 0");
  VKBTF_CHECK(settings.tries >= 1, "tries " << settings.tries << " must be at least 1");
  const int batch = static_cast<int>(std::max<std::size_t>(1, scorer.preferred_batch()));
  // The stream indices scored: 0 … tries − 1, or the first `tries` the filter admits.
  std::vector<int> stream;
  int drawn = settings.tries;
  if (filter) {
    const long long limit = std::min<long long>(64LL * settings.tries, std::numeric_limits<int>::max());
    long long k = 0;
    for (; k < limit && static_cast<int>(stream.size()) < settings.tries; ++k)
      if (filter->admits(draw_candidate(g, settings.seed, static_cast<int>(k)))) stream.push_back(static_cast<int>(k));
    drawn = static_cast<int>(k);
    if (stream.empty()) drawn = settings.tries;
  }
  if (stream.empty())
    for (int k = 0; k < settings.tries; ++k) stream.push_back(k);
  SearchResult result;
  result.tries = static_cast<int>(stream.size());
  result.drawn = drawn;
  result.epsilon_auto = !settings.epsilon.has_value();
  bool have_best = false, best_accepted = false;
  double best_relative = 0;      // automatic ε: r of the kept set
  std::vector<double> relative;  // automatic ε: r of every scored set, in order
  std::vector<CandidateSet> candidates;
  std::vector<OverlapScores> scores;
  for (int first = 0; first < result.tries; first += batch) {
    const int count = std::min(batch, result.tries - first);
    candidates.resize(count);
    for (int i = 0; i < count; ++i) candidates[i] = draw_candidate(g, settings.seed, stream[first + i]);
    scorer.score(candidates, scores);
    VKBTF_CHECK(scores.size() == candidates.size(),
                "overlap scorer returned " << scores.size() << " scores for " << candidates.size() << " sets");
    for (int i = 0; i < count; ++i) {
      OverlapScores& s = scores[i];
      if (result.epsilon_auto) {
        // ε is not known yet: every set's max d/d_max is r/ε, so the smallest r wins.
        const double r = relative_error(s);
        relative.push_back(r);
        if (!have_best || r < best_relative) {
          have_best = true;
          best_relative = r;
          result.diamonds = candidates[i];
          result.scores = s;
          result.kept_index = stream[first + i];
        }
        continue;
      }
      for (OverlapError& e : s.overlaps) e.d_max = *settings.epsilon * e.reference_rms;
      const bool accepted = s.accepted();
      const double ratio = s.max_ratio();
      result.accepted_count += accepted;
      // Any accepted set beats every rejected one; otherwise the smaller max ratio wins.
      const bool better =
          !have_best || (accepted && !best_accepted) || (accepted == best_accepted && ratio < result.max_ratio);
      if (better) {
        have_best = true;
        best_accepted = accepted;
        result.diamonds = candidates[i];
        result.scores = s;
        result.max_ratio = ratio;
        result.kept_index = stream[first + i];
      }
    }
  }
  if (result.epsilon_auto) {
    result.epsilon = auto_epsilon(relative);
    for (OverlapError& e : result.scores.overlaps) e.d_max = result.epsilon * e.reference_rms;
    best_accepted = result.scores.accepted();
    result.max_ratio = result.scores.max_ratio();
    result.accepted_count =
        static_cast<int>(std::count_if(relative.begin(), relative.end(), [&](double r) { return r < result.epsilon; }));
  } else {
    result.epsilon = *settings.epsilon;
  }
  result.accepted = best_accepted;
  if (!best_accepted) {
    std::ostringstream w;
    w << "no diamond set of " << result.tries << " tries has every overlap below d_max (epsilon " << result.epsilon
      << (result.epsilon_auto ? ", automatic" : "") << "); keeping the best seen, max d/d_max = " << result.max_ratio;
    result.warning = w.str();
  }
  return result;
}

}  // namespace vkbtf::synth
