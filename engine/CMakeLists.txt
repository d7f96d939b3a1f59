# The engine library, vkbtf::engine: one folder per stage, each adding its sources here.
add_library(vkbtf_engine STATIC)
add_library(vkbtf::engine ALIAS vkbtf_engine)
target_compile_options(vkbtf_engine PRIVATE ${VKBTF_WARNINGS})
target_include_directories(vkbtf_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/vkbtf>)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/vkbtf_version.hpp @ONLY)
target_include_directories(vkbtf_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(vkbtf_engine
  PUBLIC Vulkan::Vulkan glm::glm Threads::Threads
  PRIVATE vkbtf_shaders Eigen3::Eigen OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json PkgConfig::OPENBLAS)

add_subdirectory(core)
add_subdirectory(gpu)
add_subdirectory(btf)
add_subdirectory(io)
add_subdirectory(compress)
add_subdirectory(synth)
add_subdirectory(render)
