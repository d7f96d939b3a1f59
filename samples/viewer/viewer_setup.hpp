// The viewer's set-up: the window, the device that presents to it, its surface, and what the
// frame loop holds (renderer options, the deferred renderer, materials, meshes, frame slots).
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/handle.hpp"
#include "render/deferred.hpp"
#include "render/framing.hpp"
#include "render/renderer.hpp"
#include "viewer_app.hpp"

struct GLFWwindow;

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::viewer {

inline constexpr std::uint32_t kOverlayMaxBytes = 64 * 1024 * 4;

// What one frame in flight records and waits on.
struct FrameSlot {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;
  VkSemaphore acquired = VK_NULL_HANDLE;
  gpu::Buffer overlay;
};

[[nodiscard]] VkSemaphore make_semaphore(const gpu::Context& ctx);

// The window of the options' size, without a client API (Vulkan draws into it).
[[nodiscard]] GLFWwindow* open_window(const ViewerOptions& options);

// The engine's Context with the window system's instance extensions, the swapchain extension and
// a queue family that can present.
[[nodiscard]] std::unique_ptr<gpu::Context> open_presenting_device();

// The window's surface; an error when the context's queue cannot present to it.
[[nodiscard]] VkSurfaceKHR open_surface(const gpu::Context& ctx, GLFWwindow* window);

[[nodiscard]] VkExtent2D framebuffer_extent(GLFWwindow* window);

[[nodiscard]] render::RendererOptions renderer_options(const ViewerOptions& options, VkFormat color_format);

// The deferred renderer's G-buffer has the swapchain's size: rebuilt with it. Null when the
// options ask for the forward renderer.
[[nodiscard]] std::unique_ptr<render::DeferredRenderer> make_deferred(const gpu::Context& ctx,
                                                                      const ViewerOptions& options,
                                                                      VkFormat color_format, VkExtent2D extent);

[[nodiscard]] std::vector<render::MaterialGpu> upload_materials(const gpu::Context& ctx, const ViewerOptions& options);

struct SceneMeshes {
  std::vector<render::MeshGpu> gpu;
  std::vector<render::SceneBounds> bounds;
};

[[nodiscard]] SceneMeshes upload_meshes(const gpu::Context& ctx, const ViewerOptions& options);

[[nodiscard]] gpu::UniqueCommandPool make_command_pool(const gpu::Context& ctx);

// `count` slots: a command buffer from `pool`, a signalled fence, an acquire semaphore, an overlay buffer.
[[nodiscard]] std::vector<FrameSlot> make_frame_slots(const gpu::Context& ctx, VkCommandPool pool, std::uint32_t count);

}  // namespace vkbtf::viewer
