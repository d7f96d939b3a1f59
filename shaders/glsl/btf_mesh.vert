// BTF renderer, mesh pass: world position to clip space, and the view and light vectors in the
// BTF's local frame (docs/design.md §2: +x along increasing u, +y along decreasing v, +z the normal,
// handedness from tangent.w), rotated with the material's uv rotation.
#version 460
#include "render_interface.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_FRAME) uniform Frame { RenderFrame frame; };
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;
layout(location = 0) out vec2 out_uv;
layout(location = 1) out vec3 out_view;
layout(location = 2) out vec3 out_light[VKBTF_RENDER_MAX_LIGHTS];

vec3 T, B, N;
vec2 rot;  // (cos r, sin r) of the material rotation

vec3 to_local(vec3 d) {
  vec3 l = vec3(dot(d, T), dot(d, B), dot(d, N));
  // Mesh-frame (x, y) -> material frame: the material's +x follows increasing rotated u.
  return vec3(rot.x * l.x + rot.y * l.y, -rot.y * l.x + rot.x * l.y, l.z);
}

void main() {
  vec4 world = frame.model * vec4(in_position, 1.0);
  mat3 m3 = mat3(frame.model);
  N = normalize(m3 * in_normal);
  vec3 t = m3 * in_tangent.xyz;
  T = normalize(t - N * dot(N, t));
  B = in_tangent.w * cross(N, T);
  rot = normalize(frame.uv_transform.xy);
  vec2 uv = in_uv;
  out_uv = vec2(frame.uv_transform.x * uv.x - frame.uv_transform.y * uv.y,
                frame.uv_transform.y * uv.x + frame.uv_transform.x * uv.y);
  // w is 1 (a position) or 0 (a direction), so this is the camera vector without a branch on a
  // uniform: lavapipe (Mesa 22.3) inlines such a uniform and compiles the vertex shader again at
  // every draw, keeping each copy until the device is destroyed (docs/reliability.md, Soak).
  out_view = to_local(frame.camera_position.xyz - frame.camera_position.w * world.xyz);
  for (int i = 0; i < VKBTF_RENDER_MAX_LIGHTS; ++i) {
    vec3 lv = frame.light_vector[i].xyz;
    out_light[i] = to_local(uint(frame.light_radiance[i].w) == VKBTF_LIGHT_POINT ? lv - world.xyz : lv);
  }
  gl_Position = frame.view_projection * world;
}
