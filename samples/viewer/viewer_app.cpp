// The viewer's run loop (see viewer_app.hpp): window, device, swapchain, frames in flight, input.
#include "viewer_app.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

#include "app/material_file.hpp"
#include "compress/compressed_file.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/exit_codes.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"
#include "io/image_io.hpp"
#include "io/mesh.hpp"
#include "io/srgb.hpp"
#include "orbit_camera.hpp"
#include "render/deferred.hpp"
#include "render/environment.hpp"
#include "render/environment_lights.hpp"
#include "render/headless.hpp"
#include "render/renderer.hpp"
#include "swapchain.hpp"
#include "synth/tileset_file.hpp"
#include "render/framing.hpp"
#include "text_overlay.hpp"
#include "viewer_frame.hpp"

namespace vkbtf::viewer {

namespace {

constexpr std::uint32_t kOverlayScale = 3;
constexpr std::uint32_t kOverlayMaxBytes = 64 * 1024 * 4;

// What the GLFW callbacks change; read by the loop.
struct Input {
  OrbitState state;
  bool left = false, right = false, middle = false, shift = false;
  bool frame_requested = true;  // F, and on load: frame the shown mesh
  int height = 1;
  double x = 0, y = 0;
  bool resized = false;
  int material_step = 0, mesh_step = 0;
  double env_rotate = 0;    // [ and ]
  bool light_on = true;     // L
  std::string dropped_env;  // a file dropped on the window, loaded by the loop
};

Input& input_of(GLFWwindow* w) { return *static_cast<Input*>(glfwGetWindowUserPointer(w)); }

void install_callbacks(GLFWwindow* window) {
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { input_of(w).resized = true; });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    Input& in = input_of(w);
    if (button == GLFW_MOUSE_BUTTON_LEFT) in.left = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_RIGHT) in.right = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_MIDDLE) in.middle = action == GLFW_PRESS;
    in.shift = (mods & GLFW_MOD_SHIFT) != 0;
    glfwGetCursorPos(w, &in.x, &in.y);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    Input& in = input_of(w);
    if (in.middle || (in.left && in.shift)) in.state.pan(x - in.x, y - in.y, in.height);
    else if (in.left) in.state.orbit_camera(x - in.x, y - in.y);
    if (in.right) in.state.move_light(x - in.x, in.y - y);
    in.x = x;
    in.y = y;
  });
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0) input_of(w).dropped_env = paths[0];
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) { input_of(w).state.zoom(dy); });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    Input& in = input_of(w);
    switch (key) {
      case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
      case GLFW_KEY_LEFT: in.state.move_light(-15, 0); break;
      case GLFW_KEY_RIGHT: in.state.move_light(15, 0); break;
      case GLFW_KEY_UP: in.state.move_light(0, 15); break;
      case GLFW_KEY_DOWN: in.state.move_light(0, -15); break;
      case GLFW_KEY_M: ++in.material_step; break;
      case GLFW_KEY_N: ++in.mesh_step; break;
      case GLFW_KEY_B: in.state.paper_light_blend = !in.state.paper_light_blend; break;
      case GLFW_KEY_F: in.frame_requested = true; break;
      case GLFW_KEY_LEFT_BRACKET: in.env_rotate -= 15; break;
      case GLFW_KEY_RIGHT_BRACKET: in.env_rotate += 15; break;
      case GLFW_KEY_L: in.light_on = !in.light_on; break;
      case GLFW_KEY_EQUAL:
      case GLFW_KEY_KP_ADD: in.state.exposure += 0.5; break;
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT: in.state.exposure -= 0.5; break;
      default: break;
    }
  });
}

struct FrameSlot {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;
  VkSemaphore acquired = VK_NULL_HANDLE;
  gpu::Buffer overlay;
};

VkSemaphore make_semaphore(const gpu::Context& ctx) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateSemaphore(ctx.device(), &info, nullptr, &s), "Vulkan: cannot create a semaphore");
  return s;
}

// The readback of a swapchain image (8-bit RGBA or BGRA, sRGB-encoded or linear) as a PNG.
void write_screenshot(const std::string& path, const std::vector<std::uint8_t>& texels, VkExtent2D extent, bool bgra,
                      bool srgb) {
  Image image(static_cast<int>(extent.width), static_cast<int>(extent.height));
  for (std::size_t t = 0; t < image.texels(); ++t)
    for (int c = 0; c < 3; ++c) {
      const std::uint8_t code = texels[t * 4 + static_cast<std::size_t>(bgra ? 2 - c : c)];
      image.rgb[t * 3 + static_cast<std::size_t>(c)] = srgb ? srgb8_to_linear(code) : float(code) / 255.0f;
    }
  AtomicOutput out{std::filesystem::path(path)};
  write_png(out.temp_path(), image, 8, 6);
  out.commit();
}

std::string overlay_text(double frame_ms, double exposure, std::size_t material, std::size_t materials,
                         std::size_t mesh, std::size_t meshes) {
  char text[96];
  std::snprintf(text, sizeof text, "%.1f ms %.0f fps E%+.1f M%zu/%zu N%zu/%zu", frame_ms,
                frame_ms > 0 ? 1000.0 / frame_ms : 0.0, exposure, material + 1, materials, mesh + 1, meshes);
  return text;
}

}  // namespace

int run_viewer(const ViewerOptions& o) {
  // A bad map is refused before any window or device opens.
  // sky | studio at 512 × 256, or a map file; empty: no environment.
  const auto environment_of = [](const std::string& spec) {
    render::DrawEnvironment e;
    if (!spec.empty()) e.lights = render::environment_lights(render::environment_by_name_or_file(spec, 512), {});
    return e;
  };
  render::DrawEnvironment environment = environment_of(o.env);
  if (!o.env.empty()) std::printf("environment %s: %zu lights\n", o.env.c_str(), environment.lights.size());
  VKBTF_CHECK(glfwInit() == GLFW_TRUE, "GLFW: cannot initialise (is there a display? under Xvfb use xvfb-run)");
  struct GlfwSession {
    ~GlfwSession() { glfwTerminate(); }
  } glfw_session;
  VKBTF_CHECK(glfwVulkanSupported() == GLFW_TRUE, "GLFW: no Vulkan loader with window-system support");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(int(o.width), int(o.height), "vkbtf-viewer", nullptr, nullptr);
  VKBTF_CHECK(window != nullptr, "GLFW: cannot create a window");
  Input input;
  input.state.camera_azimuth = o.camera_azimuth;
  input.state.camera_elevation = o.camera_elevation;
  input.state.camera_distance = o.camera_distance;
  input.state.light_azimuth = o.light_azimuth;
  input.state.light_elevation = o.light_elevation;
  input.state.exposure = o.exposure;
  input.state.paper_light_blend = o.paper_light_blend;
  input.env_rotate = o.env_rotate;
  input.light_on = o.env.empty();
  glfwSetWindowUserPointer(window, &input);
  install_callbacks(window);

  gpu::ContextOptions copt = gpu::ContextOptions::from_env();
  std::uint32_t n_ext = 0;
  const char** exts = glfwGetRequiredInstanceExtensions(&n_ext);
  VKBTF_CHECK(exts != nullptr, "GLFW: no Vulkan surface extensions for this window system");
  for (std::uint32_t i = 0; i < n_ext; ++i) copt.instance_extensions.emplace_back(exts[i]);
  copt.device_extensions.emplace_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  copt.queue_family_filter = [](VkInstance inst, VkPhysicalDevice pd, std::uint32_t family) {
    return glfwGetPhysicalDevicePresentationSupport(inst, pd, family) == GLFW_TRUE;
  };
  std::unique_ptr<gpu::Context> ctx = gpu::Context::create(copt);
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(glfwCreateWindowSurface(ctx->instance(), window, nullptr, &surface), "GLFW: cannot create a surface");
  VkBool32 can_present = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(ctx->physical_device(), ctx->queue_family_index(), surface, &can_present);
  VKBTF_CHECK(can_present, ctx->device_name() << ": the queue cannot present to this window");
  std::size_t validation_count = 0;
  {
    const VkSurfaceFormatKHR format = Swapchain::choose_format(*ctx, surface);
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    Swapchain swapchain(*ctx, surface, format, std::uint32_t(fb_w), std::uint32_t(fb_h), o.vsync);

    render::RendererOptions ropt;
    ropt.color_format = format.format;
    ropt.depth_format = Swapchain::kDepthFormat;
    ropt.frames_in_flight = o.frames_in_flight;
    ropt.draws_per_frame = 1;
    render::Renderer renderer(*ctx, ropt);
    // The deferred renderer's G-buffer has the swapchain's size: rebuilt with it.
    std::unique_ptr<render::DeferredRenderer> deferred;
    auto make_deferred = [&] {
      deferred.reset();
      if (!o.deferred) return;
      render::DeferredOptions dopt;
      dopt.color_format = format.format;
      dopt.width = swapchain.extent().width;
      dopt.height = swapchain.extent().height;
      dopt.max_lights = render::kMaxDrawLights;
      dopt.frames_in_flight = o.frames_in_flight;
      dopt.draws_per_frame = 1;
      deferred = std::make_unique<render::DeferredRenderer>(*ctx, dopt);
    };
    make_deferred();
    std::vector<render::MaterialGpu> materials;
    for (const std::string& m : o.materials)
      materials.push_back(app::upload_material(*ctx, app::open_material_file(m)));
    std::vector<render::MeshGpu> meshes;
    std::vector<render::SceneBounds> bounds;
    const MeshMapping mapping = mesh_mapping_from_name(o.mapping);
    for (const std::string& m : o.meshes) {
      const Mesh loaded = load_mesh(m, {mapping});
      meshes.push_back(render::upload_mesh(*ctx, loaded));
      bounds.push_back(render::mesh_bounds(loaded));
    }

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = ctx->queue_family_index();
    VkCommandPool pool_handle = VK_NULL_HANDLE;
    VKBTF_VK_CHECK(vkCreateCommandPool(ctx->device(), &pool_info, nullptr, &pool_handle),
                   "Vulkan: cannot create a command pool");
    const gpu::UniqueCommandPool pool(ctx->device(), pool_handle);
    std::vector<FrameSlot> slots(o.frames_in_flight);
    for (std::size_t s = 0; s < slots.size(); ++s) {
      VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      alloc.commandPool = pool.get();
      alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      alloc.commandBufferCount = 1;
      VKBTF_VK_CHECK(vkAllocateCommandBuffers(ctx->device(), &alloc, &slots[s].cmd), "Vulkan: cannot allocate");
      VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
      VKBTF_VK_CHECK(vkCreateFence(ctx->device(), &fence, nullptr, &slots[s].done), "Vulkan: cannot create a fence");
      slots[s].acquired = make_semaphore(*ctx);
      slots[s].overlay = gpu::Buffer(*ctx, kOverlayMaxBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUse::Upload,
                                     "viewer overlay " + std::to_string(s));
    }
    std::vector<VkSemaphore> presentable;  // one per swapchain image: signalled by the frame, waited by present
    auto make_present_semaphores = [&] {
      for (VkSemaphore s : presentable) vkDestroySemaphore(ctx->device(), s, nullptr);
      presentable.clear();
      for (std::uint32_t i = 0; i < swapchain.image_count(); ++i) presentable.push_back(make_semaphore(*ctx));
    };
    make_present_semaphores();
    gpu::Buffer screenshot;
    VkExtent2D screenshot_extent{};

    auto rebuild = [&] {
      int w = 0, h = 0;
      glfwGetFramebufferSize(window, &w, &h);
      while ((w == 0 || h == 0) && !glfwWindowShouldClose(window)) {
        glfwWaitEvents();
        glfwGetFramebufferSize(window, &w, &h);
      }
      swapchain.recreate(std::uint32_t(w), std::uint32_t(h));  // waits for the device to be idle
      make_present_semaphores();
      make_deferred();
      input.resized = false;
    };

    double smoothed_ms = 0;
    auto last = std::chrono::steady_clock::now();
    std::uint64_t frame = 0, cycled_at = 0;
    std::size_t shown_material = materials.size(), shown_mesh = meshes.size();
    while (!glfwWindowShouldClose(window) && (o.frames == 0 || frame < o.frames)) {
      glfwPollEvents();
      if (input.resized) rebuild();
      if (o.resize_width != 0 && frame == o.frames / 2)
        glfwSetWindowSize(window, int(o.resize_width), int(o.resize_height));
      if (o.cycle != 0 && frame != 0 && frame % o.cycle == 0 && cycled_at != frame) {
        cycled_at = frame;
        ++input.material_step;
        ++input.mesh_step;
      }
      if (!input.dropped_env.empty()) {  // a bad map leaves the old environment, with its error
        const std::string dropped = std::exchange(input.dropped_env, std::string());
        try {
          environment = environment_of(dropped);
          input.light_on = false;
          std::printf("environment %s: %zu lights\n", dropped.c_str(), environment.lights.size());
        } catch (const Error& e) {
          std::fprintf(stderr, "vkbtf-viewer: %s\n", e.what());
        }
      }
      const std::size_t material = std::size_t(input.material_step) % materials.size();
      const std::size_t mesh = std::size_t(input.mesh_step) % meshes.size();
      if (material != shown_material || mesh != shown_mesh) {
        const std::string title = "vkbtf-viewer: " + o.materials[material] + " on " + o.meshes[mesh];
        glfwSetWindowTitle(window, title.c_str());
        if (mesh != shown_mesh) input.frame_requested = true;
        shown_material = material;
        shown_mesh = mesh;
      }
      FrameSlot& slot = slots[frame % slots.size()];
      VKBTF_VK_CHECK(vkWaitForFences(ctx->device(), 1, &slot.done, VK_TRUE, UINT64_MAX), "Vulkan: waiting for a frame");
      std::uint32_t image = 0;
      const VkResult acquired =
          vkAcquireNextImageKHR(ctx->device(), swapchain.handle(), UINT64_MAX, slot.acquired, VK_NULL_HANDLE, &image);
      if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        rebuild();
        continue;
      }
      VKBTF_CHECK(acquired == VK_SUCCESS || acquired == VK_SUBOPTIMAL_KHR, "Vulkan: cannot acquire a swapchain image");
      VKBTF_VK_CHECK(vkResetFences(ctx->device(), 1, &slot.done), "Vulkan: cannot reset a fence");
      renderer.begin_frame(std::uint32_t(frame % slots.size()));
      if (deferred) deferred->begin_frame(std::uint32_t(frame % slots.size()));

      const VkExtent2D extent = swapchain.extent();
      const auto now = std::chrono::steady_clock::now();
      const double ms = std::chrono::duration<double, std::milli>(now - last).count();
      last = now;
      smoothed_ms = frame == 0 ? 0.0 : (smoothed_ms == 0 ? ms : 0.9 * smoothed_ms + 0.1 * ms);
      const std::string line =
          overlay_text(smoothed_ms, input.state.exposure, material, materials.size(), mesh, meshes.size());
      OverlayCopy overlay;
      for (std::uint32_t scale = kOverlayScale; scale >= 1 && overlay.texels == nullptr; --scale) {
        const TextBitmap text = rasterize_text(line, scale);  // the largest scale that fits the window
        if (text.rgba.size() <= kOverlayMaxBytes && text.width + 8 <= extent.width &&
            text.height + 8 <= extent.height) {
          slot.overlay.write(text.rgba.data(), text.rgba.size());
          overlay = {&slot.overlay, text.width, text.height};
        }
      }
      const bool last_frame = o.frames != 0 && frame + 1 == o.frames && !o.screenshot.empty();
      if (last_frame) {
        screenshot = gpu::Buffer(*ctx, VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 gpu::MemoryUse::Readback, "viewer screenshot");
        screenshot_extent = extent;
      }

      input.height = static_cast<int>(extent.height);
      if (input.frame_requested) {
        const glm::dvec3 c = bounds[mesh].center();
        const double centre[3] = {c.x, c.y, c.z};
        input.state.frame(centre, bounds[mesh].radius(),
                          render::framing_distance(bounds[mesh], 40.0, double(extent.width) / double(extent.height)));
        input.frame_requested = false;
      }
      render::CameraParams camera;
      camera.azimuth_deg = input.state.camera_azimuth;
      camera.elevation_deg = input.state.camera_elevation;
      camera.distance = input.state.camera_distance;
      camera.target = glm::dvec3(input.state.target[0], input.state.target[1], input.state.target[2]);
      render::fit_clip_planes(camera, bounds[mesh]);
      const render::CameraMatrices cam = render::camera_matrices(camera, extent.width, extent.height);
      render::DrawParams params;
      params.view_projection = cam.view_projection;
      params.camera_position = cam.position;
      const float radiance = static_cast<float>(o.light_intensity * std::exp2(input.state.exposure));
      if (input.light_on || environment.lights.empty())  // a draw needs some light
        params.lights = {render::Light{
            render::LightType::Directional,
            render::direction_from_azimuth_elevation(input.state.light_azimuth, input.state.light_elevation),
            glm::vec3(radiance)}};
      params.environment = environment;
      params.environment.rotate_deg = input.env_rotate;
      params.environment.intensity = o.env_intensity * std::exp2(input.state.exposure);
      params.uv_scale = static_cast<float>(o.uv_scale);
      params.uv_rotate_deg = static_cast<float>(o.uv_rotate);
      params.light_blend = input.state.paper_light_blend ? render::LightBlend::Paper : render::LightBlend::Cosine;

      VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
      VKBTF_VK_CHECK(vkResetCommandBuffer(slot.cmd, 0), "Vulkan: cannot reset a command buffer");
      VKBTF_VK_CHECK(vkBeginCommandBuffer(slot.cmd, &begin), "Vulkan: cannot begin a command buffer");
      FrameTargets targets{swapchain.image(image), swapchain.view(image), swapchain.depth().handle(),
                           swapchain.depth().view(), extent};
      record_frame(slot.cmd, targets, overlay, last_frame ? &screenshot : nullptr, [&](VkCommandBuffer cmd) {
        if (deferred) {
          deferred->begin_geometry(cmd);
          deferred->draw_mesh(cmd, materials[material], meshes[mesh], params);
          deferred->end_geometry(cmd);
          const std::array<float, 4> clear{kBackground.float32[0], kBackground.float32[1], kBackground.float32[2],
                                           kBackground.float32[3]};
          deferred->resolve(cmd, targets.color_view, &clear);
        } else {
          record_forward_pass(cmd, targets, [&](VkCommandBuffer c) {
            renderer.draw_mesh(c, materials[material], meshes[mesh], params);
          });
        }
      });
      VKBTF_VK_CHECK(vkEndCommandBuffer(slot.cmd), "Vulkan: cannot record a frame");

      VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
      wait.semaphore = slot.acquired;
      wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
      VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
      signal.semaphore = presentable[image];
      signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
      VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
      cmd_info.commandBuffer = slot.cmd;
      VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
      submit.waitSemaphoreInfoCount = 1;
      submit.pWaitSemaphoreInfos = &wait;
      submit.commandBufferInfoCount = 1;
      submit.pCommandBufferInfos = &cmd_info;
      submit.signalSemaphoreInfoCount = 1;
      submit.pSignalSemaphoreInfos = &signal;
      VKBTF_VK_CHECK(vkQueueSubmit2(ctx->queue(), 1, &submit, slot.done), "Vulkan: frame submission failed");

      VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
      present.waitSemaphoreCount = 1;
      present.pWaitSemaphores = &presentable[image];
      present.swapchainCount = 1;
      const VkSwapchainKHR sc = swapchain.handle();
      present.pSwapchains = &sc;
      present.pImageIndices = &image;
      const VkResult presented = vkQueuePresentKHR(ctx->queue(), &present);
      ++frame;
      if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || input.resized) {
        rebuild();
      } else {
        VKBTF_CHECK(presented == VK_SUCCESS, "Vulkan: presentation failed (" << presented << ")");
      }
    }
    vkDeviceWaitIdle(ctx->device());
    if (!o.screenshot.empty() && screenshot.handle() != VK_NULL_HANDLE) {
      std::vector<std::uint8_t> texels(std::size_t(screenshot_extent.width) * screenshot_extent.height * 4);
      screenshot.read(texels.data(), texels.size());
      write_screenshot(o.screenshot, texels, screenshot_extent, swapchain.is_bgra(), swapchain.is_srgb());
      std::printf("%s: %u x %u\n", o.screenshot.c_str(), screenshot_extent.width, screenshot_extent.height);
    }
    std::printf("frames: %llu, last frame time %.2f ms\n", static_cast<unsigned long long>(frame), smoothed_ms);
    for (VkSemaphore s : presentable) vkDestroySemaphore(ctx->device(), s, nullptr);
    for (FrameSlot& s : slots) {
      vkDestroySemaphore(ctx->device(), s.acquired, nullptr);
      vkDestroyFence(ctx->device(), s.done, nullptr);
    }
  }
  vkDestroySurfaceKHR(ctx->instance(), surface, nullptr);
  validation_count = ctx->validation_message_count();
  const bool validation = ctx->validation_enabled();
  ctx.reset();
  glfwDestroyWindow(window);
  if (validation) std::printf("validation messages: %zu\n", validation_count);
  return validation && validation_count > 0 ? kExitValidation : kExitOk;
}

}  // namespace vkbtf::viewer
