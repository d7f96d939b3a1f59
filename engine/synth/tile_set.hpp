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

struct TileSetSettings {
  int tile_size = 64;     // T, a power of two
  int overlap = 8;        // < T/4
  SearchSettings search;  // ε, tries, seed
};

struct TileSynthesis {
  TileGeometry geometry;
  SearchResult search;
  std::vector<Seam> seams;  // indexed by overlap_index
  TileMap atlas;
};

// Validates the settings (vkbtf::Error naming the sizes), searches the diamonds with `scorer`
// (the CPU scorer when null), computes the seams and assembles the atlas. Deterministic.
[[nodiscard]] TileSynthesis build_tile_set(const FeatureImage& features, const TileSetSettings& settings,
                                           OverlapScorer* scorer = nullptr);

}  // namespace vkbtf::synth
