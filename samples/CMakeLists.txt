# The command-line program `vkbtf`, the viewer (viewer/) and the sample host (host_sample/).
# The command-line definition (CLI11, heavy) is its own library so that a fuzz target can parse alone.
add_library(vkbtf_cli_app STATIC vkbtf/cli_app.cpp)
target_compile_options(vkbtf_cli_app PRIVATE ${VKBTF_WARNINGS})
target_include_directories(vkbtf_cli_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/vkbtf)
target_link_libraries(vkbtf_cli_app PUBLIC vkbtf::engine CLI11::CLI11)

add_executable(vkbtf
  vkbtf/cli.cpp
  vkbtf/cmd_generate.cpp
  vkbtf/cmd_info.cpp
  vkbtf/cmd_bench.cpp
  vkbtf/cmd_compress.cpp
  vkbtf/cmd_compression_table.cpp
  vkbtf/bench_compress.cpp
  vkbtf/bench_realism.cpp
  vkbtf/bench_render.cpp
  vkbtf/bench_synthesis.cpp
  vkbtf/cmd_synthesize.cpp
  vkbtf/cmd_tile.cpp
  vkbtf/cmd_render.cpp
  vkbtf/cmd_generate_env.cpp
  vkbtf/cmd_generate_mesh.cpp)
target_compile_options(vkbtf PRIVATE ${VKBTF_WARNINGS})
target_link_libraries(vkbtf PRIVATE vkbtf_cli_app vkbtf::engine nlohmann_json::nlohmann_json)
add_subdirectory(viewer)
add_subdirectory(host_sample)

# vkbtf_soak: the long headless rendering run of scripts/soak.sh and the [soak] test (a
# development tool, not installed).
add_executable(vkbtf_soak soak/vkbtf_soak.cpp soak/soak_scene.cpp)
target_compile_options(vkbtf_soak PRIVATE ${VKBTF_WARNINGS})
target_link_libraries(vkbtf_soak PRIVATE vkbtf::engine nlohmann_json::nlohmann_json)
