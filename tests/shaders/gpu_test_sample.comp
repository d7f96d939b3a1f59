// GPU core test: samples a mip-mapped 2D array texture at texel centres (given layer and lod) into a
// storage buffer, and writes (x, y, 7, 1) into a storage image.
#version 460
#include "gpu_test_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2DArray tex;
layout(std430, set = 0, binding = 1) writeonly buffer Out { vec4 values[]; };
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D target;
layout(push_constant) uniform Push { GpuTestSamplePush p; };
void main() {
  uvec2 xy = gl_GlobalInvocationID.xy;
  if (xy.x >= p.width || xy.y >= p.height) return;
  vec2 uv = (vec2(xy) + 0.5) / vec2(p.width, p.height);
  values[xy.y * p.width + xy.x] = textureLod(tex, vec3(uv, p.layer), p.lod);
  imageStore(target, ivec2(xy), vec4(float(xy.x), float(xy.y), 7.0, 1.0));
}
