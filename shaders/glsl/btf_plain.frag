// Baseline for the renderer's benchmark: the same vertex stage and bindings as the BTF pass, but
// one trilinear fetch of the first layer of view 0 (its mean RGB) times a Lambert term per light.
#version 460
#include "render_interface.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_LAYERS) uniform sampler2DArray layers[VKBTF_RENDER_MAX_LAYER_IMAGES];
layout(set = 0, binding = VKBTF_RENDER_BINDING_FRAME) uniform Frame { RenderFrame frame; };
layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_view;
layout(location = 2) in vec3 in_light[VKBTF_RENDER_MAX_LIGHTS];
layout(location = 0) out vec4 out_color;

void main() {
  vec3 albedo = texture(layers[0], vec3(in_uv, 0.0)).rgb;
  vec3 radiance = vec3(0.0);
  for (int i = 0; i < int(frame.counts.x); ++i) {
    vec3 lv = in_light[i];
    vec3 intensity = frame.light_radiance[i].rgb;
    if (uint(frame.light_radiance[i].w) == VKBTF_LIGHT_POINT) intensity /= max(dot(lv, lv), 1e-20);
    radiance += intensity * albedo * max(normalize(lv).z, 0.0);
  }
  out_color = vec4(radiance, 1.0);
}
