// Generator pass 4 (once per view): shades the view's hits under p.lights.x lights starting at
// p.image.w, each with its direct map and (with a bounce) its indirect map, into RGB floats
// [light][row][column][3] (gen_shade, gen_shade_indirect).
#version 460
#include "generator_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;
layout(push_constant) uniform PushBlock { GenPush push_data; };
layout(set = 0, binding = 0) uniform samplerBuffer hits;        // RGBA32F, 4 per texel (GenHit)
layout(set = 0, binding = 1) uniform samplerBuffer direct;      // RGBA32F, light-major
layout(set = 0, binding = 2) uniform samplerBuffer indirect;    // RGBA32F, light-major
layout(set = 0, binding = 3) uniform samplerBuffer light_dirs;  // RGBA32F, one per light
layout(std430, set = 0, binding = 4) writeonly buffer Images { float values[]; };

GenPush p;
float gen_fetch_height(int i) { return 0.0f; }
vec4 gen_fetch_attr(int i) { return vec4(0.0f); }
vec4 gen_fetch_direct(int i) { return texelFetch(direct, i); }
vec4 gen_fetch_bounce(int i) { return vec4(0.0f); }
vec4 gen_fetch_indirect(int i) { return texelFetch(indirect, i); }
#include "generator_kernels.h"

void main() {
  p = push_data;
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  int slot = int(gl_GlobalInvocationID.z);
  if (texel.x >= p.image.x || texel.y >= p.image.y || slot >= p.lights.x) return;
  int light = p.image.w + slot;
  int pixel = texel.y * p.image.x + texel.x;
  GenHit hit;
  hit.albedo_ks = texelFetch(hits, 4 * pixel + 0);
  hit.normal_u = texelFetch(hits, 4 * pixel + 1);
  hit.tangent_r = texelFetch(hits, 4 * pixel + 2);
  hit.lobe = texelFetch(hits, 4 * pixel + 3);
  vec2 q = vec2(hit.normal_u.w, hit.tangent_r.w);
  float shadow = gen_shadow_at(q, light * (p.grid.z * p.grid.w));
  vec3 value = gen_shade(hit, vec3(p.dir), vec3(texelFetch(light_dirs, light)), shadow);
  if (p.bounce.y > 0.0f)
    value += gen_shade_indirect(hit, vec3(gen_indirect_at(q, light * (p.receivers.z * p.receivers.w))));
  int out_index = 3 * (slot * (p.image.x * p.image.y) + pixel);
  values[out_index + 0] = value.x;
  values[out_index + 1] = value.y;
  values[out_index + 2] = value.z;
}
