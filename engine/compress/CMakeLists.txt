# engine/compress: per-view PCA (CPU and GPU kernels), the compressed file (writer, reader,
# decompression as a dataset) and the error report.
target_sources(vkbtf_engine PRIVATE
  backend_choice.cpp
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
