// Quality figures of a tile set on decompressed images of a hashed tiling.
#include "synth/synthesis_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>

#include "compress/compressed_file.hpp"
#include "core/error.hpp"
#include "synth/quality.hpp"
#include "synth/tiling.hpp"
#include "synth/tiling_output.hpp"
#include "synth/tileset_file.hpp"

namespace vkbtf::synth {
namespace {

std::vector<std::size_t> spread(std::size_t n) {
  std::vector<std::size_t> out;
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(std::lround(static_cast<double>(i) * static_cast<double>(n - 1) / 3.0));
    if (out.empty() || out.back() != k) out.push_back(k);
  }
  return out;
}

struct Accumulator {
  double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  std::size_t n = 0;
  void add(double x) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    ++n;
  }
  std::string why_not;  // why a value could not be measured (the first reason)
  [[nodiscard]] Statistic get() const {
    return n ? Statistic{sum / static_cast<double>(n), lo, hi, true} : Statistic{0, 0, 0, false};
  }
  // The ratio at one pair (NaN where it is undefined).
  double add_ratio(const ImageView& image, std::span<const unsigned char> mask) {
    std::string why;
    if (const std::optional<double> r = boundary_gradient_ratio_if_defined(image, mask, why)) {
      add(*r);
      return *r;
    }
    if (why_not.empty()) why_not = why;
    return std::numeric_limits<double>::quiet_NaN();
  }
};

std::vector<double> luminance(const Image& im) {
  std::vector<double> y(im.texels());
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = 0.2126 * im.rgb[3 * i] + 0.7152 * im.rgb[3 * i + 1] + 0.0722 * im.rgb[3 * i + 2];
  return y;
}

std::vector<double> histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  std::vector<double> h(static_cast<std::size_t>(bins), 0.0);
  const double scale = hi > lo ? bins / (hi - lo) : 0.0;
  for (double v : values) {
    const int b = std::clamp(static_cast<int>((v - lo) * scale), 0, bins - 1);
    h[static_cast<std::size_t>(b)] += 1.0 / static_cast<double>(values.size());
  }
  return h;
}

}  // namespace

std::vector<DirectionPair> quality_pairs(std::size_t views, std::size_t lights) {
  VKBTF_CHECK(views > 0 && lights > 0, "quality pairs of " << views << " views and " << lights << " lights");
  std::vector<DirectionPair> pairs;
  for (std::size_t v : spread(views))
    for (std::size_t l : spread(lights)) pairs.push_back({v, l});
  return pairs;
}

int quality_tiling_size(int tile_size) { return std::min(512, 16 * tile_size); }

QualityReport measure_quality(const TileSet& tiles, const TileMap& map, const CompressedBtf& exemplar,
                              std::uint64_t seed) {
  QualityReport r;
  const int t = tiles.tile_size();
  const int size = quality_tiling_size(t);
  r.tiling_size = size;
  r.seed = seed;
  VKBTF_CHECK(
      map.tile_size == t && exemplar.info().views.size() == tiles.view_count() &&
          exemplar.info().lights.size() == tiles.light_count(),
      tiles.path().string() << ": quality: the tile set does not match its exemplar " << exemplar.path().string());
  const std::vector<std::uint32_t> tiling_map = tiling_atlas_map(t, size, size, seed);
  const std::vector<unsigned char> seam_mask = tiling_seam_mask(map, tiling_map, size, size, r.mask_radius);
  const std::vector<unsigned char> edge_mask = tile_edge_mask(size, size, t, r.mask_radius);
  {
    const std::vector<std::uint32_t> source = compose(tiling_map, map.source);
    std::size_t same = 0, pairs_at_lag = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const std::uint32_t here = source[static_cast<std::size_t>(y) * size + x];
        if (x + t < size) {
          same += here == source[static_cast<std::size_t>(y) * size + x + t];
          ++pairs_at_lag;
        }
        if (y + t < size) {
          same += here == source[static_cast<std::size_t>(y + t) * size + x];
          ++pairs_at_lag;
        }
      }
    r.same_source_fraction = pairs_at_lag ? static_cast<double>(same) / static_cast<double>(pairs_at_lag) : 0.0;
  }
  Accumulator seam, edge, corr, hist;
  const std::vector<DirectionPair> pairs = quality_pairs(tiles.view_count(), tiles.light_count());
  r.pairs = pairs.size();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const DirectionPair& p = pairs[i];
    const Image tiling = evaluate_tiling(tiles, size, size, seed, p.view, p.light);
    const Image source = exemplar.reconstruct(p.view, p.light);
    const ImageView tv{size, size, 3, tiling.rgb};
    const ImageView sv{source.width, source.height, 3, source.rgb};
    PairFigures figures{p.view,
                        p.light,
                        seam.add_ratio(tv, seam_mask),
                        edge.add_ratio(tv, edge_mask),
                        autocorrelation_at_lag(tv, t),
                        histogram_distance(tv, sv)};
    corr.add(figures.autocorrelation);
    hist.add(figures.histogram_distance);
    r.per_pair.push_back(figures);
    if (i == 0) {
      const std::vector<double> ys = luminance(source), yt = luminance(tiling);
      const auto [slo, shi] = std::minmax_element(ys.begin(), ys.end());
      const auto [tlo, thi] = std::minmax_element(yt.begin(), yt.end());
      r.histogram_lo = std::min(*slo, *tlo);
      r.histogram_hi = std::max(*shi, *thi);
      r.exemplar_histogram = histogram(ys, r.histogram_lo, r.histogram_hi, 64);
      r.tiling_histogram = histogram(yt, r.histogram_lo, r.histogram_hi, 64);
    }
  }
  r.seam_gradient_ratio = seam.get();
  r.edge_gradient_ratio = edge.get();
  auto note = [&](const char* figure, const char* mask, const Accumulator& a) {
    if (a.why_not.empty()) return;
    const std::size_t measured = a.n;
    r.notes.push_back(
        std::string(figure) +
        (measured ? " measured at " + std::to_string(measured) + " of " + std::to_string(pairs.size()) + " pairs"
                  : std::string(" not measurable")) +
        ": on the " + std::to_string(size) + "^2 tiling of tile size " + std::to_string(t) + ", " + mask + " (" +
        std::to_string(r.mask_radius) + " texels either side): " + a.why_not);
  };
  note("seam boundary-gradient ratio", "the seam mask", seam);
  note("tile-edge boundary-gradient ratio", "the tile-edge mask", edge);
  r.autocorrelation = corr.get();
  r.histogram_distance = hist.get();
  return r;
}

}  // namespace vkbtf::synth
