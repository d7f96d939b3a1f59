// The viewer's run loop: a GLFW window, the engine's Context with the window-system extensions,
// the swapchain, frames in flight (a fence, an acquire semaphore and a command buffer per frame
// slot; a present semaphore per swapchain image), the BTF renderer recording into the viewer's
// command buffers, input, the frame-time overlay and screenshots.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace vkbtf::viewer {

struct ViewerOptions {
  std::vector<std::string> materials;                 // compressed BTF or tile-set files; M cycles
  std::vector<std::string> meshes{"builtin:sphere"};  // N cycles
  std::string mapping = "auto";                       // auto | uv | triplanar (io/mesh.hpp MeshMapping)
  std::uint32_t width = 960, height = 640;
  double camera_azimuth = 30, camera_elevation = 30, camera_distance = 3.5;
  double light_azimuth = 40, light_elevation = 50, light_intensity = 1.0;
  double exposure = 0;
  double uv_scale = 1.0;
  double uv_rotate = 0;
  std::uint64_t frames = 0;  // 0: until the window closes
  std::uint64_t cycle = 0;   // every `cycle` frames, the next material and mesh (0: only by keys)
  std::string screenshot;    // PNG of the last frame (with --frames)
  std::uint32_t resize_width = 0, resize_height = 0;  // resize the window to this at frame `frames / 2` (tests)
  bool vsync = true;
  std::uint32_t frames_in_flight = 2;
  bool paper_light_blend = false;  // the initial render::LightBlend (B toggles)
  // An environment (sky | studio | an .exr or .hdr file; a file dropped on the window replaces it),
  // turned by env_rotate degrees about up ([ and ] turn it by 15°), scaled by env_intensity. With
  // an environment the directional light starts off (L toggles it).
  std::string env;
  double env_rotate = 0, env_intensity = 1;
  bool deferred = true;  // render::DeferredRenderer (G-buffer + resolve) or the forward render::Renderer
};

// Returns the process exit code: 0, or 3 when validation was on and reported messages.
int run_viewer(const ViewerOptions& options);

}  // namespace vkbtf::viewer
