// The BTF renderer (docs/design.md §6): graphics pipelines for the mesh pass and the texture-space pass,
// recording into a command buffer the host owns, on the host's device and dynamic-rendering formats
// (the embedding contract is docs/embedding.md). Also the mesh upload and the world-space camera
// and light conventions used by `vkbtf render`.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <utility>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "btf/directions.hpp"
#include "gpu/buffer.hpp"
#include "gpu/descriptors.hpp"
#include "gpu/graphics.hpp"
#include "gpu/image.hpp"
#include "io/mesh.hpp"
#include "render/draw_slots.hpp"
#include "render/environment_lights.hpp"
#include "render/material_gpu.hpp"

namespace vkbtf::render {

enum class LightType { Directional, Point };

// The most lights one draw takes (DrawParams::lights with the environment's): the shader's
// VKBTF_RENDER_MAX_LIGHTS (render_interface.h), all shaded in one pass.
inline constexpr std::uint32_t kMaxDrawLights = 256;

// World space, +Y up. Directional: `vector` points towards the light; point: its position.
struct Light {
  LightType type = LightType::Directional;
  glm::vec3 vector{0.0f, 1.0f, 0.0f};
  glm::vec3 radiance{1.0f};  // intensity per channel (point lights: at distance 1)
};

// Unit vector for azimuth/elevation in degrees: elevation from the ground plane (XZ), azimuth
// from +X towards −Z (counter-clockwise seen from above), so on builtin:plane (u = +x, v = +z) a
// light at (AZ, EL) has local θ = 90 − EL, φ = AZ.
[[nodiscard]] glm::vec3 direction_from_azimuth_elevation(double azimuth_deg, double elevation_deg);
// Local BTF direction (θ, φ) as a unit vector (docs/design.md §2).
[[nodiscard]] glm::vec3 local_direction(const Direction& d);

// How the BTF is blended between the three sampled light directions around a light:
// Cosine (default): the reflectance BTF / cos θ_j is blended and multiplied by the light's true
// cos θ at the shading point, so foreshortening is exact between samples and fades to 0 at the
// horizon past the outermost ring; Paper: the stored values (cosine inside) are blended as in the
// paper, cut only at the horizon. At a sampled direction both give the stored image.
enum class LightBlend { Cosine, Paper };
// "cosine" or "paper"; vkbtf::Error for another name.
[[nodiscard]] LightBlend parse_light_blend(const std::string& name);
[[nodiscard]] const char* light_blend_name(LightBlend blend);

struct DrawParams {
  glm::mat4 view_projection{1.0f};  // world → Vulkan clip space (y down, depth 0..1)
  glm::mat4 model{1.0f};            // object → world (rotation, translation, uniform scale)
  glm::vec3 camera_position{0.0f};
  bool camera_at_infinity = false;  // orthographic: camera_position is the unit direction towards the camera
  std::vector<Light> lights;        // with the environment's, at most kMaxDrawLights (256)
  // Image-based lighting (docs/environment.md): an environment's light set, added to `lights` in
  // the same pass (environment_draw_lights). Empty: none.
  DrawEnvironment environment;
  float uv_scale = 1.0f;  // material uv = R(uv_rotate) · uv_scale · mesh uv
  float uv_rotate_deg = 0.0f;
  LightBlend light_blend = LightBlend::Cosine;
};

// The environment's lights as the draw's directional lights: each light's direction turned by
// rotate_deg about up, its intensity times `intensity` (what mesh_frame appends to DrawParams::lights).
[[nodiscard]] std::vector<Light> environment_draw_lights(const DrawEnvironment& environment);

// A mesh on the GPU: interleaved position, normal, uv, tangent (12 floats a vertex) and u32
// indices; a triplanar mesh (Mesh::triplanar) has its node position and rotation in place of uv
// and tangent (btf_mesh_triplanar.vert) and is drawn with the triplanar pipelines.
struct MeshGpu {
  gpu::Buffer vertices;
  gpu::Buffer indices;
  std::uint32_t index_count = 0;
  bool triplanar = false;
};
// vkbtf::Error "NAME: ..." when the mesh is invalid or has no tangents.
[[nodiscard]] MeshGpu upload_mesh(const gpu::Context& ctx, const Mesh& mesh);

struct RendererOptions {
  VkFormat color_format = VK_FORMAT_R16G16B16A16_SFLOAT;  // the host's colour attachment
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;           // VK_FORMAT_UNDEFINED: none
  std::uint32_t frames_in_flight = 2;                     // frame slots (uniform regions, descriptor sets)
  std::uint32_t draws_per_frame = 4;                      // draws recorded per slot between begin_frame calls
  // Anisotropic filtering of the material layers (1: off). Off by default: on lavapipe (Mesa 22.3)
  // 8x anisotropy changed level-0 texel-centre samples, which breaks the exact texture-space path.
  float max_anisotropy = 1.0f;
  // Mip filtering of the material layers: false (default) blends the two nearest levels
  // (trilinear); true reads the nearest level only, one bilinear footprint per layer instead of
  // two (on lavapipe the tile-set pass is ~25 % cheaper; level changes can be seen in motion).
  bool nearest_mip_level = false;
  // When not 0: the mesh pipelines are also built specialised for materials of this component
  // count C (exact layer fetches, one weight texel per light direction; on lavapipe about a
  // quarter cheaper), and draws of such materials use them; other materials use the generic ones.
  // The tile-set pipeline is also built for draws of exactly one light (render_shading.h, "kept
  // lights").
  int specialised_components = 0;
  // The host's pipeline cache (or a gpu::PipelineCache's handle), used only while the constructor
  // builds the pipelines (not for those of split materials, built at their first draw);
  // VK_NULL_HANDLE: none.
  VkPipelineCache pipeline_cache = VK_NULL_HANDLE;
};

class Renderer {
 public:
  // Checks the device (check_device) and builds both pipelines.
  Renderer(const gpu::Context& ctx, const RendererOptions& options);
  // vkbtf::Error naming what is missing: Vulkan 1.3 dynamic rendering, the colour format as a
  // colour attachment, the depth format as a depth attachment, RGBA16F sampled with linear
  // filtering and blits, R32UI sampled, RGBA32F uniform texel buffers.
  static void check_device(const gpu::Context& ctx, VkFormat color_format, VkFormat depth_format);

  [[nodiscard]] const RendererOptions& options() const { return options_; }

  // Starts frame slot `slot` (< frames_in_flight): the host guarantees that the GPU has finished
  // the work last recorded with this slot.
  void begin_frame(std::uint32_t slot);
  // Inside the host's dynamic rendering (colour + depth formats as given): draws the mesh with
  // the BTF shader. Writes this slot's next uniform region and descriptor set. A material split
  // over several layer images (MaterialGpu::layer_image_count) is drawn with pipelines
  // specialised for its image count, built at the first draw that needs them. A triplanar mesh
  // (MeshGpu::triplanar) is drawn with the triplanar pipeline, built at its first draw.
  void draw_mesh(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh, const DrawParams& params);
  // The benchmark's baseline: the same mesh pass with one texture fetch and Lambert shading (UV
  // meshes only: vkbtf::Error for a triplanar one).
  void draw_mesh_plain(VkCommandBuffer cmd, const MaterialGpu& material, const MeshGpu& mesh, const DrawParams& params);
  // Inside the host's dynamic rendering over a target of the material's texel size: the same
  // fragment code at every texel, with a forced local view direction and lights given in the
  // tangent frame (directional: the local direction), all in one pass (level 0 texels).
  // vkbtf::Error for more than VKBTF_RENDER_MAX_LIGHTS lights.
  void draw_texture_space(VkCommandBuffer cmd, const MaterialGpu& material, glm::vec3 local_view,
                          std::span<const Light> local_lights, LightBlend blend = LightBlend::Cosine);
  // One white directional light of `intensity` towards `local_light`.
  void draw_texture_space(VkCommandBuffer cmd, const MaterialGpu& material, glm::vec3 local_view, glm::vec3 local_light,
                          float intensity = 1.0f, LightBlend blend = LightBlend::Cosine);

 private:
  gpu::DescriptorSet& next_set(const MaterialGpu& material, const void* frame_data);
  void record_mesh(VkCommandBuffer cmd, const gpu::GraphicsPipeline& pipeline, const MaterialGpu& material,
                   const MeshGpu& mesh, const DrawParams& params);
  // The BTF pipelines of one material layout: the constructor's for one layer image, else those
  // specialised for `images` (built at the first draw of such a material).
  struct BtfPipelines {
    const gpu::GraphicsPipeline *mesh, *tiled, *mesh_specialised, *tiled_specialised, *tiled_one_light, *texture_space;
  };
  [[nodiscard]] BtfPipelines pipelines_for(const MaterialGpu& material);
  struct SplitPipelines {
    gpu::GraphicsPipeline mesh, tiled, mesh_specialised, tiled_specialised, tiled_one_light, texture_space;
  };

  const gpu::Context* ctx_;
  RendererOptions options_;
  gpu::GraphicsPipeline mesh_pipeline_;
  gpu::GraphicsPipeline texture_space_pipeline_;
  gpu::GraphicsPipeline plain_pipeline_;
  gpu::GraphicsPipeline tiled_pipeline_;
  gpu::GraphicsPipeline mesh_specialised_;  // when options_.specialised_components > 0
  gpu::GraphicsPipeline tiled_specialised_;
  gpu::GraphicsPipeline tiled_one_light_;                                  // tiled_specialised_ for draws of one light
  gpu::GraphicsPipelineDesc mesh_desc_, tiled_desc_, texture_space_desc_;  // for the split variants
  std::map<std::uint32_t, SplitPipelines> split_pipelines_;                // by layer image count
  // The triplanar pass (btf_mesh_triplanar.*, both material kinds), built at the first draw of a
  // triplanar mesh with a material of that layout: by (layer images, specialised C or 0).
  const gpu::GraphicsPipeline& triplanar_pipeline(const MaterialGpu& material);
  std::map<std::pair<std::uint32_t, int>, gpu::GraphicsPipeline> triplanar_pipelines_;
  gpu::Sampler layer_sampler_;
  gpu::Sampler lookup_sampler_;
  DrawSlots slots_;
};

}  // namespace vkbtf::render
