// Deferred BTF path, the resolve's fragment code (btf_resolve.frag; the benchmark's profile
// variants btf_resolve_profile_*.frag stop after a part): the forward shading of render_shading.h
// at the stored mip level, from the G-buffer's exact varyings (render_gbuffer.h: position and
// shading frame), once per pixel, over the draw's whole light list.
#ifndef VKBTF_RENDER_RESOLVE_H
#define VKBTF_RENDER_RESOLVE_H
#define VKBTF_FETCH_LOD
#define VKBTF_SHADING_FROM_GBUFFER
#include "render_gbuffer.h"
#include "render_shading.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_GBUFFER) uniform sampler2DArray gbuffer;

// The fragment's 4 G-buffer layers (either layout).
void vkbtf_read_gbuffer(out vec4 g0, out vec4 g1, out vec4 g2, out vec4 g3) {
  ivec2 p = ivec2(gl_FragCoord.xy);
  g0 = texelFetch(gbuffer, ivec3(p, 0), 0);
  g1 = texelFetch(gbuffer, ivec3(p, 1), 0);
  g2 = texelFetch(gbuffer, ivec3(p, 2), 0);
  g3 = texelFetch(gbuffer, ivec3(p, 3), 0);
}

void vkbtf_resolve_main() {
  vec4 g0, g1, g2, g3;
  vkbtf_read_gbuffer(g0, g1, g2, g3);
  point_position = vec3(g0.w, g1.xy);
  frame_x = vec3(g1.zw, g2.x);
  frame_y = g2.yzw;
  frame_z = g3.xyz;
  fetch_lod = g0.z;
  out_color = vec4(vkbtf_shade_uv(g0.xy), 1.0);
}

#endif
