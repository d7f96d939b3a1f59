// Fills a storage buffer with value + index: the smallest compute shader, used by the GPU core tests.
#version 460
#include "fill_interface.h"
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) writeonly buffer Out { float values[]; };
layout(push_constant) uniform Push { FillPush p; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < p.count) values[i] = p.value + float(i);
}
