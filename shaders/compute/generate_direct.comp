// Generator pass 2 (once per light, for the whole BTF): over the direct grid, the light's
// visibility and the direct radiance it leaves, vec4(albedo · max(0, n·l) · visibility,
// visibility); light = gl_GlobalInvocationID.z + p.image.w, stored light-major (gen_direct_point).
#version 460
#include "generator_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;
layout(push_constant) uniform PushBlock { GenPush push_data; };
layout(set = 0, binding = 0) uniform samplerBuffer lattice_heights;     // R32F
layout(set = 0, binding = 1) uniform samplerBuffer lattice_attributes;  // RGBA32F, 3 per point
layout(set = 0, binding = 2) uniform samplerBuffer light_dirs;          // RGBA32F, one per light
layout(set = 0, binding = 3, rgba32f) uniform writeonly imageBuffer direct;

GenPush p;
float gen_fetch_height(int i) { return texelFetch(lattice_heights, i).x; }
vec4 gen_fetch_attr(int i) { return texelFetch(lattice_attributes, i); }
vec4 gen_fetch_direct(int i) { return vec4(0.0f); }
vec4 gen_fetch_bounce(int i) { return vec4(0.0f); }
vec4 gen_fetch_indirect(int i) { return vec4(0.0f); }
#include "generator_kernels.h"

void main() {
  p = push_data;
  ivec2 g = ivec2(gl_GlobalInvocationID.xy);
  int light = int(gl_GlobalInvocationID.z) + p.image.w;
  if (g.x >= p.grid.z || g.y >= p.grid.w || light >= p.lights.y) return;
  p.dir = texelFetch(light_dirs, light);
  int index = light * (p.grid.z * p.grid.w) + g.y * p.grid.z + g.x;
  imageStore(direct, index, gen_direct_point(g));
}
