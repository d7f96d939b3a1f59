# The shaders only the tests use (buffer fills, grid and sampling probes, a textured triangle, the
# material hash): compiled and embedded like the engine's (vkbtf::shaders::<stem>_<stage>), declared
# in <vkbtf_test_shaders.hpp>, linked into the test executable only, never installed.
file(GLOB VKBTF_TEST_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.comp ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
list(SORT VKBTF_TEST_SHADER_SOURCES)
add_library(vkbtf_test_shaders STATIC)
vkbtf_add_shaders(TARGET vkbtf_test_shaders SOURCES ${VKBTF_TEST_SHADER_SOURCES} HEADER vkbtf_test_shaders.hpp
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/shaders/include)
target_include_directories(vkbtf_test_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
