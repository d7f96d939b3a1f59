# engine/io: images (PNG, JPEG, EXR, Radiance HDR), meshes (built-in, glTF), JSON reports.
target_sources(vkbtf_engine PRIVATE
  exr_header_check.cpp
  exr_io.cpp
  image_common.cpp
  image_io.cpp
  mapped_file.cpp
  png_io.cpp
  rgbe.cpp
  srgb.cpp
  stb_image_impl.cpp)
target_sources(vkbtf_engine PRIVATE
  gltf_mesh.cpp
  mesh_builtin.cpp
  mesh_common.cpp
  mesh_tangents.cpp)
