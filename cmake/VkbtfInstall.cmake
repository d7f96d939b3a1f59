# Installs the engine as a CMake package: `find_package(vkbtf)` gives vkbtf::engine (the static
# stage libraries, their public headers under include/vkbtf/ and the static vkbtf::shaders they link).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VKBTF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/vkbtf)
set_target_properties(vkbtf_shaders PROPERTIES EXPORT_NAME shaders)

install(TARGETS vkbtf_engine vkbtf_core vkbtf_gpu vkbtf_io vkbtf_btf vkbtf_compress vkbtf_synth
  vkbtf_render vkbtf_shaders EXPORT vkbtfTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Headers keep their engine/-relative paths ("btf/directions.hpp"); the generated headers and the
# shader interface headers (included by engine headers by bare name) sit beside them. The
# engine-internal headers that include OpenEXR, Eigen or nlohmann-json (private dependencies: a consumer gets no
# include path for them) are not installed; the install test compiles every installed header.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/ DESTINATION include/vkbtf
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.inl"
  PATTERN "layer_parts.hpp" EXCLUDE
  PATTERN "weights_part.hpp" EXCLUDE
  PATTERN "pca_kernels.hpp" EXCLUDE
  PATTERN "gltf_document.hpp" EXCLUDE
  PATTERN "gltf_draco.hpp" EXCLUDE
  PATTERN "gltf_assembly.hpp" EXCLUDE)
install(FILES
  ${PROJECT_BINARY_DIR}/engine/generated/vkbtf_version.hpp
  ${PROJECT_BINARY_DIR}/shaders/generated/vkbtf_shaders.hpp
  DESTINATION include/vkbtf)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/include/ DESTINATION include/vkbtf
  FILES_MATCHING PATTERN "*.h")

install(EXPORT vkbtfTargets NAMESPACE vkbtf:: DESTINATION ${VKBTF_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/vkbtfConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vkbtfConfig.cmake
  INSTALL_DESTINATION ${VKBTF_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vkbtfConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vkbtfConfig.cmake ${PROJECT_BINARY_DIR}/vkbtfConfigVersion.cmake
  DESTINATION ${VKBTF_INSTALL_CMAKEDIR})
