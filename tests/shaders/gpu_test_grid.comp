// GPU core test: one invocation per work group writes kScale * (linear group index) + 1, so a
// dispatch over a 2D grid of more than 65535 groups can be checked element by element; kScale is a
// specialisation constant (3 unless set).
#version 460
#define VKBTF_LOCAL_SIZE_X 1
#include "dispatch_grid.h"
#include "gpu_test_interface.h"
layout(std430, set = 0, binding = 0) writeonly buffer Out { uint ids[]; };
layout(push_constant) uniform Push { GpuTestGridPush p; };
layout(constant_id = 0) const uint kScale = 3u;
void main() {
  uint g = vkbtf_linear_group();
  if (g < p.count) ids[g] = kScale * g + 1u;
}
