// The viewer's run loop (see viewer_app.hpp): window, device, swapchain, frames in flight, the
// per-frame draw.
#include "viewer_app.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/exit_codes.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"
#include "io/image_io.hpp"
#include "io/srgb.hpp"
#include "render/deferred.hpp"
#include "render/environment.hpp"
#include "render/environment_lights.hpp"
#include "render/framing.hpp"
#include "render/headless.hpp"
#include "render/renderer.hpp"
#include "swapchain.hpp"
#include "text_overlay.hpp"
#include "viewer_frame.hpp"
#include "viewer_input.hpp"
#include "viewer_setup.hpp"

namespace vkbtf::viewer {

namespace {

constexpr std::uint32_t kOverlayScale = 3;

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

// sky | studio at 512 × 256, or a map file; empty: no environment.
render::DrawEnvironment environment_of(const std::string& spec) {
  render::DrawEnvironment e;
  if (!spec.empty()) e.lights = render::environment_lights(render::environment_by_name_or_file(spec, 512), {});
  return e;
}

// glfwTerminate at the end of the run (it also destroys a window an error left open).
struct GlfwSession {
  GlfwSession() {
    VKBTF_CHECK(glfwInit() == GLFW_TRUE, "GLFW: cannot initialise (is there a display? under Xvfb use xvfb-run)");
  }
  ~GlfwSession() { glfwTerminate(); }
  GlfwSession(const GlfwSession&) = delete;
  GlfwSession& operator=(const GlfwSession&) = delete;
};

// The swapchain, the renderers, the materials and meshes, the frame slots, and the frame loop.
class ViewerSession {
 public:
  ViewerSession(const ViewerOptions& o, const gpu::Context& ctx, VkSurfaceKHR surface, GLFWwindow* window, Input& input,
                render::DrawEnvironment environment)
      : o_(o),
        ctx_(ctx),
        window_(window),
        input_(input),
        environment_(std::move(environment)),
        format_(Swapchain::choose_format(ctx, surface)),
        swapchain_(ctx, surface, format_, framebuffer_extent(window).width, framebuffer_extent(window).height, o.vsync),
        renderer_(ctx, renderer_options(o, format_.format)),
        deferred_(make_deferred(ctx, o, format_.format, swapchain_.extent())),
        materials_(upload_materials(ctx, o)),
        meshes_(upload_meshes(ctx, o)),
        pool_(make_command_pool(ctx)),
        slots_(make_frame_slots(ctx, pool_.get(), o.frames_in_flight)),
        shown_material_(materials_.size()),
        shown_mesh_(meshes_.gpu.size()) {
    make_present_semaphores();
  }
  ~ViewerSession();
  ViewerSession(const ViewerSession&) = delete;
  ViewerSession& operator=(const ViewerSession&) = delete;

  // Frames until the window closes or --frames are drawn, then the screenshot and the frame count.
  void run();

 private:
  void make_present_semaphores();
  void rebuild();
  void apply_input();
  void draw_frame();
  OverlayCopy write_overlay(FrameSlot& slot, VkExtent2D extent);
  render::DrawParams draw_params(VkExtent2D extent);
  void record(FrameSlot& slot, std::uint32_t image, const OverlayCopy& overlay, const render::DrawParams& params,
              bool last_frame);
  void submit_and_present(FrameSlot& slot, std::uint32_t image);
  void finish();

  const ViewerOptions& o_;
  const gpu::Context& ctx_;
  GLFWwindow* window_;
  Input& input_;
  render::DrawEnvironment environment_;
  VkSurfaceFormatKHR format_;
  Swapchain swapchain_;
  render::Renderer renderer_;
  std::unique_ptr<render::DeferredRenderer> deferred_;
  std::vector<render::MaterialGpu> materials_;
  SceneMeshes meshes_;
  gpu::UniqueCommandPool pool_;
  std::vector<FrameSlot> slots_;
  std::vector<VkSemaphore> presentable_;  // one per swapchain image: signalled by the frame, waited by present
  gpu::Buffer screenshot_;
  VkExtent2D screenshot_extent_{};
  double smoothed_ms_ = 0;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::uint64_t frame_ = 0, cycled_at_ = 0;
  std::size_t shown_material_, shown_mesh_;
  std::size_t material_ = 0, mesh_ = 0;  // the pair this frame draws
};

ViewerSession::~ViewerSession() {
  vkDeviceWaitIdle(ctx_.device());
  for (VkSemaphore s : presentable_) vkDestroySemaphore(ctx_.device(), s, nullptr);
  for (FrameSlot& s : slots_) {
    vkDestroySemaphore(ctx_.device(), s.acquired, nullptr);
    vkDestroyFence(ctx_.device(), s.done, nullptr);
  }
}

void ViewerSession::make_present_semaphores() {
  for (VkSemaphore s : presentable_) vkDestroySemaphore(ctx_.device(), s, nullptr);
  presentable_.clear();
  for (std::uint32_t i = 0; i < swapchain_.image_count(); ++i) presentable_.push_back(make_semaphore(ctx_));
}

void ViewerSession::rebuild() {
  VkExtent2D size = framebuffer_extent(window_);
  while ((size.width == 0 || size.height == 0) && !glfwWindowShouldClose(window_)) {
    glfwWaitEvents();
    size = framebuffer_extent(window_);
  }
  swapchain_.recreate(size.width, size.height);  // waits for the device to be idle
  make_present_semaphores();
  deferred_.reset();
  deferred_ = make_deferred(ctx_, o_, format_.format, swapchain_.extent());
  input_.resized = false;
}

void ViewerSession::run() {
  while (!glfwWindowShouldClose(window_) && (o_.frames == 0 || frame_ < o_.frames)) {
    glfwPollEvents();
    apply_input();
    draw_frame();
  }
  finish();
}

// Resizes, the scripted resize and cycling, a dropped map, and the material and mesh to draw.
void ViewerSession::apply_input() {
  if (input_.resized) rebuild();
  if (o_.resize_width != 0 && frame_ == o_.frames / 2)
    glfwSetWindowSize(window_, int(o_.resize_width), int(o_.resize_height));
  if (o_.cycle != 0 && frame_ != 0 && frame_ % o_.cycle == 0 && cycled_at_ != frame_) {
    cycled_at_ = frame_;
    ++input_.material_step;
    ++input_.mesh_step;
  }
  if (!input_.dropped_env.empty()) {  // a bad map leaves the old environment, with its error
    const std::string dropped = std::exchange(input_.dropped_env, std::string());
    try {
      environment_ = environment_of(dropped);
      input_.light_on = false;
      std::printf("environment %s: %zu lights\n", dropped.c_str(), environment_.lights.size());
    } catch (const Error& e) {
      std::fprintf(stderr, "vkbtf-viewer: %s\n", e.what());
    }
  }
  material_ = std::size_t(input_.material_step) % materials_.size();
  mesh_ = std::size_t(input_.mesh_step) % meshes_.gpu.size();
  if (material_ != shown_material_ || mesh_ != shown_mesh_) {
    const std::string title = "vkbtf-viewer: " + o_.materials[material_] + " on " + o_.meshes[mesh_];
    glfwSetWindowTitle(window_, title.c_str());
    if (mesh_ != shown_mesh_) input_.frame_requested = true;
    shown_material_ = material_;
    shown_mesh_ = mesh_;
  }
}

void ViewerSession::draw_frame() {
  FrameSlot& slot = slots_[frame_ % slots_.size()];
  VKBTF_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &slot.done, VK_TRUE, UINT64_MAX), "Vulkan: waiting for a frame");
  std::uint32_t image = 0;
  const VkResult acquired =
      vkAcquireNextImageKHR(ctx_.device(), swapchain_.handle(), UINT64_MAX, slot.acquired, VK_NULL_HANDLE, &image);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    rebuild();
    return;
  }
  VKBTF_CHECK(acquired == VK_SUCCESS || acquired == VK_SUBOPTIMAL_KHR, "Vulkan: cannot acquire a swapchain image");
  VKBTF_VK_CHECK(vkResetFences(ctx_.device(), 1, &slot.done), "Vulkan: cannot reset a fence");
  renderer_.begin_frame(std::uint32_t(frame_ % slots_.size()));
  if (deferred_) deferred_->begin_frame(std::uint32_t(frame_ % slots_.size()));

  const VkExtent2D extent = swapchain_.extent();
  const OverlayCopy overlay = write_overlay(slot, extent);
  const bool last_frame = o_.frames != 0 && frame_ + 1 == o_.frames && !o_.screenshot.empty();
  if (last_frame) {
    screenshot_ = gpu::Buffer(ctx_, VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              gpu::MemoryUse::Readback, "viewer screenshot");
    screenshot_extent_ = extent;
  }
  const render::DrawParams params = draw_params(extent);
  record(slot, image, overlay, params, last_frame);
  submit_and_present(slot, image);
}

// The frame time (smoothed) and the shown pair, at the largest scale that fits the window.
OverlayCopy ViewerSession::write_overlay(FrameSlot& slot, VkExtent2D extent) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
  last_ = now;
  smoothed_ms_ = frame_ == 0 ? 0.0 : (smoothed_ms_ == 0 ? ms : 0.9 * smoothed_ms_ + 0.1 * ms);
  const std::string line =
      overlay_text(smoothed_ms_, input_.state.exposure, material_, materials_.size(), mesh_, meshes_.gpu.size());
  OverlayCopy overlay;
  for (std::uint32_t scale = kOverlayScale; scale >= 1 && overlay.texels == nullptr; --scale) {
    const TextBitmap text = rasterize_text(line, scale);
    if (text.rgba.size() <= kOverlayMaxBytes && text.width + 8 <= extent.width && text.height + 8 <= extent.height) {
      slot.overlay.write(text.rgba.data(), text.rgba.size());
      overlay = {&slot.overlay, text.width, text.height};
    }
  }
  return overlay;
}

// The camera (framing the mesh when asked), the light or the environment, the texture mapping.
render::DrawParams ViewerSession::draw_params(VkExtent2D extent) {
  const render::SceneBounds& bounds = meshes_.bounds[mesh_];
  input_.height = static_cast<int>(extent.height);
  if (input_.frame_requested) {
    const glm::dvec3 c = bounds.center();
    const double centre[3] = {c.x, c.y, c.z};
    input_.state.frame(centre, bounds.radius(),
                       render::framing_distance(bounds, 40.0, double(extent.width) / double(extent.height)));
    input_.frame_requested = false;
  }
  render::CameraParams camera;
  camera.azimuth_deg = input_.state.camera_azimuth;
  camera.elevation_deg = input_.state.camera_elevation;
  camera.distance = input_.state.camera_distance;
  camera.target = glm::dvec3(input_.state.target[0], input_.state.target[1], input_.state.target[2]);
  render::fit_clip_planes(camera, bounds);
  const render::CameraMatrices cam = render::camera_matrices(camera, extent.width, extent.height);
  render::DrawParams params;
  params.view_projection = cam.view_projection;
  params.camera_position = cam.position;
  const float radiance = static_cast<float>(o_.light_intensity * std::exp2(input_.state.exposure));
  if (input_.light_on || environment_.lights.empty())  // a draw needs some light
    params.lights = {render::Light{
        render::LightType::Directional,
        render::direction_from_azimuth_elevation(input_.state.light_azimuth, input_.state.light_elevation),
        glm::vec3(radiance)}};
  params.environment = environment_;
  params.environment.rotate_deg = input_.env_rotate;
  params.environment.intensity = o_.env_intensity * std::exp2(input_.state.exposure);
  params.uv_scale = static_cast<float>(o_.uv_scale);
  params.uv_rotate_deg = static_cast<float>(o_.uv_rotate);
  params.light_blend = input_.state.paper_light_blend ? render::LightBlend::Paper : render::LightBlend::Cosine;
  return params;
}

void ViewerSession::record(FrameSlot& slot, std::uint32_t image, const OverlayCopy& overlay,
                           const render::DrawParams& params, bool last_frame) {
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VKBTF_VK_CHECK(vkResetCommandBuffer(slot.cmd, 0), "Vulkan: cannot reset a command buffer");
  VKBTF_VK_CHECK(vkBeginCommandBuffer(slot.cmd, &begin), "Vulkan: cannot begin a command buffer");
  const FrameTargets targets{swapchain_.image(image), swapchain_.view(image), swapchain_.depth().handle(),
                             swapchain_.depth().view(), swapchain_.extent()};
  const render::MaterialGpu& material = materials_[material_];
  const render::MeshGpu& mesh = meshes_.gpu[mesh_];
  record_frame(slot.cmd, targets, overlay, last_frame ? &screenshot_ : nullptr, [&](VkCommandBuffer cmd) {
    if (deferred_) {
      deferred_->begin_geometry(cmd);
      deferred_->draw_mesh(cmd, material, mesh, params);
      deferred_->end_geometry(cmd);
      const std::array<float, 4> clear{kBackground.float32[0], kBackground.float32[1], kBackground.float32[2],
                                       kBackground.float32[3]};
      deferred_->resolve(cmd, targets.color_view, &clear);
    } else {
      record_forward_pass(cmd, targets, [&](VkCommandBuffer c) { renderer_.draw_mesh(c, material, mesh, params); });
    }
  });
  VKBTF_VK_CHECK(vkEndCommandBuffer(slot.cmd), "Vulkan: cannot record a frame");
}

void ViewerSession::submit_and_present(FrameSlot& slot, std::uint32_t image) {
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = slot.acquired;
  wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = presentable_[image];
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
  VKBTF_VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &submit, slot.done), "Vulkan: frame submission failed");

  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &presentable_[image];
  present.swapchainCount = 1;
  const VkSwapchainKHR sc = swapchain_.handle();
  present.pSwapchains = &sc;
  present.pImageIndices = &image;
  const VkResult presented = vkQueuePresentKHR(ctx_.queue(), &present);
  ++frame_;
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || input_.resized) {
    rebuild();
  } else {
    VKBTF_CHECK(presented == VK_SUCCESS, "Vulkan: presentation failed (" << presented << ")");
  }
}

void ViewerSession::finish() {
  vkDeviceWaitIdle(ctx_.device());
  if (!o_.screenshot.empty() && screenshot_.handle() != VK_NULL_HANDLE) {
    std::vector<std::uint8_t> texels(std::size_t(screenshot_extent_.width) * screenshot_extent_.height * 4);
    screenshot_.read(texels.data(), texels.size());
    write_screenshot(o_.screenshot, texels, screenshot_extent_, swapchain_.is_bgra(), swapchain_.is_srgb());
    std::printf("%s: %u x %u\n", o_.screenshot.c_str(), screenshot_extent_.width, screenshot_extent_.height);
  }
  std::printf("frames: %llu, last frame time %.2f ms\n", static_cast<unsigned long long>(frame_), smoothed_ms_);
}

}  // namespace

int run_viewer(const ViewerOptions& o) {
  // A bad map is refused before any window or device opens.
  render::DrawEnvironment environment = environment_of(o.env);
  if (!o.env.empty()) std::printf("environment %s: %zu lights\n", o.env.c_str(), environment.lights.size());
  const GlfwSession glfw_session;
  GLFWwindow* window = open_window(o);
  Input input = initial_input(o);
  install_callbacks(window, input);
  std::unique_ptr<gpu::Context> ctx = open_presenting_device();
  const VkSurfaceKHR surface = open_surface(*ctx, window);
  {
    ViewerSession session(o, *ctx, surface, window, input, std::move(environment));
    session.run();
  }
  vkDestroySurfaceKHR(ctx->instance(), surface, nullptr);
  const std::size_t validation_count = ctx->validation_message_count();
  const bool validation = ctx->validation_enabled();
  ctx.reset();
  glfwDestroyWindow(window);
  if (validation) std::printf("validation messages: %zu\n", validation_count);
  return validation && validation_count > 0 ? kExitValidation : kExitOk;
}

}  // namespace vkbtf::viewer
