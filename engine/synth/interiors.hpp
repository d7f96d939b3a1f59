// Tile interiors (docs/synthesis.md, "Tile interiors"): every one of the 16 tiles gets its own
// patch of the exemplar over its centre, cut into the four-diamond tile along a minimum-cost closed
// seam that stays clear of the tile's edge rows and columns. The diamonds alone make two tiles at
// lag T share each triangle with probability ½ (two colours per edge); an interior of its own per
// tile is shared only by equal tiles (1/16), which lowers the repetition at lag T.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "synth/atlas.hpp"
#include "synth/features.hpp"
#include "synth/seams.hpp"
#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

// The ring in which the interior seam of a quadrant runs, in local (a, b): the texels with
// |max(a, b) − radius| ≤ half_width. radius = T/2 − 2 − half_width and half_width =
// min(overlap, max(1, T/16), (T/2 − 3)/2), so the ring never reaches the tile's edge rows and
// columns (max(a, b) ≤ T/2 − 2) and never the tile centre (max(a, b) ≥ 1). T = 4 leaves no room.
// The ring is kept narrower than the diagonal bands: a wide band lets a minimum-cost seam hide in
// the smooth parts of the content, which pulls the seam gradient ratio below 1.
struct InteriorRing {
  int radius = 0;
  int half_width = 0;
  [[nodiscard]] bool contains(LocalTexel l) const;
};
[[nodiscard]] bool interiors_fit(const TileGeometry& geometry);
[[nodiscard]] InteriorRing interior_ring(const TileGeometry& geometry);  // throws when !interiors_fit

struct InteriorSettings {
  int tries = 32;  // candidate centres per tile
  std::uint64_t seed = 1;
  double gradient_weight = kDefaultSeamGradientWeight;  // the ring seam's gradient term (seams.hpp)
};

// The interior of one tile: its patch centre (a lattice point of the exemplar: tile texel (x, y)
// copies exemplar texel centre + (x − T/2, y − T/2)), the RMS feature difference between patch and
// frame over the ring (the choice criterion), and per quadrant the seam path from local (0, r) to
// (r, 0) with its cost Σ |F_patch − F_frame|².
struct TileInterior {
  Texel centre;
  double ring_rms = 0;
  std::array<std::vector<LocalTexel>, 4> paths;
  double cost = 0;  // over the four paths
  int texels = 0;   // tile texels that copy the patch
};

// Adds an interior to every tile of `map` in place: for tile index i (tile_colours(i)) up to
// settings.tries candidate centres from a stream keyed by (seed, i) — skipping those within
// max(2, T/8) texels (Chebyshev) of a centre that would repeat a diamond triangle (a diamond
// centre ± T/2 along its edge's normal) or an interior already chosen — the one with the smallest
// ring RMS against the current frame kept; then per quadrant Dijkstra in the ring, and the texels 4-connected to the
// tile centre without crossing the path copy the patch (source), lose their seam mark and get
// map.interior = 1; path texels keep the frame and are marked as seams. Deterministic.
[[nodiscard]] std::array<TileInterior, kTileCount> add_tile_interiors(const TileGeometry& geometry,
                                                                      const DiamondSet& diamonds,
                                                                      const FeatureImage& features, TileMap& map,
                                                                      const InteriorSettings& settings);

}  // namespace vkbtf::synth
