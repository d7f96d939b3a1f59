# vkbtf-viewer: the interactive viewer, the only target that links GLFW.
find_package(glfw3 3.3 REQUIRED)
add_executable(vkbtf-viewer
  viewer_main.cpp
  viewer_app.cpp
  viewer_input.cpp
  viewer_setup.cpp
  viewer_frame.cpp
  swapchain.cpp
  orbit_camera.cpp
  text_overlay.cpp)
target_compile_options(vkbtf-viewer PRIVATE ${VKBTF_WARNINGS})
target_link_libraries(vkbtf-viewer PRIVATE vkbtf::engine glfw CLI11::CLI11)
