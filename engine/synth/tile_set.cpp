// build_tile_set: search, seams, atlas, in that order.
#include "synth/tile_set.hpp"

#include <memory>

#include "core/error.hpp"

namespace vkbtf::synth {

TileSynthesis build_tile_set(const FeatureImage& features, const TileSetSettings& settings, OverlapScorer* scorer) {
  VKBTF_CHECK(
      features.dims > 0 && features.values.size() == features.texels() * static_cast<std::size_t>(features.dims),
      "feature image of " << features.width << "x" << features.height << "x" << features.dims << " holds "
                          << features.values.size() << " values");
  TileGeometry geometry(settings.tile_size, settings.overlap, features.width, features.height);
  std::unique_ptr<CpuOverlapScorer> cpu;
  if (!scorer) {
    cpu = std::make_unique<CpuOverlapScorer>(features, geometry);
    scorer = cpu.get();
  }
  SearchResult search = search_diamonds(geometry, *scorer, settings.search);
  std::vector<Seam> seams = compute_seams(geometry, features, search.diamonds);
  TileMap atlas = assemble_atlas(geometry, search.diamonds, seams);
  return TileSynthesis{std::move(geometry), std::move(search), std::move(seams), std::move(atlas)};
}

}  // namespace vkbtf::synth
