// Benchmark profile: the mesh pass's vertex stage, rasterisation, interpolation and output with no shading.
#version 460
#include "render_interface.h"
layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_view;
layout(location = 2) in vec3 in_light[VKBTF_RENDER_MAX_LIGHTS];
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(in_uv, in_view.z + in_light[0].z, 1.0); }
