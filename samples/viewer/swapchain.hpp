// The viewer's swapchain: an 8-bit RGBA/BGRA surface format (sRGB preferred), FIFO or immediate
// presentation, one view per image, images usable as colour attachments, copy destinations (the
// text overlay) and copy sources (screenshots); recreated on resize; plus its depth image.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "gpu/image.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::viewer {

class Swapchain {
 public:
  // The surface format the viewer will use (checked once, before the renderer is built).
  static VkSurfaceFormatKHR choose_format(const gpu::Context& ctx, VkSurfaceKHR surface);
  Swapchain(const gpu::Context& ctx, VkSurfaceKHR surface, VkSurfaceFormatKHR format, std::uint32_t width,
            std::uint32_t height, bool vsync);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Waits for the device to be idle, then builds a new swapchain for the new size (the old one
  // is handed to the driver as oldSwapchain and destroyed).
  void recreate(std::uint32_t width, std::uint32_t height);

  [[nodiscard]] VkSwapchainKHR handle() const { return swapchain_; }
  [[nodiscard]] VkFormat format() const { return format_.format; }
  [[nodiscard]] bool is_srgb() const;
  [[nodiscard]] bool is_bgra() const;
  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }
  [[nodiscard]] VkImage image(std::uint32_t i) const { return images_[i]; }
  [[nodiscard]] VkImageView view(std::uint32_t i) const { return views_[i]; }
  [[nodiscard]] gpu::Image2D& depth() { return depth_; }
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

 private:
  void build(std::uint32_t width, std::uint32_t height);
  void destroy_views();

  const gpu::Context* ctx_;
  VkSurfaceKHR surface_;
  VkSurfaceFormatKHR format_;
  bool vsync_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  gpu::Image2D depth_;
};

}  // namespace vkbtf::viewer
