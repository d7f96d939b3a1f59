# libFuzzer targets for every parser of outside data (clang only; the whole build carries
# -fsanitize=fuzzer-no-link,address,undefined, see VKBTF_FUZZ in the top CMakeLists.txt), and the
# seed-corpus writer. scripts/fuzz.sh builds and runs them.
function(vkbtf_fuzz_target name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE vkbtf::engine ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

vkbtf_fuzz_target(fuzz_dfmf fuzz_dfmf.cpp)
vkbtf_fuzz_target(fuzz_pvf fuzz_pvf.cpp)
vkbtf_fuzz_target(fuzz_rgbe fuzz_rgbe.cpp)
vkbtf_fuzz_target(fuzz_png fuzz_image_file.cpp)
vkbtf_fuzz_target(fuzz_jpeg fuzz_image_file.cpp)
vkbtf_fuzz_target(fuzz_exr fuzz_image_file.cpp)
vkbtf_fuzz_target(fuzz_folder_names fuzz_folder_names.cpp)
vkbtf_fuzz_target(fuzz_compressed fuzz_compressed.cpp)
vkbtf_fuzz_target(fuzz_tileset fuzz_tileset.cpp)
vkbtf_fuzz_target(fuzz_gltf fuzz_gltf.cpp)
vkbtf_fuzz_target(fuzz_cli fuzz_cli.cpp vkbtf_cli_app)

add_executable(vkbtf_fuzz_seeds make_seeds.cpp seed_gltf.cpp)
target_link_libraries(vkbtf_fuzz_seeds PRIVATE vkbtf::engine)
