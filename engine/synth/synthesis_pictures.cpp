// The atlas, seams (with the worst tile edges) and preview pictures.
#include "synth/synthesis_pictures.hpp"

#include <algorithm>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "io/image_io.hpp"

namespace vkbtf::synth {

PictureDirections picture_directions(const DirectionSet& views, const DirectionSet& lights) {
  VKBTF_CHECK(views.size() > 0 && lights.size() > 0, "pictures need at least one view and one light");
  return {views.nearest(Direction{0, 0}), lights.nearest(Direction{45, 0})};
}

Image draw_seams(const Image& atlas, const TileMap& map) {
  VKBTF_CHECK(atlas.width == map.width && atlas.height == map.height, "seam picture: atlas and map sizes differ");
  Image out = atlas;
  for (std::size_t i = 0; i < map.texels(); ++i)
    if (map.seam[i]) {
      out.rgb[3 * i] = 1.0f;
      out.rgb[3 * i + 1] = 0.0f;
      out.rgb[3 * i + 2] = 0.0f;
    }
  return out;
}

Image mark_tile_edges(const Image& picture, std::span<const TileEdgeFigure> edges, int tile_size) {
  Image out = picture;
  const auto paint = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= out.width || y >= out.height) return;
    float* p = out.at(x, y);
    p[0] = 1.0f;
    p[1] = 1.0f;
    p[2] = 0.0f;
  };
  for (const TileEdgeFigure& e : edges)
    for (int i = 0; i < tile_size; ++i) {
      if (e.vertical) {
        paint(e.x - 1, e.y + i);
        paint(e.x, e.y + i);
      } else {
        paint(e.x + i, e.y - 1);
        paint(e.x + i, e.y);
      }
    }
  return out;
}

Image preview_beside_exemplar(const Image& tiling, const Image& exemplar) {
  constexpr int kGap = 4;
  Image out(tiling.width + kGap + exemplar.width, std::max(tiling.height, exemplar.height));
  for (int y = 0; y < tiling.height; ++y) std::copy_n(tiling.at(0, y), 3 * tiling.width, out.at(0, y));
  for (int y = 0; y < exemplar.height; ++y)
    std::copy_n(exemplar.at(0, y), 3 * exemplar.width, out.at(tiling.width + kGap, y));
  return out;
}

}  // namespace vkbtf::synth
