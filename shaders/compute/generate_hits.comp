// Generator pass 1 (once per view): the first hit of the view ray of every output texel with the
// height field, and the surface attributes interpolated there (generator_kernels.h: gen_hit).
#version 460
#include "generator_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;
layout(push_constant) uniform PushBlock { GenPush push_data; };
layout(set = 0, binding = 0) uniform samplerBuffer lattice_heights;     // R32F
layout(set = 0, binding = 1) uniform samplerBuffer lattice_attributes;  // RGBA32F, 3 per point
layout(set = 0, binding = 2, rgba32f) uniform writeonly imageBuffer hits;  // 4 per texel (GenHit)

GenPush p;
float gen_fetch_height(int i) { return texelFetch(lattice_heights, i).x; }
vec4 gen_fetch_attr(int i) { return texelFetch(lattice_attributes, i); }
vec4 gen_fetch_direct(int i) { return vec4(0.0f); }
vec4 gen_fetch_bounce(int i) { return vec4(0.0f); }
vec4 gen_fetch_indirect(int i) { return vec4(0.0f); }
#include "generator_kernels.h"

void main() {
  p = push_data;
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= p.image.x || texel.y >= p.image.y) return;
  GenHit hit = gen_hit(texel);
  int base = 4 * (texel.y * p.image.x + texel.x);
  imageStore(hits, base + 0, hit.albedo_ks);
  imageStore(hits, base + 1, hit.normal_u);
  imageStore(hits, base + 2, hit.tangent_r);
  imageStore(hits, base + 3, hit.lobe);
}
