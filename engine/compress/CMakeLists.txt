# engine/compress: per-view PCA (CPU and GPU kernels), the compressed file (writer, reader,
# decompression as a dataset) and the error report.
vkbtf_add_stage(compress)
target_link_libraries(vkbtf_compress PUBLIC vkbtf_btf
  PRIVATE vkbtf_shaders Eigen3::Eigen OpenEXR::OpenEXR nlohmann_json::nlohmann_json PkgConfig::OPENBLAS)
target_sources(vkbtf_compress PRIVATE
  compress_btf.cpp
  compressed_file.cpp
  compressed_summary.cpp
  compressed_reader.cpp
  layer_parts.cpp
  open_input.cpp
  pca.cpp
  pca_kernels_cpu.cpp
  pca_kernels_gpu.cpp
  pvf_reader.cpp
  pvf_writer.cpp
  report.cpp
  weights_part.cpp)
# The per-view passes over the data (centring, energies, rounding) are loops the vectorizer must
# take: -O3 turns on its full cost model (-O2 vectorizes only loops that need no remainder). Same
# IEEE results: no reassociation is allowed without -ffast-math.
set_source_files_properties(pca.cpp PROPERTIES COMPILE_OPTIONS "-O3")
