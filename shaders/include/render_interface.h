// The BTF renderer's shader interface (btf_mesh.vert/.frag, btf_texture_space.vert): descriptor
// bindings, limits, the per-frame uniform block with the draw's light list, and the varyings of
// the mesh and texture-space vertex stages, shared between GLSL and C++.
#ifndef VKBTF_RENDER_INTERFACE_H
#define VKBTF_RENDER_INTERFACE_H
#include "interface_common.h"
#ifdef __cplusplus
namespace vkbtf::gpu_interface {
using glm::mat4;
using glm::vec3;
}
#endif
VKBTF_INTERFACE_BEGIN

#define VKBTF_RENDER_BINDING_LAYERS 0        // sampler2DArray[VKBTF_RENDER_MAX_LAYER_IMAGES]: packed mean + eigen-texture layers, split over images (RenderFrame.layer_split)
#define VKBTF_RENDER_BINDING_WEIGHTS 1       // usamplerBuffer RGBA32UI: 1, β as halves, ceil((C+1)/8) texels per (view, light)
#define VKBTF_RENDER_BINDING_VIEW_GEOMETRY 2 // samplerBuffer RGBA32F: view triangulation texels
#define VKBTF_RENDER_BINDING_VIEW_LOOKUP 3   // usampler2DArray R32UI, 6 layers: view lookup cubemap faces
#define VKBTF_RENDER_BINDING_LIGHT_GEOMETRY 4
#define VKBTF_RENDER_BINDING_LIGHT_LOOKUP 5
#define VKBTF_RENDER_BINDING_FRAME 6         // uniform block RenderFrame
#define VKBTF_RENDER_BINDING_GBUFFER 7       // sampler2DArray RGBA32F: the deferred path's G-buffer (render_gbuffer.h)

// Specialisation constant of the BTF fragment stages: the material's C, or 0 (read from the frame block).
#define VKBTF_RENDER_CONSTANT_COMPONENTS 0
// Specialisation constants of the layer split (docs/rendering.md, "Layer images"): the number of
// array images (1 by default: the pipelines of materials that fit one image), and K, the layers
// of each view in one image, or 0 (read from the frame block).
#define VKBTF_RENDER_CONSTANT_LAYER_IMAGES 1
#define VKBTF_RENDER_CONSTANT_LAYERS_PER_IMAGE 2
// Specialisation constant of the deferred resolve: the draw's light count when it is small
// (1 to VKBTF_RENDER_MAX_SPECIALISED_LIGHTS: each view's coefficients are then combined on their
// own, render_shading.h), or 0 (any count, one pass over the list).
#define VKBTF_RENDER_CONSTANT_LIGHTS 3
#define VKBTF_RENDER_MAX_SPECIALISED_LIGHTS 4

// Lights of one draw: one pass over the list (render_shading.h). 256 cover a material's every
// sampled light (bonn81, ubo151) in one texture-space draw and keep RenderFrame under the 16 KiB
// of maxUniformBufferRange that every Vulkan device has.
#define VKBTF_RENDER_MAX_LIGHTS 256
// Array images a material's layers may be split over (each up to maxImageArrayLayers; the
// entries past the material's images repeat its image 0), indexed only by constants. 16 × 2048
// layers hold 151 views at any C up to 150.
#define VKBTF_RENDER_MAX_LAYER_IMAGES 16

#define VKBTF_RENDER_MODE_MESH 0u            // directions from the mesh, textureGrad from derivatives
#define VKBTF_RENDER_MODE_TEXTURE_SPACE 1u   // forced local directions, level 0 texels

// Varyings of btf_mesh.vert and btf_texture_space.vert (read by the forward BTF stages and the
// G-buffer pass): the material uv (vec2), the world position (vec3; texture space: 0) and the
// rows of the world → local matrix (vec3 each: the tangent frame with the material rotation;
// texture space: the identity), all interpolated linearly, so a light's or the camera's local
// vector is computed per fragment (render_shading.h) and a draw has any number of lights.
#define VKBTF_RENDER_VARYING_UV 0
#define VKBTF_RENDER_VARYING_POSITION 1
#define VKBTF_RENDER_VARYING_FRAME_X 2
#define VKBTF_RENDER_VARYING_FRAME_Y 3
#define VKBTF_RENDER_VARYING_FRAME_Z 4
// Varyings of the triplanar mesh pass (btf_mesh_triplanar.vert, render_triplanar.h), with
// POSITION and FRAME_Z (the world normal): the node-space position and the node's rotation.
#define VKBTF_RENDER_VARYING_NODE_POSITION 5
#define VKBTF_RENDER_VARYING_NODE_ROTATION 6

#define VKBTF_MATERIAL_COMPRESSED 0u
#define VKBTF_MATERIAL_TILE_SET 1u

// One light of the draw's list (world space; in texture space, the tangent frame).
struct RenderLight {
  vec4 vector;    // xyz: directional (w = 0): unit vector towards the light; point (w = 1): position
  vec4 radiance;  // rgb intensity (point lights: at distance 1), w = 0
};
VKBTF_ASSERT_SIZE(RenderLight, 32);

struct RenderFrame {
  mat4 view_projection;  // world -> clip
  mat4 model;            // object -> world (normals use its upper 3x3; no non-uniform scale)
  // world; w = 1: a position, w = 0: unit direction towards the camera (orthographic; texture
  // space: the forced local view direction)
  vec4 camera_position;
  vec4 uv_transform;     // (scale · cos r, scale · sin r, 0, 0): material uv = R(r) · s · mesh uv
  uvec4 counts;          // (light count, mode, material kind, components C)
  uvec4 material;        // (views V, lights L, layers per view, coefficient groups ceil((C+1)/4)); weight texels per (view, light): (groups + 1) / 2
  uvec4 tiling;          // tile set: (tile size T in texels, seed32, atlas width 4T, 0)
  uvec4 view_set;        // view directions: (triangles, hull edges, lookup cubemap face size, 1 = cosine light blend)
  uvec4 light_set;       // light directions: the same, w = first texel of the light blend's weight table
  uvec4 layer_split;     // (K: layers of each view in one image, images, 0, 0): view v's layer k is layer v·K + k % K of image k / K
  RenderLight lights[VKBTF_RENDER_MAX_LIGHTS];  // the first counts.x are used
};
VKBTF_ASSERT_SIZE(RenderFrame, 2 * 64 + 16 + 16 + 6 * 16 + VKBTF_RENDER_MAX_LIGHTS * 32);

VKBTF_INTERFACE_END
#endif
