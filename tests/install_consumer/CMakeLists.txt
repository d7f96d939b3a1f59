# A project outside vkbtf that uses the installed package: find_package(vkbtf) and vkbtf::engine.
# It compiles every installed header on its own include paths (so a header that needs a private
# dependency's include path, or includes another without the vkbtf/ prefix, fails here), builds
# the small consumer, and builds the sample host (samples/host_sample, its own project) against
# the same installed package.
cmake_minimum_required(VERSION 3.25)
project(vkbtf_install_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(vkbtf REQUIRED)
# vkbtf::engine is every stage library; the include root comes with each of them.
set(vkbtf_includes)
foreach(stage core gpu io btf compress synth render app)
  get_target_property(dirs vkbtf::${stage} INTERFACE_INCLUDE_DIRECTORIES)
  list(APPEND vkbtf_includes ${dirs})
endforeach()
list(REMOVE_DUPLICATES vkbtf_includes)
list(LENGTH vkbtf_includes root_count)
if(NOT root_count EQUAL 1 OR NOT vkbtf_includes MATCHES "/include$")
  message(FATAL_ERROR "the package's include root is not PREFIX/include alone: ${vkbtf_includes}")
endif()
set(all_headers_cpp ${CMAKE_CURRENT_BINARY_DIR}/all_installed_headers.cpp)
set(text "// Generated: every installed vkbtf header, each included on its own.\n")
foreach(dir ${vkbtf_includes})
  file(GLOB_RECURSE headers RELATIVE ${dir} ${dir}/*.hpp)
  list(SORT headers)
  foreach(h ${headers})
    string(APPEND text "#include \"${h}\"\n")
    list(APPEND headers_seen ${h})
  endforeach()
endforeach()
list(LENGTH headers_seen header_count)
if(header_count LESS 50)
  message(FATAL_ERROR "only ${header_count} installed headers found under ${vkbtf_includes}")
endif()
file(WRITE ${all_headers_cpp} "${text}")

add_executable(vkbtf_consumer main.cpp ${all_headers_cpp})
target_link_libraries(vkbtf_consumer PRIVATE vkbtf::engine)

if(VKBTF_HOST_SAMPLE_DIR)
  add_subdirectory(${VKBTF_HOST_SAMPLE_DIR} host_sample)
endif()
