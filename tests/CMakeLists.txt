# Catch2 tests, one executable; each test case is its own CTest test (catch_discover_tests).
# Tests run on lavapipe with the validation layer on; GPU tests fail on any validation message.
find_package(Catch2 2.13 REQUIRED)
include(Catch)
file(GLOB VKBTF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER VKBTF_TEST_SOURCES EXCLUDE REGEX "/install_consumer/")  # its own project
list(SORT VKBTF_TEST_SOURCES)
add_subdirectory(shaders)
add_executable(vkbtf_tests main.cpp ${VKBTF_TEST_SOURCES})
target_compile_options(vkbtf_tests PRIVATE ${VKBTF_WARNINGS})
target_include_directories(vkbtf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkbtf_tests PRIVATE vkbtf::engine vkbtf_shaders vkbtf_test_shaders Catch2::Catch2 nlohmann_json::nlohmann_json
  Eigen3::Eigen OpenEXR::OpenEXR PNG::PNG draco::draco meshoptimizer::meshoptimizer)
add_dependencies(vkbtf_tests vkbtf vkbtf-viewer vkbtf-host-sample vkbtf_soak)
target_compile_definitions(vkbtf_tests PRIVATE
  VKBTF_CLI_PATH="$<TARGET_FILE:vkbtf>"
  VKBTF_VIEWER_PATH="$<TARGET_FILE:vkbtf-viewer>"
  VKBTF_HOST_SAMPLE_PATH="$<TARGET_FILE:vkbtf-host-sample>"
  VKBTF_SOAK_PATH="$<TARGET_FILE:vkbtf_soak>"
  VKBTF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VKBTF_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/assets_fixtures")
set(VKBTF_TEST_ENV
  VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
  VKBTF_VALIDATION=1
  MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache)
# -w NoTests: a CTest test whose name matches no case fails instead of passing with nothing run
# (a ';' in a case's name splits it for CTest, so names use ',' instead).
catch_discover_tests(vkbtf_tests
  TEST_PREFIX "vkbtf:"
  EXTRA_ARGS -w NoTests
  PROPERTIES ENVIRONMENT "${VKBTF_TEST_ENV}" TIMEOUT 600
  DISCOVERY_TIMEOUT 60)

# The installed package: `cmake --install` of this build, then a separate project built against it.
set(VKBTF_CONSUMER_LINK_FLAGS "")
if(VKBTF_SANITIZE OR VKBTF_FUZZ)
  set(VKBTF_CONSUMER_LINK_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME "vkbtf:install: find_package(vkbtf) consumer builds and runs"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
    -DHOST_SAMPLE_DIR=${PROJECT_SOURCE_DIR}/samples/host_sample
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DLINK_FLAGS=${VKBTF_CONSUMER_LINK_FLAGS}
    -DEXPECTED_VERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/install_and_build.cmake)
set_tests_properties("vkbtf:install: find_package(vkbtf) consumer builds and runs" PROPERTIES TIMEOUT 300)

# The stage boundaries (docs/design.md §2): no stage includes a later stage's headers or another
# stage's private ones.
add_test(NAME "vkbtf:architecture: every stage includes only the stages it depends on"
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine -P ${PROJECT_SOURCE_DIR}/cmake/CheckStageIncludes.cmake)
