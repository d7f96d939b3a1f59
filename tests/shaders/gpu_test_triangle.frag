// GPU core test: a flat pushed colour.
#version 460
#include "gpu_test_interface.h"
layout(location = 0) out vec4 color;
layout(push_constant) uniform Push { GpuTestTrianglePush p; };
void main() { color = p.color; }
