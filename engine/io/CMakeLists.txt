# engine/io: images (PNG, JPEG, EXR, Radiance HDR), meshes (built-in, glTF), JSON reports.
vkbtf_add_stage(io)
target_link_libraries(vkbtf_io PUBLIC vkbtf_core glm::glm
  PRIVATE OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json)
target_sources(vkbtf_io PRIVATE
  exr_header_check.cpp
  exr_io.cpp
  image_common.cpp
  image_io.cpp
  mapped_file.cpp
  png_io.cpp
  rgbe.cpp
  srgb.cpp
  stb_image_impl.cpp)
target_sources(vkbtf_io PRIVATE
  gltf_accessor.cpp
  gltf_document.cpp
  gltf_extensions.cpp
  gltf_mesh.cpp
  gltf_primitive.cpp
  gltf_write.cpp
  mesh_triplanar.cpp
  mesh_builtin.cpp
  mesh_vase.cpp
  mesh_common.cpp
  mesh_tangents.cpp)
# glTF decompression: Draco (KHR_draco_mesh_compression) and meshoptimizer (EXT_meshopt_compression).
target_link_libraries(vkbtf_io PRIVATE draco::draco meshoptimizer::meshoptimizer)
