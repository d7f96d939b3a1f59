// Quality measures of a synthesized texture (the synthesis reports and gates): the boundary-gradient
// ratio near seams and near tile edges, the autocorrelation at lag T, and the histogram distance
// to the exemplar. All work on any multi-channel float image.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "synth/atlas.hpp"

namespace vkbtf::synth {

// A row-major image of `channels` floats per texel, row 0 at the top.
struct ImageView {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::span<const float> values;
};

// Gradient magnitude at (x, y) by forward differences over all channels:
// sqrt(Σ_c (I(x+1,y) − I(x,y))² + (I(x,y+1) − I(x,y))²); defined where x+1 < width and y+1 < height.
[[nodiscard]] double gradient_magnitude(const ImageView& image, int x, int y);

// Mean gradient magnitude over the texels where `mask` is non-zero divided by the mean over the
// others (only texels with a defined gradient count). 1 means the masked boundaries are as
// smooth as the rest. Throws vkbtf::Error when either set is empty or the mask size is wrong.
[[nodiscard]] double boundary_gradient_ratio(const ImageView& image, std::span<const unsigned char> mask);
// The same ratio, or nothing where it is undefined (the mask covers every texel with a gradient or
// none, or the unmasked texels have no gradient); `why` then says which. Throws only on a wrong mask size.
[[nodiscard]] std::optional<double> boundary_gradient_ratio_if_defined(const ImageView& image,
                                                                       std::span<const unsigned char> mask,
                                                                       std::string& why);

// Texels within Chebyshev distance `radius` of a non-zero texel of `mask` (width × height).
[[nodiscard]] std::vector<unsigned char> dilate(std::span<const unsigned char> mask, int width, int height, int radius);

// Texels within `radius` texels of an interior tile edge of a width × height tiling with tiles of
// `tile_size`: columns k·T − radius … k·T + radius − 1 for 0 < k·T < width, and rows likewise.
[[nodiscard]] std::vector<unsigned char> tile_edge_mask(int width, int height, int tile_size, int radius);

// The quality figures' shared constants: the texels either side of a seam or tile edge that its
// masks cover, and how far from 1 a boundary-gradient ratio may be before the report flags it.
constexpr int kQualityMaskRadius = 2;
constexpr double kGradientRatioTolerance = 0.1;

// One interior tile edge of an image tiled with tiles of side T: a vertical edge is the boundary
// x = `x` between tile columns, over rows y … y + T − 1; a horizontal one the boundary y = `y`
// over columns x … x + T − 1. Its ratio: the mean gradient within `radius` texels of that edge
// (the columns x − radius … x + radius − 1, resp. rows) over the mean of the texels farther than
// `radius` from every tile edge (the complement of tile_edge_mask).
struct TileEdgeFigure {
  int x = 0, y = 0;
  bool vertical = true;
  double gradient_ratio = 0;
};
// Every interior tile edge of `image` (the boundaries at multiples of tile_size inside it, not
// its borders), worst first (largest |ratio − 1|, ties in scan order). Throws vkbtf::Error when
// the image holds no interior edge or no texel away from the edges, or has no gradient there.
[[nodiscard]] std::vector<TileEdgeFigure> tile_edge_figures(const ImageView& image, int tile_size, int radius);
// The edges to point out, from a worst-first list as tile_edge_figures returns: the worst one,
// then the next ones whose ratio is off 1 by more than `tolerance`, at most `max_count` in all.
[[nodiscard]] std::vector<TileEdgeFigure> worst_tile_edges(std::span<const TileEdgeFigure> figures, double tolerance,
                                                           std::size_t max_count);

// Texels of a tiling (given by its atlas map, tiling_atlas_map) within `radius` of a seam path.
[[nodiscard]] std::vector<unsigned char> tiling_seam_mask(const TileMap& atlas,
                                                          std::span<const std::uint32_t> tiling_map, int width,
                                                          int height, int radius);

// Pearson correlation of I(p) and I(p + (dx, dy)) over every p where both lie in the image,
// per channel, averaged over the channels that vary (1 when none varies). A texture repeating
// with period (dx, dy) gives exactly 1.
[[nodiscard]] double autocorrelation(const ImageView& image, int dx, int dy);
// The mean of the autocorrelations at lags (T, 0) and (0, T).
[[nodiscard]] double autocorrelation_at_lag(const ImageView& image, int lag);

// Total-variation distance of the value histograms, ½ Σ |p_i − q_i| over `bins` bins spanning the
// common range of both images, per channel, averaged over channels: 0 for identical value
// distributions (any permutation of texels), 1 for disjoint ones.
[[nodiscard]] double histogram_distance(const ImageView& a, const ImageView& b, int bins = 64);

}  // namespace vkbtf::synth
