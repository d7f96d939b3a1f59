// The deferred BTF path's G-buffer (engine/render/deferred.*, docs/rendering.md): what the mesh
// pass's varyings become, stored exactly (RGBA32F layers of one 2D array image) so that the
// resolve (btf_resolve.frag) shades every covered pixel once with the forward pass's inputs:
//   layer 0: uv.x, uv.y, λ (mip level), position.x
//   layer 1: position.y, position.z, frame_x.x, frame_x.y
//   layer 2: frame_x.z, frame_y.x, frame_y.y, frame_y.z
//   layer 3: frame_z.x, frame_z.y, frame_z.z, 0
// position is the world position and frame_x, frame_y, frame_z the interpolated rows of the world
// → local matrix (render_interface.h, the varyings): the shading frame, not any light's vector,
// so the resolve computes the view's and every light's local vector itself and the G-buffer is
// the same for any number of lights.
// Triplanar meshes (btf_gbuffer_triplanar.frag, render_triplanar.h) store, in the same 4 layers:
//   layer 0: node_position.xyz, position.x
//   layer 1: position.y, position.z, normal.x, normal.y
//   layer 2: normal.z, λ_x, λ_y, λ_z (the mip levels of the X, Y and Z projections)
//   layer 3: node rotation (quaternion x, y, z, w)
// node_position being the position in the node's own space, normal the interpolated world normal;
// the resolve builds each projection's frame from them and the frame block's model matrix.
#ifndef VKBTF_RENDER_GBUFFER_H
#define VKBTF_RENDER_GBUFFER_H

#define VKBTF_GBUFFER_LAYERS 4

#ifndef __cplusplus
// The G-buffer passes' fragment stages (btf_gbuffer.frag; btf_gbuffer_triplanar.frag defines
// VKBTF_TRIPLANAR_GBUFFER and has its own inputs and main, render_triplanar.h): the layers (for
// their size) and the 4 outputs.
#ifndef VKBTF_SHADING_FROM_GBUFFER
#include "render_interface.h"
#include "render_lod.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_LAYERS) uniform sampler2DArray layers[VKBTF_RENDER_MAX_LAYER_IMAGES];
layout(location = 0) out vec4 out_g0;
layout(location = 1) out vec4 out_g1;
layout(location = 2) out vec4 out_g2;
layout(location = 3) out vec4 out_g3;
#ifndef VKBTF_TRIPLANAR_GBUFFER
layout(location = VKBTF_RENDER_VARYING_UV) in vec2 in_uv;
layout(location = VKBTF_RENDER_VARYING_POSITION) in vec3 in_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_X) in vec3 in_frame_x;
layout(location = VKBTF_RENDER_VARYING_FRAME_Y) in vec3 in_frame_y;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) in vec3 in_frame_z;

void vkbtf_gbuffer_main() {
  float lod = vkbtf_uv_lod(in_uv, textureSize(layers[0], 0).xy);
  out_g0 = vec4(in_uv, lod, in_position.x);
  out_g1 = vec4(in_position.yz, in_frame_x.xy);
  out_g2 = vec4(in_frame_x.z, in_frame_y);
  out_g3 = vec4(in_frame_z, 0.0);
}
#endif
#endif
#endif

#endif
