# Installs the engine as a CMake package: `find_package(vkbtf)` gives vkbtf::engine (the static
# stage libraries, their public headers under include/vkbtf/ and the static vkbtf::shaders they link).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VKBTF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/vkbtf)
set_target_properties(vkbtf_shaders PROPERTIES EXPORT_NAME shaders)

install(TARGETS vkbtf_engine vkbtf_core vkbtf_gpu vkbtf_io vkbtf_btf vkbtf_compress vkbtf_synth
  vkbtf_render vkbtf_app vkbtf_shaders EXPORT vkbtfTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Headers: PREFIX/include/vkbtf/<stage>/… with their includes rewritten to "vkbtf/…"
# (cmake/InstallHeaders.cmake), so the package's include root is PREFIX/include alone. The generated
# headers and the shader interface headers sit in include/vkbtf/. The engine-internal headers that
# include OpenEXR, Eigen or nlohmann-json (private dependencies: a consumer gets no include path
# for them) are not installed; the install test compiles every installed header.
set(VKBTF_PRIVATE_HEADERS layer_parts.hpp weights_part.hpp pca_kernels.hpp gltf_document.hpp gltf_draco.hpp
  gltf_assembly.hpp)
install(CODE "
  set(ENGINE_DIR \"${PROJECT_SOURCE_DIR}/engine\")
  set(SHADER_INCLUDE_DIR \"${PROJECT_SOURCE_DIR}/shaders/include\")
  set(GENERATED_HEADERS \"${PROJECT_BINARY_DIR}/engine/generated/vkbtf_version.hpp;${PROJECT_BINARY_DIR}/shaders/generated/vkbtf_shaders.hpp\")
  set(EXCLUDED \"${VKBTF_PRIVATE_HEADERS}\")
  set(DESTINATION \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}/vkbtf\")
  include(\"${CMAKE_CURRENT_LIST_DIR}/InstallHeaders.cmake\")")

install(EXPORT vkbtfTargets NAMESPACE vkbtf:: DESTINATION ${VKBTF_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/vkbtfConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vkbtfConfig.cmake
  INSTALL_DESTINATION ${VKBTF_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vkbtfConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vkbtfConfig.cmake ${PROJECT_BINARY_DIR}/vkbtfConfigVersion.cmake
  DESTINATION ${VKBTF_INSTALL_CMAKEDIR})
