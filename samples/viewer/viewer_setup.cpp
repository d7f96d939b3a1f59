// The viewer's set-up (see viewer_setup.hpp): window, presenting device, surface, renderers,
// materials, meshes and frame slots.
#include "viewer_setup.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <string>

#include "app/material_file.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"
#include "io/mesh.hpp"
#include "swapchain.hpp"

namespace vkbtf::viewer {

VkSemaphore make_semaphore(const gpu::Context& ctx) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateSemaphore(ctx.device(), &info, nullptr, &s), "Vulkan: cannot create a semaphore");
  return s;
}

GLFWwindow* open_window(const ViewerOptions& o) {
  VKBTF_CHECK(glfwVulkanSupported() == GLFW_TRUE, "GLFW: no Vulkan loader with window-system support");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(int(o.width), int(o.height), "vkbtf-viewer", nullptr, nullptr);
  VKBTF_CHECK(window != nullptr, "GLFW: cannot create a window");
  return window;
}

std::unique_ptr<gpu::Context> open_presenting_device() {
  gpu::ContextOptions copt = gpu::ContextOptions::from_env();
  std::uint32_t n_ext = 0;
  const char** exts = glfwGetRequiredInstanceExtensions(&n_ext);
  VKBTF_CHECK(exts != nullptr, "GLFW: no Vulkan surface extensions for this window system");
  for (std::uint32_t i = 0; i < n_ext; ++i) copt.instance_extensions.emplace_back(exts[i]);
  copt.device_extensions.emplace_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  copt.queue_family_filter = [](VkInstance inst, VkPhysicalDevice pd, std::uint32_t family) {
    return glfwGetPhysicalDevicePresentationSupport(inst, pd, family) == GLFW_TRUE;
  };
  return gpu::Context::create(copt);
}

VkSurfaceKHR open_surface(const gpu::Context& ctx, GLFWwindow* window) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(glfwCreateWindowSurface(ctx.instance(), window, nullptr, &surface), "GLFW: cannot create a surface");
  VkBool32 can_present = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical_device(), ctx.queue_family_index(), surface, &can_present);
  VKBTF_CHECK(can_present, ctx.device_name() << ": the queue cannot present to this window");
  return surface;
}

VkExtent2D framebuffer_extent(GLFWwindow* window) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  return {std::uint32_t(w), std::uint32_t(h)};
}

render::RendererOptions renderer_options(const ViewerOptions& o, VkFormat color_format) {
  render::RendererOptions ropt;
  ropt.color_format = color_format;
  ropt.depth_format = Swapchain::kDepthFormat;
  ropt.frames_in_flight = o.frames_in_flight;
  ropt.draws_per_frame = 1;
  return ropt;
}

std::unique_ptr<render::DeferredRenderer> make_deferred(const gpu::Context& ctx, const ViewerOptions& o,
                                                        VkFormat color_format, VkExtent2D extent) {
  if (!o.deferred) return nullptr;
  render::DeferredOptions dopt;
  dopt.color_format = color_format;
  dopt.width = extent.width;
  dopt.height = extent.height;
  dopt.max_lights = render::kMaxDrawLights;
  dopt.frames_in_flight = o.frames_in_flight;
  dopt.draws_per_frame = 1;
  return std::make_unique<render::DeferredRenderer>(ctx, dopt);
}

std::vector<render::MaterialGpu> upload_materials(const gpu::Context& ctx, const ViewerOptions& o) {
  std::vector<render::MaterialGpu> materials;
  for (const std::string& m : o.materials) materials.push_back(app::upload_material(ctx, app::open_material_file(m)));
  return materials;
}

SceneMeshes upload_meshes(const gpu::Context& ctx, const ViewerOptions& o) {
  SceneMeshes meshes;
  const MeshMapping mapping = mesh_mapping_from_name(o.mapping);
  for (const std::string& m : o.meshes) {
    const Mesh loaded = load_mesh(m, {mapping});
    meshes.gpu.push_back(render::upload_mesh(ctx, loaded));
    meshes.bounds.push_back(render::mesh_bounds(loaded));
  }
  return meshes;
}

gpu::UniqueCommandPool make_command_pool(const gpu::Context& ctx) {
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = ctx.queue_family_index();
  VkCommandPool pool = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateCommandPool(ctx.device(), &pool_info, nullptr, &pool), "Vulkan: cannot create a command pool");
  return gpu::UniqueCommandPool(ctx.device(), pool);
}

std::vector<FrameSlot> make_frame_slots(const gpu::Context& ctx, VkCommandPool pool, std::uint32_t count) {
  std::vector<FrameSlot> slots(count);
  for (std::size_t s = 0; s < slots.size(); ++s) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VKBTF_VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &alloc, &slots[s].cmd), "Vulkan: cannot allocate");
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VKBTF_VK_CHECK(vkCreateFence(ctx.device(), &fence, nullptr, &slots[s].done), "Vulkan: cannot create a fence");
    slots[s].acquired = make_semaphore(ctx);
    slots[s].overlay = gpu::Buffer(ctx, kOverlayMaxBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUse::Upload,
                                   "viewer overlay " + std::to_string(s));
  }
  return slots;
}

}  // namespace vkbtf::viewer
