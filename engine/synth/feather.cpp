// Seam feathering weights and the blended gather.
#include "synth/feather.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"

namespace vkbtf::synth {

AtlasBlend feather_atlas(const TileGeometry& g, const DiamondSet& diamonds, const std::vector<Seam>& seams,
                         const TileMap& map, int radius) {
  VKBTF_CHECK(radius >= 0 && radius <= 16, "seam feathering radius " << radius << " is not in 0..16");
  VKBTF_CHECK(seams.size() == kOverlapCount && map.tile_size == g.tile_size(),
              "feathering: seams or atlas do not match the geometry");
  AtlasBlend blend;
  blend.radius = radius;
  blend.other = map.source;
  blend.weight.assign(map.texels(), 0.0f);
  if (radius == 0) return blend;
  const int t = g.tile_size(), h = g.half();
  // Per seam: the weight of every local texel of its quadrant (index b·h + a).
  std::vector<std::vector<float>> local(kOverlapCount, std::vector<float>(static_cast<std::size_t>(h) * h, 0.0f));
  for (int s = 0; s < kOverlapCount; ++s)
    for (const LocalTexel& l : g.band()) {
      int d = 1 << 20;
      for (const LocalTexel& p : seams[static_cast<std::size_t>(s)].path)
        d = std::min(d, std::max(std::abs(p.a - l.a), std::abs(p.b - l.b)));
      const double fall = std::max(0.0, 1.0 - static_cast<double>(d) / (radius + 1));
      const double taper = std::min(1.0, static_cast<double>(g.band_half_width(l)) / (radius + 1));
      local[static_cast<std::size_t>(s)][static_cast<std::size_t>(l.b) * h + l.a] =
          static_cast<float>(0.5 * fall * taper);
    }
  for (int index = 0; index < kTileCount; ++index) {
    const TileColours tile = tile_colours(index);
    const Texel cell = atlas_cell(tile);
    for (int y = 0; y < t; ++y)
      for (int x = 0; x < t; ++x) {
        const Texel p{x, y};
        const Quadrant q = g.quadrant_of(p);
        const int s = overlap_index(q, tile.colour(horizontal_edge(q)), tile.colour(vertical_edge(q)));
        const LocalTexel l = g.local_of(p);
        const float w = local[static_cast<std::size_t>(s)][static_cast<std::size_t>(l.b) * h + l.a];
        if (w == 0.0f) continue;
        const Side own = seams[static_cast<std::size_t>(s)].side(l, h);
        const Side other = own == Side::horizontal ? Side::vertical : Side::horizontal;
        const std::size_t i = static_cast<std::size_t>(cell.y * t + y) * map.width + cell.x * t + x;
        if (!map.interior.empty() && map.interior[i]) continue;  // the tile's own patch: no diamond to blend
        blend.other[i] = g.source_texel(diamonds, tile, p, other);
        blend.weight[i] = w;
      }
  }
  return blend;
}

std::vector<float> gather_blended(const TileMap& map, const AtlasBlend& blend, std::span<const float> layer,
                                  int channels) {
  VKBTF_CHECK(blend.other.size() == map.texels() && blend.weight.size() == map.texels(),
              "blended gather: blend does not match the atlas");
  std::vector<float> out = gather(map.source, layer, channels);
  for (std::size_t i = 0; i < map.texels(); ++i) {
    const float w = blend.weight[i];
    if (w == 0.0f) continue;
    for (int c = 0; c < channels; ++c) {
      float& o = out[i * channels + c];
      o = (1.0f - w) * o + w * layer[static_cast<std::size_t>(blend.other[i]) * channels + c];
    }
  }
  return out;
}

}  // namespace vkbtf::synth
