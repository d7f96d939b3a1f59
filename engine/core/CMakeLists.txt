# engine/core: errors, atomic outputs, progress reporting, the image type.
vkbtf_add_stage(core)
target_link_libraries(vkbtf_core PUBLIC Threads::Threads)
target_sources(vkbtf_core PRIVATE
  atomic_output.cpp
  progress.cpp
  resources.cpp)
