// Pipeline barriers (synchronization2, vkCmdPipelineBarrier2): a general memory barrier, the
// common stage-to-stage cases, and image layout transitions.
#pragma once
#include <vulkan/vulkan.h>

namespace vkbtf::gpu {

void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access);

// Compute-shader writes -> later compute-shader reads and writes.
void barrier_compute_to_compute(VkCommandBuffer cmd);
// Compute-shader writes -> transfer (copy) reads and writes.
void barrier_compute_to_transfer(VkCommandBuffer cmd);
// Transfer writes -> compute-shader reads and writes.
void barrier_transfer_to_compute(VkCommandBuffer cmd);
// Transfer writes -> host reads (after a copy into a readback buffer).
void barrier_transfer_to_host(VkCommandBuffer cmd);
// Compute-shader writes -> host reads (of a mapped buffer).
void barrier_compute_to_host(VkCommandBuffer cmd);
// Every earlier write -> every later read and write (coarse, for one-shot transfers).
void barrier_all(VkCommandBuffer cmd);

// A layout transition (and memory dependency) for the given subresources of an image.
void image_barrier(VkCommandBuffer cmd, VkImage image, const VkImageSubresourceRange& range, VkImageLayout old_layout,
                   VkImageLayout new_layout, VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access,
                   VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access);

}  // namespace vkbtf::gpu
