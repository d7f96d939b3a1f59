# vkbtf-host-sample: an application with its own Vulkan device, render target and pipeline that
# draws its own ground and a BTF object with vkbtf::engine in one dynamic-rendering pass. It uses
# only the installed public headers, so it also builds as its own project against an installed
# vkbtf (find_package), as the install test does.
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET vkbtf::engine)
  project(vkbtf_host_sample LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  find_package(vkbtf REQUIRED)
endif()
find_program(VKBTF_HOST_GLSLC glslc REQUIRED)

# The host's shaders as SPIR-V word lists (glslc -mfmt=num) included into host_ground.cpp.
set(host_gen ${CMAKE_CURRENT_BINARY_DIR}/host_generated)
file(MAKE_DIRECTORY ${host_gen})
set(host_spirv)
foreach(stage vert frag)
  set(out ${host_gen}/host_ground_${stage}.inc)
  add_custom_command(OUTPUT ${out}
    COMMAND ${VKBTF_HOST_GLSLC} --target-env=vulkan1.3 -O -Werror -mfmt=num -o ${out}
            ${CMAKE_CURRENT_SOURCE_DIR}/host_ground.${stage}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host_ground.${stage}
    COMMENT "glslc host_ground.${stage}" VERBATIM)
  list(APPEND host_spirv ${out})
endforeach()

add_executable(vkbtf-host-sample host_main.cpp host_device.cpp host_ground.cpp ${host_spirv})
target_include_directories(vkbtf-host-sample PRIVATE ${host_gen})
target_link_libraries(vkbtf-host-sample PRIVATE vkbtf::engine)
if(VKBTF_WARNINGS)
  target_compile_options(vkbtf-host-sample PRIVATE ${VKBTF_WARNINGS})
endif()
