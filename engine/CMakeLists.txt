# The engine: one static library per stage (vkbtf::core, ::gpu, ::io, ::btf, ::compress, ::synth,
# ::render), each linking only the stages before it (docs/design.md §2), so a stage can include
# only what the stages it depends on export. vkbtf::engine is all of them together.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/vkbtf_version.hpp @ONLY)
# In the build tree a host's `#include <vkbtf/render/renderer.hpp>` works as with the installed
# package (cmake/InstallHeaders.cmake): include_root/vkbtf is a link to engine/.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include_root)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/engine ${PROJECT_BINARY_DIR}/include_root/vkbtf SYMBOLIC)

# vkbtf_add_stage(NAME): the static library vkbtf_NAME (vkbtf::NAME), its headers under engine/.
function(vkbtf_add_stage name)
  add_library(vkbtf_${name} STATIC)
  add_library(vkbtf::${name} ALIAS vkbtf_${name})
  set_target_properties(vkbtf_${name} PROPERTIES EXPORT_NAME ${name})
  target_compile_options(vkbtf_${name} PRIVATE ${VKBTF_WARNINGS})
  target_include_directories(vkbtf_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/engine/generated>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include_root>
    $<INSTALL_INTERFACE:include>)
endfunction()

add_subdirectory(core)
add_subdirectory(gpu)
add_subdirectory(io)
add_subdirectory(btf)
add_subdirectory(compress)
add_subdirectory(synth)
add_subdirectory(render)

add_library(vkbtf_engine INTERFACE)
add_library(vkbtf::engine ALIAS vkbtf_engine)
set_target_properties(vkbtf_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(vkbtf_engine INTERFACE
  vkbtf_core vkbtf_gpu vkbtf_io vkbtf_btf vkbtf_compress vkbtf_synth vkbtf_render)
