# Run by `cmake --install` (VkbtfInstall.cmake): writes the public headers under
# PREFIX/include/vkbtf/ so that the package's only include root is PREFIX/include and a host writes
# `#include <vkbtf/render/renderer.hpp>`. In the source tree the engine's headers include each other
# by stage-relative paths ("gpu/context.hpp") and the shader interfaces by bare name
# ("render_interface.h"); the installed copies say "vkbtf/gpu/context.hpp" and
# "vkbtf/render_interface.h", so nothing of vkbtf sits at the top of a host's include path.
#   Inputs: ENGINE_DIR, SHADER_INCLUDE_DIR, GENERATED_HEADERS (list), EXCLUDED (list of file names),
#   DESTINATION (the include/vkbtf folder, DESTDIR already applied).
set(stages core gpu io btf compress synth render app)
list(JOIN stages "|" stage_pattern)

function(vkbtf_install_header source relative)
  file(READ ${source} text)
  string(REGEX REPLACE "#include \"(${stage_pattern})/" "#include \"vkbtf/\\1/" text "${text}")
  string(REGEX REPLACE "#include \"([a-z_]+_interface\\.h|interface_common\\.h|vkbtf_shaders\\.hpp|vkbtf_version\\.hpp)\""
         "#include \"vkbtf/\\1\"" text "${text}")
  set(target ${DESTINATION}/${relative})
  get_filename_component(folder ${target} DIRECTORY)
  file(MAKE_DIRECTORY ${folder})
  # Rewritten only when the text changed, so an unchanged header keeps its time stamp.
  if(EXISTS ${target})
    file(READ ${target} old)
    if(old STREQUAL text)
      message(STATUS "Up-to-date: ${target}")
      return()
    endif()
  endif()
  file(WRITE ${target} "${text}")
  message(STATUS "Installing: ${target}")
endfunction()

file(GLOB_RECURSE engine_headers RELATIVE ${ENGINE_DIR} ${ENGINE_DIR}/*.hpp ${ENGINE_DIR}/*.inl)
list(SORT engine_headers)
foreach(h ${engine_headers})
  get_filename_component(name ${h} NAME)
  list(FIND EXCLUDED ${name} excluded_at)  # (install scripts run without the IN_LIST policy)
  if(excluded_at EQUAL -1)
    vkbtf_install_header(${ENGINE_DIR}/${h} ${h})
  endif()
endforeach()
file(GLOB shader_headers RELATIVE ${SHADER_INCLUDE_DIR} ${SHADER_INCLUDE_DIR}/*.h)
foreach(h ${shader_headers})
  vkbtf_install_header(${SHADER_INCLUDE_DIR}/${h} ${h})
endforeach()
foreach(g ${GENERATED_HEADERS})
  get_filename_component(name ${g} NAME)
  vkbtf_install_header(${g} ${name})
endforeach()
