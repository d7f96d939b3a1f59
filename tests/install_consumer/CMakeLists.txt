# A project outside vkbtf that uses the installed package: find_package(vkbtf) and vkbtf::engine.
# It compiles every installed header on its own include paths (so a header that needs a private
# dependency's include path fails here), builds the small consumer, and builds the sample host
# (samples/host_sample, its own project) against the same installed package.
cmake_minimum_required(VERSION 3.25)
project(vkbtf_install_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(vkbtf REQUIRED)
get_target_property(vkbtf_includes vkbtf::engine INTERFACE_INCLUDE_DIRECTORIES)
set(all_headers_cpp ${CMAKE_CURRENT_BINARY_DIR}/all_installed_headers.cpp)
set(text "// Generated: every installed vkbtf header, each included on its own.\n")
foreach(dir ${vkbtf_includes})
  file(GLOB_RECURSE headers RELATIVE ${dir} ${dir}/*.hpp)
  list(SORT headers)
  foreach(h ${headers})
    string(APPEND text "#include \"${h}\"\n")
  endforeach()
endforeach()
file(WRITE ${all_headers_cpp} "${text}")

add_executable(vkbtf_consumer main.cpp ${all_headers_cpp})
target_link_libraries(vkbtf_consumer PRIVATE vkbtf::engine)

if(VKBTF_HOST_SAMPLE_DIR)
  add_subdirectory(${VKBTF_HOST_SAMPLE_DIR} host_sample)
endif()
