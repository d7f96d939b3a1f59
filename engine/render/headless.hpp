// Headless rendering into an offscreen RGBA32F (+ D32) target on the engine's own context: the
// renderer as `vkbtf render` and the tests use it, one submission per image, linear HDR out.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "btf/directions.hpp"
#include "core/image.hpp"
#include "render/deferred.hpp"
#include "render/renderer.hpp"

namespace vkbtf::render {

// A camera at `distance` from `target` in the direction (azimuth, elevation) (AZ 0 from +X, 90 from
// −Z, 270 from +Z: the glTF front; elevation up from the horizontal), +Y up, looking at the target.
struct CameraParams {
  double azimuth_deg = 30.0, elevation_deg = 35.0, distance = 4.0;
  double fov_y_deg = 40.0;
  bool orthographic = false;
  double ortho_half_height = 1.0;  // world units from the centre to the top edge (orthographic)
  glm::dvec3 target{0.0};
  // Clip planes in world units from the camera; 0: 0.01 · distance and 10 · distance
  // (render/framing.hpp fits them to the scene's bounds).
  double near_plane = 0.0, far_plane = 0.0;
};

struct SceneParams {
  std::uint32_t width = 128, height = 128;
  CameraParams camera;
  std::vector<Light> lights;
  DrawEnvironment environment;  // DrawParams::environment: its lights in the same pass
  float uv_scale = 1.0f, uv_rotate_deg = 0.0f;
  LightBlend light_blend = LightBlend::Cosine;
  std::array<float, 4> background{0.0f, 0.0f, 0.0f, 1.0f};
  VkPipelineCache pipeline_cache = VK_NULL_HANDLE;  // optional, for the renderer's pipelines
  bool nearest_mip_level = false;                   // RendererOptions::nearest_mip_level
  // The BTF shader's path: Deferred (default: a G-buffer pass, then the shading once per covered
  // pixel, render/deferred.hpp) or Forward (shaded while rasterising, render/renderer.hpp, the
  // path a host embeds). Same image; the deferred resolve always uses the stored mip level.
  enum class Shading { Deferred, Forward } shading = Shading::Deferred;
};

// Camera position and world → Vulkan clip matrix (looking at the target; straight up or down
// the up vector is −Z so the image top is towards −Z).
struct CameraMatrices {
  glm::vec3 position;
  glm::mat4 view_projection;
};
[[nodiscard]] CameraMatrices camera_matrices(const CameraParams& camera, std::uint32_t width, std::uint32_t height);

// GPU time of the last render's pass, when the queue has timestamps (else negative).
struct RenderTiming {
  double gpu_ms = -1.0;
};

// The mesh rendered with the BTF shader, all lights in one pass; linear radiance, row 0 at the
// top. vkbtf::Error for a size of 0 or beyond maxImageDimension2D, no light or more than
// VKBTF_RENDER_MAX_LIGHTS (the environment's included), or a mesh without tangents.
[[nodiscard]] Image render_mesh_image(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                      const SceneParams& scene, RenderTiming* timing = nullptr);
// The material's texel grid at a forced local view direction (θ, φ in degrees) under lights
// given in the tangent frame (Light::vector local; directional: the local direction towards the
// light), all in one draw; no light gives 0. vkbtf::Error for more than VKBTF_RENDER_MAX_LIGHTS.
[[nodiscard]] Image render_texture_space_image(const gpu::Context& ctx, const MaterialGpu& material,
                                               const Direction& view, std::span<const Light> local_lights,
                                               LightBlend blend = LightBlend::Cosine);
// One white directional light of `intensity` at local direction `light`.
[[nodiscard]] Image render_texture_space_image(const gpu::Context& ctx, const MaterialGpu& material,
                                               const Direction& view, const Direction& light, float intensity = 1.0f,
                                               LightBlend blend = LightBlend::Cosine);

// Btf: the material's shader (scene.shading: deferred or forward); Plain: one fetch + Lambert
// (the benchmark's baseline, forward).
enum class MeshShader { Btf, Plain };
// Frame times of rendering the scene repeatedly (one submission and wait per frame, after
// `warmup` untimed frames): wall-clock milliseconds per frame and the pass's GPU milliseconds
// (timestamps; negative when the queue has none), both averaged.
// cpu_ms: the process's CPU time per frame, all threads (on a CPU device such as lavapipe, the
// work of its rasteriser threads; unlike wall-clock and timestamp times, it does not grow when
// other programs share the cores).
// Deferred shading also times its two passes: geometry_gpu_ms (the G-buffer) and resolve_gpu_ms.
struct FrameTiming {
  double wall_ms = 0, gpu_ms = -1.0, cpu_ms = 0;
  double geometry_gpu_ms = -1.0, resolve_gpu_ms = -1.0;
  int frames = 0;
};
// `profile` (deferred Btf only): the resolve cut after a part (DeferredOptions::Profile).
[[nodiscard]] FrameTiming time_mesh_frames(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                           const SceneParams& scene, MeshShader shader, int warmup, int frames,
                                           DeferredOptions::Profile profile = DeferredOptions::Profile::Full);

}  // namespace vkbtf::render
