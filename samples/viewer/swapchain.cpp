// Swapchain creation, format and present-mode choice, recreation on resize, depth image.
#include "swapchain.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::viewer {

namespace {

bool is_usable_format(VkFormat f) {
  return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM ||
         f == VK_FORMAT_R8G8B8A8_UNORM;
}

}  // namespace

VkSurfaceFormatKHR Swapchain::choose_format(const gpu::Context& ctx, VkSurfaceKHR surface) {
  std::uint32_t n = 0;
  VKBTF_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, nullptr),
                 "Vulkan: cannot list the surface formats");
  std::vector<VkSurfaceFormatKHR> formats(n);
  VKBTF_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, formats.data()),
                 "Vulkan: cannot list the surface formats");
  formats.resize(n);
  for (const bool want_srgb : {true, false})
    for (const VkSurfaceFormatKHR& f : formats) {
      const bool srgb = f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB;
      if (is_usable_format(f.format) && srgb == want_srgb && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
        return f;
    }
  throw Error(ctx.device_name() + ": the window surface offers no 8-bit RGBA or BGRA sRGB-colour-space format");
}

Swapchain::Swapchain(const gpu::Context& ctx, VkSurfaceKHR surface, VkSurfaceFormatKHR format, std::uint32_t width,
                     std::uint32_t height, bool vsync)
    : ctx_(&ctx), surface_(surface), format_(format), vsync_(vsync) {
  build(width, height);
}

Swapchain::~Swapchain() {
  destroy_views();
  if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(ctx_->device(), swapchain_, nullptr);
}

bool Swapchain::is_srgb() const {
  return format_.format == VK_FORMAT_B8G8R8A8_SRGB || format_.format == VK_FORMAT_R8G8B8A8_SRGB;
}
bool Swapchain::is_bgra() const {
  return format_.format == VK_FORMAT_B8G8R8A8_SRGB || format_.format == VK_FORMAT_B8G8R8A8_UNORM;
}

void Swapchain::destroy_views() {
  for (VkImageView v : views_) vkDestroyImageView(ctx_->device(), v, nullptr);
  views_.clear();
}

void Swapchain::recreate(std::uint32_t width, std::uint32_t height) {
  vkDeviceWaitIdle(ctx_->device());
  destroy_views();
  build(width, height);
}

void Swapchain::build(std::uint32_t width, std::uint32_t height) {
  VkSurfaceCapabilitiesKHR caps{};
  VKBTF_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_->physical_device(), surface_, &caps),
                 "Vulkan: cannot query the surface");
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  VKBTF_CHECK((caps.supportedUsageFlags & usage) == usage,
              ctx_->device_name() << ": swapchain images cannot be colour attachments and copy source/destination");
  if (caps.currentExtent.width != UINT32_MAX) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  std::uint32_t count = std::max(caps.minImageCount + 1, 3u);
  if (caps.maxImageCount != 0) count = std::min(count, caps.maxImageCount);

  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  if (!vsync_) {
    std::uint32_t n = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_->physical_device(), surface_, &n, nullptr);
    std::vector<VkPresentModeKHR> modes(n);
    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_->physical_device(), surface_, &n, modes.data());
    for (const VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
        mode = m;
        break;
      }
  }
  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = count;
  info.imageFormat = format_.format;
  info.imageColorSpace = format_.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = mode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateSwapchainKHR(ctx_->device(), &info, nullptr, &created), "Vulkan: cannot create the swapchain");
  if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(ctx_->device(), swapchain_, nullptr);
  swapchain_ = created;

  std::uint32_t n = 0;
  vkGetSwapchainImagesKHR(ctx_->device(), swapchain_, &n, nullptr);
  images_.resize(n);
  vkGetSwapchainImagesKHR(ctx_->device(), swapchain_, &n, images_.data());
  for (VkImage image : images_) {
    VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    v.image = image;
    v.viewType = VK_IMAGE_VIEW_TYPE_2D;
    v.format = format_.format;
    v.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    VKBTF_VK_CHECK(vkCreateImageView(ctx_->device(), &v, nullptr, &view), "Vulkan: cannot create a swapchain view");
    views_.push_back(view);
  }
  gpu::ImageDesc depth;
  depth.width = extent_.width;
  depth.height = extent_.height;
  depth.format = kDepthFormat;
  depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  depth.debug_name = "viewer depth";
  depth_ = gpu::Image2D(*ctx_, depth);
}

}  // namespace vkbtf::viewer
