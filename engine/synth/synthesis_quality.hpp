// Quality figures of a tile set: on images decompressed at 16 view/light pairs, the
// boundary-gradient ratios near seams and near tile edges of a hashed tiling, its autocorrelation
// at lag T, and the histogram distance of the tiling to the exemplar.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "btf/directions.hpp"
#include "synth/atlas.hpp"
#include "synth/quality.hpp"

namespace vkbtf {
class CompressedBtf;
}

namespace vkbtf::synth {

class TileSet;

struct DirectionPair {
  std::size_t view = 0, light = 0;
};

// 16 pairs spread over both lists: views at indices round(i·(V−1)/3), lights at round(j·(L−1)/3),
// i, j = 0..3 (fewer when a list has fewer than 4 directions, repeated pairs dropped).
[[nodiscard]] std::vector<DirectionPair> quality_pairs(std::size_t views, std::size_t lights);

// The tiling measured: min(512, 16·T) texels square (a 512² tiling for T ≥ 32, 16 × 16 tiles below).
[[nodiscard]] int quality_tiling_size(int tile_size);

struct Statistic {
  double mean = 0, min = 0, max = 0;
  bool measured = true;  // false: not defined on this tiling (QualityReport::notes says why)
};

// The figures at one view/light pair; a ratio that is undefined there is NaN (the notes say why).
struct PairFigures {
  std::size_t view = 0, light = 0;
  double seam_gradient_ratio = 0, edge_gradient_ratio = 0, autocorrelation = 0, histogram_distance = 0;
};

struct QualityReport {
  int tiling_size = 0;
  std::uint64_t seed = 0;
  std::size_t pairs = 0;
  int mask_radius = kQualityMaskRadius;  // texels either side of a seam or tile edge
  Statistic seam_gradient_ratio;         // mean gradient within 2 texels of a seam / elsewhere
  Statistic edge_gradient_ratio;         // the same for tile edges
  Statistic autocorrelation;             // at lag T (mean of (T,0) and (0,T))
  Statistic histogram_distance;          // tiling vs exemplar, total variation, 64 bins per channel
  // Of the texel pairs at lags (T, 0) and (0, T), the fraction that copy the same exemplar texel
  // (the hashed tiling's own repetition; the autocorrelation is about f + (1 − f)·ρ, ρ the
  // exemplar's correlation between different diamonds; f ≈ ½ with two colours per edge).
  double same_source_fraction = 0;
  std::vector<PairFigures> per_pair;  // the figures at each pair, in the order of quality_pairs
  // The figure behind histogram_distance at the first pair: 64-bin luminance histograms of the
  // exemplar and of the tiling over their common range [lo, hi].
  std::vector<double> exemplar_histogram, tiling_histogram;
  double histogram_lo = 0, histogram_hi = 0;
  // One line per figure that could not be measured and why (e.g. at T = 8 the seam mask, 2 texels
  // either side of every seam, covers the whole tiling, so there is no "elsewhere" to compare with).
  std::vector<std::string> notes;
};

// Measures the tile set read back from its file against the compressed exemplar it came from;
// `map` is the synthesis's TileMap (for the seam mask). `seed` chooses the tiling. A boundary-gradient
// ratio that is undefined on this tiling is left unmeasured with a note, not an error.
[[nodiscard]] QualityReport measure_quality(const TileSet& tiles, const TileMap& map, const CompressedBtf& exemplar,
                                            std::uint64_t seed);

}  // namespace vkbtf::synth
