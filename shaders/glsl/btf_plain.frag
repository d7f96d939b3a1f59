// Baseline for the renderer's benchmark: the same vertex stage and bindings as the BTF pass, but
// one trilinear fetch of the first layer of view 0 (its mean RGB) times a Lambert term per light.
#version 460
#include "render_interface.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_LAYERS) uniform sampler2DArray layers[VKBTF_RENDER_MAX_LAYER_IMAGES];
layout(set = 0, binding = VKBTF_RENDER_BINDING_FRAME) uniform Frame { RenderFrame frame; };
layout(location = VKBTF_RENDER_VARYING_UV) in vec2 in_uv;
layout(location = VKBTF_RENDER_VARYING_POSITION) in vec3 in_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_X) in vec3 in_frame_x;
layout(location = VKBTF_RENDER_VARYING_FRAME_Y) in vec3 in_frame_y;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) in vec3 in_normal;
layout(location = 0) out vec4 out_color;

void main() {
  vec3 albedo = texture(layers[0], vec3(in_uv, 0.0)).rgb;
  vec3 radiance = vec3(0.0);
  for (int i = 0; i < int(frame.counts.x); ++i) {
    vec4 lw = frame.lights[i].vector;
    vec3 lv = lw.xyz - lw.w * in_position;
    vec3 intensity = frame.lights[i].radiance.rgb;
    if (lw.w != 0.0) intensity /= max(dot(lv, lv), 1e-20);
    radiance += intensity * albedo * max(dot(in_normal, normalize(lv)), 0.0);
  }
  out_color = vec4(radiance, 1.0);
}
