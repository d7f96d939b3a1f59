// Wang-tile geometry (docs/design.md §5): quadrant coordinates, overlap bands, the diamond mapping.
#include "synth/tile_geometry.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"

namespace vkbtf::synth {

int TileColours::colour(Edge e) const {
  switch (e) {
    case Edge::north: return north;
    case Edge::east: return east;
    case Edge::south: return south;
    case Edge::west: return west;
  }
  VKBTF_FATAL("bad edge " << static_cast<int>(e));
}

int tile_index(TileColours c) { return 8 * c.north + 4 * c.east + 2 * c.south + c.west; }

TileColours tile_colours(int index) {
  if (index < 0 || index >= kTileCount) VKBTF_FATAL("tile index " << index << " outside 0..15");
  return {(index >> 3) & 1, (index >> 2) & 1, (index >> 1) & 1, index & 1};
}

Edge horizontal_edge(Quadrant q) {
  return q == Quadrant::north_east || q == Quadrant::north_west ? Edge::north : Edge::south;
}

Edge vertical_edge(Quadrant q) {
  return q == Quadrant::north_east || q == Quadrant::south_east ? Edge::east : Edge::west;
}

const char* quadrant_name(Quadrant q) {
  switch (q) {
    case Quadrant::north_east: return "north-east";
    case Quadrant::south_east: return "south-east";
    case Quadrant::south_west: return "south-west";
    case Quadrant::north_west: return "north-west";
  }
  return "?";
}

TileGeometry::TileGeometry(int tile_size, int overlap, int exemplar_width, int exemplar_height)
    : tile_size_(tile_size), overlap_(overlap), exemplar_width_(exemplar_width), exemplar_height_(exemplar_height) {
  VKBTF_CHECK(tile_size >= 4 && (tile_size & (tile_size - 1)) == 0,
              "tile size " << tile_size << " is not a power of two of at least 4");
  VKBTF_CHECK(exemplar_width >= tile_size && exemplar_height >= tile_size,
              "exemplar of " << exemplar_width << "x" << exemplar_height << " cannot hold the diamonds of " << tile_size
                             << "x" << tile_size << " tiles (it needs at least " << tile_size << "x" << tile_size
                             << ")");
  VKBTF_CHECK(overlap >= 0 && overlap < tile_size / 4,
              "overlap " << overlap << " must be at least 0 and less than T/4 = " << tile_size / 4 << " for tile size "
                         << tile_size);
  for (int b = 0; b < half(); ++b)
    for (int a = 0; a < half(); ++a)
      if (in_band({a, b})) band_.push_back({a, b});
}

Texel TileGeometry::tile_texel(Quadrant q, LocalTexel l) const {
  const int h = half();
  switch (q) {
    case Quadrant::north_east: return {h + l.a, h - 1 - l.b};
    case Quadrant::south_east: return {h + l.a, h + l.b};
    case Quadrant::south_west: return {h - 1 - l.a, h + l.b};
    case Quadrant::north_west: return {h - 1 - l.a, h - 1 - l.b};
  }
  VKBTF_FATAL("bad quadrant");
}

Quadrant TileGeometry::quadrant_of(Texel p) const {
  const bool east = p.x >= half();
  const bool south = p.y >= half();
  if (east) return south ? Quadrant::south_east : Quadrant::north_east;
  return south ? Quadrant::south_west : Quadrant::north_west;
}

LocalTexel TileGeometry::local_of(Texel p) const {
  const int h = half();
  const int a = p.x >= h ? p.x - h : h - 1 - p.x;
  const int b = p.y >= h ? p.y - h : h - 1 - p.y;
  return {a, b};
}

int TileGeometry::band_half_width(LocalTexel l) const { return std::min(overlap_, half() - 1 - std::max(l.a, l.b)); }

bool TileGeometry::in_band(LocalTexel l) const { return std::abs(l.a - l.b) <= band_half_width(l); }

Texel TileGeometry::diamond_offset(Edge e, Texel p) const {
  const int h = half();
  switch (e) {
    case Edge::north: return {p.x - h, p.y};
    case Edge::south: return {p.x - h, p.y - tile_size_};
    case Edge::west: return {p.x, p.y - h};
    case Edge::east: return {p.x - tile_size_, p.y - h};
  }
  VKBTF_FATAL("bad edge");
}

std::uint32_t TileGeometry::source_texel(const DiamondSet& diamonds, TileColours c, Texel p, Side side) const {
  const Quadrant q = quadrant_of(p);
  const Edge e = side == Side::horizontal ? horizontal_edge(q) : vertical_edge(q);
  const int colour = c.colour(e);
  const Texel centre = side == Side::horizontal ? diamonds.horizontal[colour] : diamonds.vertical[colour];
  const Texel off = diamond_offset(e, p);
  const int x = centre.x + off.x;
  const int y = centre.y + off.y;
  if (x < 0 || y < 0 || x >= exemplar_width_ || y >= exemplar_height_)
    VKBTF_FATAL("diamond texel (" << x << ", " << y << ") outside the " << exemplar_width_ << "x" << exemplar_height_
                                  << " exemplar");
  return static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(exemplar_width_) + static_cast<std::uint32_t>(x);
}

bool TileGeometry::centre_valid(Texel c) const {
  return c.x >= centre_min() && c.x <= centre_max_x() && c.y >= centre_min() && c.y <= centre_max_y();
}

}  // namespace vkbtf::synth
