// Quality gates of the synthesis stage on the stochastic materials (leather, pebbles): 128²
// exemplars, test13 × test13, C = 5, 32² tiles, overlap 4, hard seams, tile interiors and the
// edge-strip filter on (the defaults), at three seeds each; measured on a 512² hashed tiling decompressed at 16 view/light pairs. Seam and
// tile-edge boundary-gradient ratios within 0.15 of 1, the autocorrelation at lag T below 0.5 (a
// repeated tile gives 1), and the histogram distance to the exemplar small (docs/synthesis.md,
// "Quality measures").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "synth_files.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

SynthesisReport synthesis_of(const std::string& material, std::uint64_t seed) {
  const auto input = test::compressed_material(material, 128);
  test::ScratchDir dir("synth-quality");
  SynthesizeOptions o = test::small_synthesis(32);
  o.quality = true;
  o.seed = seed;
  return synthesize_tile_set(input, dir / "tiles.exr", o);
}

}  // namespace

TEST_CASE("synth quality: leather and pebbles pass the gradient, autocorrelation and histogram gates", "[synth]") {
  for (const std::string material : {"leather", "pebbles"})
    for (const std::uint64_t seed : {3u, 4u, 5u}) {
      const SynthesisReport r = synthesis_of(material, seed);
      const QualityReport& q = r.quality;
      INFO(material << " seed " << seed << ": seam ratio " << q.seam_gradient_ratio.mean << ", edge ratio "
                    << q.edge_gradient_ratio.mean << ", autocorrelation " << q.autocorrelation.mean
                    << " (same-source fraction " << q.same_source_fraction << "), histogram distance "
                    << q.histogram_distance.mean << ", max d/d_max " << r.max_ratio << ", random-pair epsilon "
                    << r.random_pair_epsilon);
      CHECK(r.interiors.size() == 16);
      CHECK(q.pairs == 16);
      CHECK(q.tiling_size == 512);
      CHECK(std::abs(q.seam_gradient_ratio.mean - 1.0) < 0.15);
      CHECK(std::abs(q.edge_gradient_ratio.mean - 1.0) < 0.15);
      CHECK(q.histogram_distance.mean < 0.1);
      CHECK(q.autocorrelation.mean < 0.5);
      // The tile interiors: well under the ½ of the four-diamond tiles alone.
      CHECK(q.same_source_fraction < 0.4);
      // The per-pair figures are the pairs of quality_pairs, and the statistics are theirs.
      REQUIRE(q.per_pair.size() == 16);
      const std::vector<DirectionPair> pairs = quality_pairs(13, 13);
      double seam_sum = 0, edge_lo = 1e300, edge_hi = -1e300, hist_sum = 0;
      for (std::size_t i = 0; i < 16; ++i) {
        const PairFigures& p = q.per_pair[i];
        CHECK((p.view == pairs[i].view && p.light == pairs[i].light));
        seam_sum += p.seam_gradient_ratio;
        edge_lo = std::min(edge_lo, p.edge_gradient_ratio);
        edge_hi = std::max(edge_hi, p.edge_gradient_ratio);
        hist_sum += p.histogram_distance;
      }
      CHECK(seam_sum / 16 == Approx(q.seam_gradient_ratio.mean).epsilon(1e-12));
      CHECK(edge_lo == q.edge_gradient_ratio.min);
      CHECK(edge_hi == q.edge_gradient_ratio.max);
      CHECK(hist_sum / 16 == Approx(q.histogram_distance.mean).epsilon(1e-12));
    }
}
