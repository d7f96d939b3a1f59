// Generator pass 3 (once per light, for the whole BTF, with a bounce): over the receiver grid,
// the indirect irradiance the bounce rays gather from the light's direct map and the surround,
// vec4(RGB, escaped fraction); light = gl_GlobalInvocationID.z + p.image.w (gen_indirect_point).
#version 460
#include "generator_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;
layout(push_constant) uniform PushBlock { GenPush push_data; };
layout(set = 0, binding = 0) uniform samplerBuffer direct;       // RGBA32F, light-major
layout(set = 0, binding = 1) uniform samplerBuffer bounce_rays;  // RGBA32F, p.lights.z per receiver
layout(set = 0, binding = 2, rgba32f) uniform writeonly imageBuffer indirect;

GenPush p;
float gen_fetch_height(int i) { return 0.0f; }
vec4 gen_fetch_attr(int i) { return vec4(0.0f); }
vec4 gen_fetch_direct(int i) { return texelFetch(direct, i); }
vec4 gen_fetch_bounce(int i) { return texelFetch(bounce_rays, i); }
vec4 gen_fetch_indirect(int i) { return vec4(0.0f); }
#include "generator_kernels.h"

void main() {
  p = push_data;
  ivec2 r = ivec2(gl_GlobalInvocationID.xy);
  int light = int(gl_GlobalInvocationID.z) + p.image.w;
  if (r.x >= p.receivers.z || r.y >= p.receivers.w || light >= p.lights.y) return;
  int points = p.receivers.z * p.receivers.w;
  vec4 value = gen_indirect_point(r, light * (p.grid.z * p.grid.w));
  imageStore(indirect, light * points + r.y * p.receivers.z + r.x, value);
}
