# engine/synth: Wang-tile synthesis (docs/design.md §5): feature space and overlap error, tile geometry,
# Dijkstra seams, diamond-set search, tile assembly, the Wei atlas, tilings and quality metrics,
# the tile-set file, and the whole stage (synthesize) with its report and pictures.
vkbtf_add_stage(synth)
target_link_libraries(vkbtf_synth PUBLIC vkbtf_compress
  PRIVATE vkbtf_shaders Eigen3::Eigen OpenEXR::OpenEXR nlohmann_json::nlohmann_json)
target_sources(vkbtf_synth PRIVATE
  atlas.cpp
  compressed_features.cpp
  edge_strips.cpp
  feather.cpp
  features.cpp
  gpu_overlap_scorer.cpp
  interiors.cpp
  quality.cpp
  search.cpp
  seams.cpp
  synthesis_pictures.cpp
  synthesis_quality.cpp
  synthesis_report.cpp
  synthesize.cpp
  synthesize_options.cpp
  tile_geometry.cpp
  tile_set.cpp
  tileset_reader.cpp
  tileset_summary.cpp
  tileset_writer.cpp
  tiling.cpp
  tiling_output.cpp)
