# The engine: one static library per stage (vkbtf::core, ::gpu, ::io, ::btf, ::compress, ::synth,
# ::render) and the application layer over them (vkbtf::app), each linking only the stages before
# it (docs/design.md §7). vkbtf::engine is all of them together.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/vkbtf_version.hpp @ONLY)
# In the build tree a host's `#include <vkbtf/render/renderer.hpp>` works as with the installed
# package (cmake/InstallHeaders.cmake): include_root/vkbtf holds links to the stage folders, the
# generated headers and the shader interface headers.
set(VKBTF_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include_root/vkbtf)
file(REMOVE_RECURSE ${VKBTF_INCLUDE_ROOT})
file(MAKE_DIRECTORY ${VKBTF_INCLUDE_ROOT})
foreach(stage core gpu io btf compress synth render app)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/engine/${stage} ${VKBTF_INCLUDE_ROOT}/${stage} SYMBOLIC)
endforeach()
file(GLOB VKBTF_INTERFACE_HEADERS ${PROJECT_SOURCE_DIR}/shaders/include/*.h)
foreach(linked ${VKBTF_INTERFACE_HEADERS} ${CMAKE_CURRENT_BINARY_DIR}/generated/vkbtf_version.hpp
        ${PROJECT_BINARY_DIR}/shaders/generated/vkbtf_shaders.hpp)
  get_filename_component(name ${linked} NAME)
  file(CREATE_LINK ${linked} ${VKBTF_INCLUDE_ROOT}/${name} SYMBOLIC)
endforeach()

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
add_subdirectory(app)

add_library(vkbtf_engine INTERFACE)
add_library(vkbtf::engine ALIAS vkbtf_engine)
set_target_properties(vkbtf_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(vkbtf_engine INTERFACE
  vkbtf_core vkbtf_gpu vkbtf_io vkbtf_btf vkbtf_compress vkbtf_synth vkbtf_render vkbtf_app)
