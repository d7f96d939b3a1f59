# engine/render: direction triangulations and lookup cubemaps (CPU side), the GPU material, the
# BTF renderer and headless rendering.
vkbtf_add_stage(render)
target_link_libraries(vkbtf_render PUBLIC vkbtf_synth
  PRIVATE vkbtf_shaders Eigen3::Eigen nlohmann_json::nlohmann_json Qhull::qhull_r)
target_sources(vkbtf_render PRIVATE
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
