// Feathered seams (docs/synthesis.md, "Feathering"): near each seam path an atlas texel blends its
// own diamond's exemplar texel with the other diamond's, with a weight that falls from ½ on the
// path to 0 at `radius` + 1 texels and tapers with the band towards the tile corner, so tile-edge
// texels stay exactly the diamonds'. Decompression is linear per view, so blending the mean and
// eigen-texture layers blends the decompressed images exactly.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "synth/atlas.hpp"

namespace vkbtf::synth {

struct AtlasBlend {
  int radius = 0;
  std::vector<std::uint32_t> other;  // per atlas texel: the other diamond's exemplar texel (= source where unblended)
  std::vector<float> weight;         // per atlas texel: the other texel's weight, 0 … ½
};

// Blend weights for every atlas texel of `map` (radius 0: no blending, all weights 0). Only band
// texels blend (both diamonds are defined there); the weight is
//   ½ · max(0, 1 − d / (radius + 1)) · min(1, w(a, b) / (radius + 1))
// with d the Chebyshev distance to the quadrant's seam path and w the band half-width, which is 0
// on the tile's edge rows and columns.
[[nodiscard]] AtlasBlend feather_atlas(const TileGeometry& geometry, const DiamondSet& diamonds,
                                       const std::vector<Seam>& seams, const TileMap& map, int radius);

// A layer of the exemplar (`channels` floats per texel) assembled into the atlas with blending:
// out = (1 − w)·layer[source] + w·layer[other], in float.
[[nodiscard]] std::vector<float> gather_blended(const TileMap& map, const AtlasBlend& blend,
                                                std::span<const float> layer, int channels);

}  // namespace vkbtf::synth
