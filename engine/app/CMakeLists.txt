# engine/app: the application layer every host shares (the CLI, the Python module): opening a
# material of either kind by path, the argument syntax (WxH, THETA,PHI, lights), the render
# command as a function of its options, display tone mapping and image output by extension.
vkbtf_add_stage(app)
target_link_libraries(vkbtf_app PUBLIC vkbtf_render)
target_sources(vkbtf_app PRIVATE
  arguments.cpp
  compress_command.cpp
  display.cpp
  material_file.cpp
  render_command.cpp)
