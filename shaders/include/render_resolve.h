// Deferred BTF path, the resolve's fragment code (btf_resolve.frag; the benchmark's profile
// variants btf_resolve_profile_*.frag stop after a part): the forward shading of render_shading.h
// at the stored mip level, from the G-buffer's exact varyings (render_gbuffer.h), once per pixel.
#ifndef VKBTF_RENDER_RESOLVE_H
#define VKBTF_RENDER_RESOLVE_H
#define VKBTF_FETCH_LOD
#define VKBTF_SHADING_FROM_GBUFFER
#include "render_gbuffer.h"
#include "render_shading.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_GBUFFER) uniform sampler2DArray gbuffer;

vec3 light0, light1, light2, light3;
vec3 vkbtf_light_vector(int i) { return i == 0 ? light0 : (i == 1 ? light1 : (i == 2 ? light2 : light3)); }

void vkbtf_resolve_main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 g0 = texelFetch(gbuffer, ivec3(p, 0), 0);
  vec4 g1 = texelFetch(gbuffer, ivec3(p, 1), 0);
  vec4 g2 = texelFetch(gbuffer, ivec3(p, 2), 0);
  vec4 g3 = vec4(0.0), g4 = vec4(0.0);
  int lights = int(frame.counts.x);
  if (lights >= 3) g3 = texelFetch(gbuffer, ivec3(p, 3), 0);
  if (lights >= 4) g4 = texelFetch(gbuffer, ivec3(p, 4), 0);
  light0 = vec3(g1.zw, g2.x);
  light1 = g2.yzw;
  light2 = g3.xyz;
  light3 = vec3(g3.w, g4.xy);
  fetch_lod = g0.z;
  out_color = vec4(vkbtf_shade_uv(g0.xy, vec3(g0.w, g1.xy)), 1.0);
}

#endif
