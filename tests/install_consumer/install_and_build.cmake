# CTest driver: installs the current build tree into a fresh prefix, configures and builds the
# consumer project against it (CMAKE_PREFIX_PATH only) and checks what the consumer prints.
#   cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DHOST_SAMPLE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
#         -DC_COMPILER=... -DBUILD_TYPE=... -DLINK_FLAGS=... -DEXPECTED_VERSION=... -P install_and_build.cmake
foreach(var BUILD_DIR CONSUMER_DIR HOST_SAMPLE_DIR WORK_DIR GENERATOR CXX_COMPILER C_COMPILER EXPECTED_VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_and_build.cmake: ${var} not given")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run_step("consumer configure" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${consumer_build} -G ${GENERATOR}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_C_COMPILER=${C_COMPILER}
  "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DVKBTF_HOST_SAMPLE_DIR=${HOST_SAMPLE_DIR})
# The package must come from the fresh prefix, not from the build or source tree.
file(STRINGS ${consumer_build}/CMakeCache.txt vkbtf_dir REGEX "^vkbtf_DIR:")
string(FIND "${vkbtf_dir}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "vkbtf found outside the install prefix: ${vkbtf_dir}")
endif()
run_step("consumer build" ${CMAKE_COMMAND} --build ${consumer_build})
if(NOT EXISTS ${consumer_build}/host_sample/vkbtf-host-sample)
  message(FATAL_ERROR "the sample host was not built against the installed package")
endif()
run_step("consumer run" ${consumer_build}/vkbtf_consumer)

set(expected "vkbtf ${EXPECTED_VERSION}\ndirections 81\nimage 16x16\n")
if(NOT step_output STREQUAL expected)
  message(FATAL_ERROR "consumer printed:\n${step_output}\nexpected:\n${expected}")
endif()
message(STATUS "consumer output:\n${step_output}")
