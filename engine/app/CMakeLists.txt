# engine/app: the application layer every host shares (the CLI, the Python module): opening a
# material of either kind by path, the argument syntax (WxH, THETA,PHI, lights), the render
# command as a function of its options, display tone mapping and image output by extension.
target_sources(vkbtf_engine PRIVATE
  arguments.cpp
  compress_command.cpp
  display.cpp
  material_file.cpp
  render_command.cpp)
