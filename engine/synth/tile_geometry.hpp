// Wang-tile geometry after Cohen et al. (docs/design.md §5, docs/synthesis.md): T × T tiles, two colours
// per edge direction, 16 tiles, one diamond per edge colour cut from the exemplar, the quadrants
// and their overlap bands along the half-diagonals, and the tile-texel → diamond-texel mapping.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace vkbtf::synth {

struct Texel {
  int x = 0;
  int y = 0;
  friend bool operator==(const Texel&, const Texel&) = default;
};

enum class Edge : int { north = 0, east = 1, south = 2, west = 3 };

// Edge colours of one tile, each 0 or 1. North/south are "horizontal" edges (their colours index
// the horizontal diamonds), east/west "vertical" edges.
struct TileColours {
  int north = 0, east = 0, south = 0, west = 0;
  friend bool operator==(const TileColours&, const TileColours&) = default;
  [[nodiscard]] int colour(Edge e) const;
};

inline constexpr int kTileCount = 16;
// Tile index = 8·N + 4·E + 2·S + W.
[[nodiscard]] int tile_index(TileColours c);
[[nodiscard]] TileColours tile_colours(int index);

// The four quadrants of a tile around its centre; each holds one half-diagonal and one seam
// between its horizontal diamond (N or S) and its vertical diamond (E or W).
enum class Quadrant : int { north_east = 0, south_east = 1, south_west = 2, north_west = 3 };
inline constexpr std::array<Quadrant, 4> kQuadrants{Quadrant::north_east, Quadrant::south_east, Quadrant::south_west,
                                                    Quadrant::north_west};
[[nodiscard]] Edge horizontal_edge(Quadrant q);  // north for NE/NW, south for SE/SW
[[nodiscard]] Edge vertical_edge(Quadrant q);    // east for NE/SE, west for SW/NW
[[nodiscard]] const char* quadrant_name(Quadrant q);

// The 16 overlaps: index = 4·quadrant + 2·horizontal colour + vertical colour.
inline constexpr int kOverlapCount = 16;
[[nodiscard]] inline int overlap_index(Quadrant q, int horizontal_colour, int vertical_colour) {
  return 4 * static_cast<int>(q) + 2 * horizontal_colour + vertical_colour;
}

// A texel of a quadrant in local coordinates: a counts from the tile centre towards the quadrant's
// vertical edge, b towards its horizontal edge, both 0 … T/2 − 1. (0,0) is the quadrant texel at
// the tile centre, (T/2−1, T/2−1) the tile corner texel; the half-diagonal is a = b.
struct LocalTexel {
  int a = 0;
  int b = 0;
  friend bool operator==(const LocalTexel&, const LocalTexel&) = default;
};

// Which diamond a tile texel copies: the quadrant's horizontal or vertical one.
enum class Side : std::uint8_t { horizontal = 0, vertical = 1 };

// Centres of the four diamonds in the exemplar: horizontal[c] serves the N and S edges of colour
// c, vertical[c] the E and W edges of colour c. A centre is a lattice point (between texels).
struct DiamondSet {
  std::array<Texel, 2> horizontal{};
  std::array<Texel, 2> vertical{};
  friend bool operator==(const DiamondSet&, const DiamondSet&) = default;
};

class TileGeometry {
 public:
  // Validates (vkbtf::Error naming the sizes): T a power of two ≥ 4, the exemplar at least T × T
  // (a diamond with its overlap spans a T × T box around its centre), 0 ≤ overlap < T/4.
  TileGeometry(int tile_size, int overlap, int exemplar_width, int exemplar_height);

  [[nodiscard]] int tile_size() const { return tile_size_; }
  [[nodiscard]] int half() const { return tile_size_ / 2; }
  [[nodiscard]] int overlap() const { return overlap_; }
  [[nodiscard]] int exemplar_width() const { return exemplar_width_; }
  [[nodiscard]] int exemplar_height() const { return exemplar_height_; }

  [[nodiscard]] Texel tile_texel(Quadrant q, LocalTexel l) const;
  [[nodiscard]] Quadrant quadrant_of(Texel tile_texel) const;
  [[nodiscard]] LocalTexel local_of(Texel tile_texel) const;

  // Half-width of the band at a local texel: min(overlap, T/2 − 1 − max(a, b)); it is 0 on the
  // tile's edge rows/columns, so only the corner texel of an edge is ever in a band.
  [[nodiscard]] int band_half_width(LocalTexel l) const;
  [[nodiscard]] bool in_band(LocalTexel l) const;
  // The side a texel takes without a seam: the diamond of the nearest edge, ties (the diagonal)
  // to the horizontal diamond.
  [[nodiscard]] static Side default_side(LocalTexel l) { return l.a > l.b ? Side::vertical : Side::horizontal; }
  // The band texels of a quadrant, row by row (b, then a); the same for every quadrant.
  [[nodiscard]] const std::vector<LocalTexel>& band() const { return band_; }

  // Offset from the diamond centre of the exemplar texel that tile texel p copies from the
  // diamond of edge e: N (x − T/2, y), S (x − T/2, y − T), W (x, y − T/2), E (x − T, y − T/2).
  [[nodiscard]] Texel diamond_offset(Edge e, Texel p) const;
  // Exemplar texel index copied by tile texel p of a tile with colours c from `side`.
  [[nodiscard]] std::uint32_t source_texel(const DiamondSet& diamonds, TileColours c, Texel p, Side side) const;

  // Diamond centres must lie in [T/2, width − T/2] × [T/2, height − T/2].
  [[nodiscard]] bool centre_valid(Texel centre) const;
  [[nodiscard]] int centre_min() const { return half(); }
  [[nodiscard]] int centre_max_x() const { return exemplar_width_ - half(); }
  [[nodiscard]] int centre_max_y() const { return exemplar_height_ - half(); }

 private:
  int tile_size_;
  int overlap_;
  int exemplar_width_;
  int exemplar_height_;
  std::vector<LocalTexel> band_;
};

}  // namespace vkbtf::synth
