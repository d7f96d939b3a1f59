// The sample host's own pipeline: the checkerboard ground square of host_ground.vert/.frag, for
// dynamic rendering with the host's colour and depth formats (plain Vulkan, no vkbtf).
#pragma once
#include <vulkan/vulkan.h>

namespace host {

class GroundPipeline {
 public:
  GroundPipeline(VkDevice device, VkFormat color_format, VkFormat depth_format);
  ~GroundPipeline();
  GroundPipeline(const GroundPipeline&) = delete;
  GroundPipeline& operator=(const GroundPipeline&) = delete;
  // Inside the host's rendering: binds the pipeline, pushes the matrix, draws 6 vertices.
  void draw(VkCommandBuffer cmd, const float view_projection[16]) const;

 private:
  VkDevice device_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace host
