# engine/gpu: Vulkan instance/device, memory, upload/readback, pipelines, descriptors, timestamps.
target_sources(vkbtf_engine PRIVATE
  barriers.cpp
  buffer.cpp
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
