// Diamond-set search (docs/design.md §5): candidate sets of the four diamond centres drawn at random
// from a seed, scored by the 16 overlaps' d / d_max (many sets per scorer call, so a GPU scorer
// can take a whole batch per dispatch), the best accepted set kept.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "synth/features.hpp"
#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

using CandidateSet = DiamondSet;

// The 16 overlap errors of one candidate set, indexed by overlap_index(q, h, v).
struct OverlapScores {
  std::array<OverlapError, kOverlapCount> overlaps{};
  // max over overlaps of error_ratio(d, d_max).
  [[nodiscard]] double max_ratio() const;
  [[nodiscard]] bool accepted() const;  // every overlap has d < d_max
};

// The texel pairs of one overlap of a candidate set: for every band texel (geometry.band(), in
// order) of quadrant q, (a = the horizontal diamond's texel, b = the vertical diamond's texel).
[[nodiscard]] std::vector<TexelPair> overlap_pairs(const TileGeometry& geometry, const DiamondSet& diamonds, Quadrant q,
                                                   int horizontal_colour, int vertical_colour);

// Scores candidate sets. score() resizes `scores` to candidates.size() and fills d and
// reference_rms of every overlap (d_max is left to the caller, who knows ε). Implementations:
// CpuOverlapScorer here; a GPU scorer evaluates a whole batch per dispatch.
class OverlapScorer {
 public:
  virtual ~OverlapScorer() = default;
  virtual void score(const std::vector<CandidateSet>& candidates, std::vector<OverlapScores>& scores) = 0;
  // How many sets the scorer likes per call.
  [[nodiscard]] virtual std::size_t preferred_batch() const { return 64; }
};

// The CPU reference: overlap_error() over overlap_pairs(), the sets of a batch split over
// `threads` threads (0: std::thread::hardware_concurrency()); the result does not depend on the
// thread count. Keeps references to its arguments.
class CpuOverlapScorer final : public OverlapScorer {
 public:
  CpuOverlapScorer(const FeatureImage& features, const TileGeometry& geometry, unsigned threads = 0);
  void score(const std::vector<CandidateSet>& candidates, std::vector<OverlapScores>& scores) override;

 private:
  const FeatureImage& features_;
  const TileGeometry& geometry_;
  unsigned threads_;
};

// The automatic ε (docs/synthesis.md, "Choosing ε"): with r = max over a set's 16 overlaps of
// d / reference_rms (+inf where reference_rms = 0), ε_auto is the kAutoEpsilonQuantile quantile
// of r over the scored sets (nearest rank: the ⌈q·n⌉-th smallest of n), raised by the relative
// kAutoEpsilonNudge so that the quantile set itself has every d < d_max. About a quarter of the
// candidates are accepted, and always the kept one.
inline constexpr double kAutoEpsilonQuantile = 0.25;
inline constexpr double kAutoEpsilonNudge = 1e-9;
inline constexpr double kAutoEpsilonFloor = 1e-12;  // ε_auto is at least this (a constant exemplar has r = 0)

// The relative error r of one scored set (see above): a set is accepted at ε exactly when r < ε,
// up to rounding of d / reference_rms against d < ε·reference_rms.
[[nodiscard]] double relative_error(const OverlapScores& scores);

// ε_auto of the relative errors of the scored sets (see above), at least kAutoEpsilonFloor; when
// the quantile is +inf, the largest finite r (nudged), and 1 when no set has a finite r. Throws vkbtf::Error
// for an empty list.
[[nodiscard]] double auto_epsilon(std::vector<double> relative_errors);

struct SearchSettings {
  std::optional<double> epsilon;  // ε of eq. (4), > 0; none: ε_auto
  int tries = 256;                // candidate sets, ≥ 1
  std::uint64_t seed = 1;
};

// Candidate set `index` of the stream drawn from `seed`: each centre uniform over the valid
// centres (TileGeometry::centre_valid). Depends only on (geometry sizes, seed, index).
[[nodiscard]] CandidateSet draw_candidate(const TileGeometry& geometry, std::uint64_t seed, int index);

struct SearchResult {
  DiamondSet diamonds;
  double epsilon = 0;         // the ε used (given, or ε_auto)
  bool epsilon_auto = false;  // ε was derived by the automatic rule
  OverlapScores scores;       // of the kept set, d_max filled in
  double max_ratio = 0;       // of the kept set
  bool accepted = false;      // the kept set has every d < d_max
  int accepted_count = 0;     // how many of the tries were accepted
  int kept_index = 0;         // index of the kept set in the candidate stream
  int tries = 0;              // sets scored
  int drawn = 0;              // sets drawn from the stream (more than tries when a filter skipped some)
  std::string warning;        // non-empty when no set was accepted
};

class EdgeStripFilter;

// Draws settings.tries sets, scores them in batches of scorer.preferred_batch(), keeps the
// accepted set with the smallest max d/d_max (the earliest on ties), or, if none is accepted,
// the best seen with a warning giving its ratio. With settings.epsilon empty, ε is ε_auto of the
// scored sets, decided after all of them are scored (the kept set is then the one of smallest r,
// accepted by construction). With a filter, the stream's sets it does not
// admit are skipped (not scored) until settings.tries are admitted or 64·tries are drawn; if it
// admits none, the unfiltered stream is scored. Throws vkbtf::Error for a given ε ≤ 0 or tries < 1.
[[nodiscard]] SearchResult search_diamonds(const TileGeometry& geometry, OverlapScorer& scorer,
                                           const SearchSettings& settings, const EdgeStripFilter* filter = nullptr);

}  // namespace vkbtf::synth
