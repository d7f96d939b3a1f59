// build_tile_set: search, seams, atlas, in that order, each timed.
#include "synth/tile_set.hpp"

#include <chrono>
#include <memory>

#include "core/error.hpp"

namespace vkbtf::synth {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TileSynthesis build_tile_set(const FeatureImage& features, const TileSetSettings& settings) {
  VKBTF_CHECK(
      features.dims > 0 && features.values.size() == features.texels() * static_cast<std::size_t>(features.dims),
      "feature image of " << features.width << "x" << features.height << "x" << features.dims << " holds "
                          << features.values.size() << " values");
  TileGeometry geometry(settings.tile_size, settings.overlap, features.width, features.height);
  OverlapScorer* scorer = settings.scorer;
  std::unique_ptr<CpuOverlapScorer> cpu;
  if (!scorer) {
    cpu = std::make_unique<CpuOverlapScorer>(features, geometry);
    scorer = cpu.get();
  }
  TileSynthesis::Seconds seconds;
  auto start = std::chrono::steady_clock::now();
  SearchResult search = search_diamonds(geometry, *scorer, settings.search, settings.edge_strips);
  seconds.search = seconds_since(start);
  start = std::chrono::steady_clock::now();
  std::vector<Seam> seams = compute_seams(geometry, features, search.diamonds, settings.seam_gradient_weight);
  seconds.seams = seconds_since(start);
  start = std::chrono::steady_clock::now();
  TileMap atlas = assemble_atlas(geometry, search.diamonds, seams);
  seconds.atlas = seconds_since(start);
  return TileSynthesis{std::move(geometry), std::move(search), std::move(seams), std::move(atlas), seconds};
}

}  // namespace vkbtf::synth
