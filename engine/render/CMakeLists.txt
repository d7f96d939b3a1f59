# engine/render: direction triangulations and lookup cubemaps (CPU side), the GPU material, the
# BTF renderer and headless rendering.
target_sources(vkbtf_engine PRIVATE
  deferred.cpp
  direction_lookup.cpp
  direction_triangulation.cpp
  draw_slots.cpp
  environment.cpp
  environment_lights.cpp
  environment_reference.cpp
  environment_render.cpp
  frame_uniforms.cpp
  framing.cpp
  headless.cpp
  material_gpu.cpp
  physical_scale.cpp
  renderer.cpp)
target_link_libraries(vkbtf_engine PRIVATE Qhull::qhull_r)
