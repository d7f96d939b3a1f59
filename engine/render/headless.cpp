// Headless rendering: an offscreen target, one renderer per image, readback to a float Image.
#include "render/headless.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/timestamps.hpp"
#include "render/deferred.hpp"
#include "render_interface.h"
#include "vkbtf_shaders.hpp"

namespace vkbtf::render {

namespace {

constexpr VkFormat kColor = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepth = VK_FORMAT_D32_SFLOAT;

void check_size(const gpu::Context& ctx, std::uint32_t w, std::uint32_t h) {
  const std::uint32_t max = ctx.limits().maxImageDimension2D;
  VKBTF_CHECK(w >= 1 && h >= 1 && w <= max && h <= max, "render size " << w << " x " << h << " is outside 1 .. " << max
                                                                       << " (maxImageDimension2D of "
                                                                       << ctx.device_name() << ")");
}

double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// `with_alpha`: keep the target's alpha (the mesh writes 1, the background its clear value).
Image to_image(const std::vector<std::byte>& texels, std::uint32_t w, std::uint32_t h, bool with_alpha = false) {
  const std::vector<float> rgba = gpu::decode_rgba(kColor, texels);
  Image img(static_cast<int>(w), static_cast<int>(h));
  for (std::size_t t = 0; t < img.texels(); ++t)
    for (int c = 0; c < 3; ++c) img.rgb[t * 3 + c] = rgba[t * 4 + c];
  if (with_alpha) {
    img.alpha.resize(img.texels());
    for (std::size_t t = 0; t < img.texels(); ++t) img.alpha[t] = rgba[t * 4 + 3];
  }
  return img;
}

}  // namespace

CameraMatrices camera_matrices(const CameraParams& c, std::uint32_t width, std::uint32_t height) {
  const glm::vec3 dir = direction_from_azimuth_elevation(c.azimuth_deg, c.elevation_deg);
  CameraMatrices m;
  const glm::dvec3 eye = c.target + glm::dvec3(dir) * c.distance;
  m.position = glm::vec3(eye);
  const glm::dvec3 up = std::abs(dir.y) > 0.999f ? glm::dvec3(0.0, 0.0, -1.0) : glm::dvec3(0.0, 1.0, 0.0);
  // In double precision: a target far from the origin must not lose the view's orthogonality.
  const glm::mat4 view = glm::mat4(glm::lookAtRH(eye, c.target, up));
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const auto near_plane = static_cast<float>(c.near_plane > 0 ? c.near_plane : c.distance * 0.01);
  const auto far_plane = static_cast<float>(c.far_plane > 0 ? c.far_plane : c.distance * 10.0);
  glm::mat4 proj;
  if (c.orthographic) {
    const auto hh = static_cast<float>(c.ortho_half_height);
    proj = glm::orthoRH_ZO(-hh * aspect, hh * aspect, -hh, hh, near_plane, far_plane);
  } else {
    proj = glm::perspectiveRH_ZO(static_cast<float>(c.fov_y_deg * 3.14159265358979323846 / 180.0), aspect, near_plane,
                                 far_plane);
  }
  proj[1][1] *= -1.0f;  // Vulkan clip space: y points down
  m.view_projection = proj * view;
  return m;
}

namespace {

// The renderer of one headless frame at a time, in the colour format of these images.
// `components`: the material's C, for the specialised mesh pipelines (0: the generic ones only).
RendererOptions single_frame_options(VkFormat depth_format, const SceneParams* scene = nullptr, int components = 0) {
  RendererOptions options;
  options.specialised_components = components;
  if (scene != nullptr) {
    options.pipeline_cache = scene->pipeline_cache;
    options.nearest_mip_level = scene->nearest_mip_level;
  }
  options.color_format = kColor;
  options.depth_format = depth_format;
  options.frames_in_flight = 1;
  options.draws_per_frame = 1;
  return options;
}

// The draw parameters of a scene seen through `cam` (an orthographic camera is at infinity).
DrawParams draw_params(const SceneParams& scene, const CameraMatrices& cam) {
  DrawParams params;
  params.view_projection = cam.view_projection;
  params.camera_position =
      scene.camera.orthographic ? glm::normalize(cam.position - glm::vec3(scene.camera.target)) : cam.position;
  params.camera_at_infinity = scene.camera.orthographic;
  params.lights = scene.lights;
  params.environment = scene.environment;
  params.uv_scale = scene.uv_scale;
  params.uv_rotate_deg = scene.uv_rotate_deg;
  params.light_blend = scene.light_blend;
  return params;
}

DeferredOptions deferred_options(const SceneParams& scene) {
  DeferredOptions options;
  options.color_format = kColor;
  options.width = scene.width;
  options.height = scene.height;
  options.frames_in_flight = 1;
  options.draws_per_frame = 1;
  options.nearest_mip_level = scene.nearest_mip_level;
  options.pipeline_cache = scene.pipeline_cache;
  return options;
}

// Records one deferred frame into `target` (colour only): G-buffer pass, resolve, each timed
// when `timer` has room (passes "geometry" and "resolve").
void record_deferred(VkCommandBuffer cmd, DeferredRenderer& renderer, gpu::RenderTarget& target,
                     const MaterialGpu& material, const MeshGpu& mesh, const DrawParams& params,
                     const std::array<float, 4>& background, gpu::GpuTimestamps& timer) {
  timer.begin(cmd, "geometry");
  renderer.begin_geometry(cmd);
  renderer.draw_mesh(cmd, material, mesh, params);
  renderer.end_geometry(cmd);
  timer.end(cmd);
  timer.begin(cmd, "resolve");
  target.color().transition(cmd, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                            VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  renderer.resolve(cmd, target.color().view(), &background);
  timer.end(cmd);
}

Image render_mesh_deferred(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                           const SceneParams& scene, RenderTiming* timing) {
  DeferredRenderer renderer(ctx, deferred_options(scene));
  const MeshGpu gpu_mesh = upload_mesh(ctx, mesh);
  gpu::RenderTarget target(ctx, scene.width, scene.height, kColor, VK_FORMAT_UNDEFINED, "btf deferred render");
  const DrawParams params = draw_params(scene, camera_matrices(scene.camera, scene.width, scene.height));
  gpu::GpuTimestamps timer(ctx, 2);
  renderer.begin_frame(0);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    record_deferred(cmd, renderer, target, material, gpu_mesh, params, scene.background, timer);
  });
  if (timing) {
    const auto times = timer.results();
    timing->gpu_ms = times.size() == 2 ? times[0].ms + times[1].ms : -1.0;
  }
  return to_image(target.readback_color(ctx), scene.width, scene.height, true);
}

}  // namespace

Image render_mesh_image(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                        const SceneParams& scene, RenderTiming* timing) {
  check_size(ctx, scene.width, scene.height);
  const std::size_t lights = scene.lights.size() + scene.environment.lights.size();
  VKBTF_CHECK(lights > 0, "render: at least one light is needed");
  VKBTF_CHECK(lights <= VKBTF_RENDER_MAX_LIGHTS,
              "render: " << lights << " lights; at most " << VKBTF_RENDER_MAX_LIGHTS);
  if (scene.shading == SceneParams::Shading::Deferred) return render_mesh_deferred(ctx, material, mesh, scene, timing);
  Renderer renderer(ctx, single_frame_options(kDepth, &scene, material.components()));
  const MeshGpu gpu_mesh = upload_mesh(ctx, mesh);
  gpu::RenderTarget target(ctx, scene.width, scene.height, kColor, kDepth, "btf render");
  const CameraMatrices cam = camera_matrices(scene.camera, scene.width, scene.height);
  const DrawParams params = draw_params(scene, cam);
  gpu::GpuTimestamps timer(ctx, 2);
  renderer.begin_frame(0);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.begin(cmd, "btf mesh");
    target.begin(cmd, scene.background, 1.0f);
    renderer.draw_mesh(cmd, material, gpu_mesh, params);
    target.end(cmd);
    timer.end(cmd);
  });
  if (timing) {
    const auto times = timer.results();
    timing->gpu_ms = times.empty() ? -1.0 : times[0].ms;
  }
  return to_image(target.readback_color(ctx), scene.width, scene.height);
}

Image render_texture_space_image(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                                 std::span<const Light> local_lights, LightBlend blend) {
  const std::uint32_t w = material.size().width, h = material.size().height;
  check_size(ctx, w, h);
  VKBTF_CHECK(local_lights.size() <= VKBTF_RENDER_MAX_LIGHTS,
              "render: " << local_lights.size() << " lights; at most " << VKBTF_RENDER_MAX_LIGHTS);
  Renderer renderer(ctx, single_frame_options(VK_FORMAT_UNDEFINED));
  gpu::RenderTarget target(ctx, w, h, kColor, VK_FORMAT_UNDEFINED, "btf texture space");
  renderer.begin_frame(0);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    target.begin(cmd, {0.0f, 0.0f, 0.0f, 0.0f});
    renderer.draw_texture_space(cmd, material, local_direction(view), local_lights, blend);
    target.end(cmd);
  });
  return to_image(target.readback_color(ctx), w, h);
}

Image render_texture_space_image(const gpu::Context& ctx, const MaterialGpu& material, const Direction& view,
                                 const Direction& light, float intensity, LightBlend blend) {
  const Light l{LightType::Directional, local_direction(light), glm::vec3(intensity)};
  return render_texture_space_image(ctx, material, view, std::span<const Light>(&l, 1), blend);
}

namespace {

// Times `frames` frames after `warmup` untimed ones: `record` records one frame (its timed
// passes into `timer`); the GPU times of the passes are averaged per frame, in order.
FrameTiming time_frames(const gpu::Context& ctx, int warmup, int frames, gpu::GpuTimestamps& timer,
                        const std::function<void()>& begin_frame, const std::function<void(VkCommandBuffer)>& record,
                        std::vector<double>& pass_ms) {
  FrameTiming timing;
  std::chrono::steady_clock::time_point start;
  double cpu_start = 0;
  for (int f = 0; f < warmup + frames; ++f) {
    if (f == warmup) {
      start = std::chrono::steady_clock::now();
      cpu_start = process_cpu_ms();
    }
    begin_frame();
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      timer.reset(cmd);
      record(cmd);
    });
    if (f >= warmup && timer.supported()) {
      const auto times = timer.results();
      pass_ms.resize(std::max(pass_ms.size(), times.size()), 0.0);
      for (std::size_t i = 0; i < times.size(); ++i) pass_ms[i] += times[i].ms / frames;
    }
  }
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  timing.frames = frames;
  timing.wall_ms = wall / frames;
  timing.cpu_ms = (process_cpu_ms() - cpu_start) / frames;
  if (timer.supported() && !pass_ms.empty()) {
    timing.gpu_ms = 0;
    for (double ms : pass_ms) timing.gpu_ms += ms;
  }
  return timing;
}

FrameTiming time_deferred_frames(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                                 const SceneParams& scene, int warmup, int frames, DeferredOptions::Profile profile) {
  DeferredOptions options = deferred_options(scene);
  options.profile = profile;
  DeferredRenderer renderer(ctx, options);
  const MeshGpu gpu_mesh = upload_mesh(ctx, mesh);
  gpu::RenderTarget target(ctx, scene.width, scene.height, kColor, VK_FORMAT_UNDEFINED, "btf deferred timing");
  const DrawParams params = draw_params(scene, camera_matrices(scene.camera, scene.width, scene.height));
  gpu::GpuTimestamps timer(ctx, 2);
  std::vector<double> pass_ms;
  FrameTiming timing = time_frames(
      ctx, warmup, frames, timer, [&] { renderer.begin_frame(0); },
      [&](VkCommandBuffer cmd) {
        record_deferred(cmd, renderer, target, material, gpu_mesh, params, scene.background, timer);
      },
      pass_ms);
  if (pass_ms.size() == 2) {
    timing.geometry_gpu_ms = pass_ms[0];
    timing.resolve_gpu_ms = pass_ms[1];
  }
  return timing;
}

}  // namespace

FrameTiming time_mesh_frames(const gpu::Context& ctx, const MaterialGpu& material, const Mesh& mesh,
                             const SceneParams& scene, MeshShader shader, int warmup, int frames,
                             DeferredOptions::Profile profile) {
  check_size(ctx, scene.width, scene.height);
  VKBTF_CHECK(frames >= 1 && warmup >= 0, "render timing: frames must be at least 1");
  if (shader == MeshShader::Btf && scene.shading == SceneParams::Shading::Deferred)
    return time_deferred_frames(ctx, material, mesh, scene, warmup, frames, profile);
  Renderer renderer(ctx, single_frame_options(kDepth, &scene, material.components()));
  const MeshGpu gpu_mesh = upload_mesh(ctx, mesh);
  gpu::RenderTarget target(ctx, scene.width, scene.height, kColor, kDepth, "btf timing");
  const DrawParams params = draw_params(scene, camera_matrices(scene.camera, scene.width, scene.height));
  gpu::GpuTimestamps timer(ctx, 2);
  std::vector<double> pass_ms;
  const FrameTiming timing = time_frames(
      ctx, warmup, frames, timer, [&] { renderer.begin_frame(0); },
      [&](VkCommandBuffer cmd) {
        timer.begin(cmd, "frame");
        target.begin(cmd, scene.background, 1.0f);
        if (shader == MeshShader::Plain) renderer.draw_mesh_plain(cmd, material, gpu_mesh, params);
        else renderer.draw_mesh(cmd, material, gpu_mesh, params);
        target.end(cmd);
        timer.end(cmd);
      },
      pass_ms);
  return timing;
}

}  // namespace vkbtf::render
