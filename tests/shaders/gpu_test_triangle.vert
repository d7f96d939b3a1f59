// GPU core test: passes 2D clip-space positions through at the pushed depth.
#version 460
#include "gpu_test_interface.h"
layout(location = 0) in vec2 position;
layout(push_constant) uniform Push { GpuTestTrianglePush p; };
void main() { gl_Position = vec4(position, p.depth, 1.0); }
