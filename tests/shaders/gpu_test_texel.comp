// GPU core test: reads an RGBA32F texel buffer and writes texel * scale + index to a storage buffer.
#version 460
#include "gpu_test_interface.h"
layout(local_size_x = 32) in;
layout(set = 0, binding = 0) uniform samplerBuffer texels;
layout(std430, set = 0, binding = 1) writeonly buffer Out { vec4 values[]; };
layout(push_constant) uniform Push { GpuTestTexelPush p; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < p.count) values[i] = texelFetch(texels, int(i)) * p.scale + vec4(float(i));
}
