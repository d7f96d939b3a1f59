// The whole CPU synthesis of a Wang-tile set from a feature image (docs/design.md §5): geometry
// validation, the diamond-set search, the 16 seams and the Wei atlas map.
#pragma once
#include <cstdint>
#include <vector>

#include "synth/atlas.hpp"
#include "synth/features.hpp"
#include "synth/search.hpp"
#include "synth/seams.hpp"
#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

class EdgeStripFilter;

struct TileSetSettings {
  int tile_size = 64;                                        // T, a power of two
  int overlap = 8;                                           // < T/4
  SearchSettings search;                                     // ε, tries, seed
  double seam_gradient_weight = kDefaultSeamGradientWeight;  // the seams' gradient term (seams.hpp)
  // Optional, both built on a TileGeometry of these sizes over the same features and outliving the
  // call: the search's edge-strip filter (search_diamonds), and the scorer (null: the CPU scorer).
  const EdgeStripFilter* edge_strips = nullptr;
  OverlapScorer* scorer = nullptr;
};

struct TileSynthesis {
  TileGeometry geometry;
  SearchResult search;
  std::vector<Seam> seams;  // indexed by overlap_index
  TileMap atlas;
  struct Seconds {
    double search = 0, seams = 0, atlas = 0;  // wall time of search_diamonds, compute_seams, assemble_atlas
  } seconds;
};

// Validates the settings (vkbtf::Error naming the sizes), searches the diamonds with the settings'
// scorer and filter, computes the seams and assembles the atlas. Deterministic.
[[nodiscard]] TileSynthesis build_tile_set(const FeatureImage& features, const TileSetSettings& settings);

}  // namespace vkbtf::synth
