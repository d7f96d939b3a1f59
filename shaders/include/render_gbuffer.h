// The deferred BTF path's G-buffer (engine/render/deferred.*, docs/rendering.md): what the mesh
// pass's varyings become, stored exactly (RGBA32F layers of one 2D array image) so that the
// resolve (btf_resolve.frag) shades every covered pixel once with the forward pass's inputs:
//   layer 0: uv.x, uv.y, λ (mip level), view.x
//   layer 1: view.y, view.z, light0.x, light0.y
//   layer 2: light0.z, light1.x, light1.y, light1.z
//   layer 3: light2.x, light2.y, light2.z, light3.x
//   layer 4: light3.y, light3.z, 0, 0
// view and lights are the local (tangent-frame) vectors of btf_mesh.vert, unnormalised.
#ifndef VKBTF_RENDER_GBUFFER_H
#define VKBTF_RENDER_GBUFFER_H

#define VKBTF_GBUFFER_MAX_LAYERS 5
// Layers a frame of `lights` lights needs (1 or 2: 3, 3: 4, 4: 5).
#define VKBTF_GBUFFER_LAYERS_FOR(lights) ((lights) <= 2 ? 3 : (lights) + 1)

#ifndef __cplusplus
// The G-buffer pass's fragment stage; VKBTF_GBUFFER_LAYERS (3, 4 or 5) is defined by the shader.
#ifdef VKBTF_GBUFFER_LAYERS
#include "render_interface.h"
#include "render_lod.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_LAYERS) uniform sampler2DArray layers[VKBTF_RENDER_MAX_LAYER_IMAGES];
layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_view;
layout(location = 2) in vec3 in_light[VKBTF_RENDER_MAX_LIGHTS];
layout(location = 0) out vec4 out_g0;
layout(location = 1) out vec4 out_g1;
layout(location = 2) out vec4 out_g2;
#if VKBTF_GBUFFER_LAYERS >= 4
layout(location = 3) out vec4 out_g3;
#endif
#if VKBTF_GBUFFER_LAYERS >= 5
layout(location = 4) out vec4 out_g4;
#endif

void vkbtf_gbuffer_main() {
  float lod = vkbtf_uv_lod(in_uv, textureSize(layers[0], 0).xy);
  out_g0 = vec4(in_uv, lod, in_view.x);
  out_g1 = vec4(in_view.yz, in_light[0].xy);
  out_g2 = vec4(in_light[0].z, in_light[1]);
#if VKBTF_GBUFFER_LAYERS >= 4
  out_g3 = vec4(in_light[2], in_light[3].x);
#endif
#if VKBTF_GBUFFER_LAYERS >= 5
  out_g4 = vec4(in_light[3].yz, 0.0, 0.0);
#endif
}
#endif
#endif

#endif
