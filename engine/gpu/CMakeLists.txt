# engine/gpu: Vulkan instance/device, memory, upload/readback, pipelines, descriptors, timestamps.
vkbtf_add_stage(gpu)
target_link_libraries(vkbtf_gpu PUBLIC vkbtf_core Vulkan::Vulkan glm::glm PRIVATE vkbtf_shaders)
target_sources(vkbtf_gpu PRIVATE
  barriers.cpp
  buffer.cpp
  compute_backend.cpp
  context.cpp
  context_external.cpp
  context_report.cpp
  descriptors.cpp
  device_choice.cpp
  graphics.cpp
  image.cpp
  image_transfer.cpp
  memory.cpp
  pipeline.cpp
  pipeline_cache.cpp
  timestamps.cpp
  vk_check.cpp)
