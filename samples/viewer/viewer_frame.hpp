// Recording of one viewer frame into a swapchain image: layout transitions, the dynamic-rendering
// pass the BTF renderer draws into, the overlay copy and the optional screenshot copy.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>

#include "gpu/buffer.hpp"

namespace vkbtf::viewer {

struct FrameTargets {
  VkImage color = VK_NULL_HANDLE;
  VkImageView color_view = VK_NULL_HANDLE;
  VkImage depth = VK_NULL_HANDLE;
  VkImageView depth_view = VK_NULL_HANDLE;
  VkExtent2D extent{};
};

struct OverlayCopy {
  const gpu::Buffer* texels = nullptr;  // width · height RGBA8 texels, tightly packed
  std::uint32_t width = 0, height = 0;  // already clipped to the target
};

// The viewer's clear colour (linear).
inline constexpr VkClearColorValue kBackground{{0.02f, 0.02f, 0.025f, 1.0f}};

// Records: swapchain image UNDEFINED → COLOR_ATTACHMENT_OPTIMAL (after the acquire semaphore's
// wait at COLOR_ATTACHMENT_OUTPUT), `render` (the passes that fill it, leaving it in that layout);
// then → TRANSFER_DST for the overlay at (8, 8); with `screenshot` the image → TRANSFER_SRC and a
// copy into it (then a barrier to host reads); finally → PRESENT_SRC_KHR.
void record_frame(VkCommandBuffer cmd, const FrameTargets& targets, const OverlayCopy& overlay,
                  const gpu::Buffer* screenshot, const std::function<void(VkCommandBuffer)>& render);

// The forward pass for record_frame: depth UNDEFINED → DEPTH_ATTACHMENT_OPTIMAL (after the
// previous frame's depth tests), vkCmdBeginRendering with clears, viewport and scissor, `draw`
// (the BTF renderer's draws), vkCmdEndRendering.
void record_forward_pass(VkCommandBuffer cmd, const FrameTargets& targets,
                         const std::function<void(VkCommandBuffer)>& draw);

}  // namespace vkbtf::viewer
