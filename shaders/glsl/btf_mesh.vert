// BTF renderer, mesh pass: world position to clip space, and what the fragment stage needs to put
// any direction in the BTF's local frame (docs/design.md §2: +x along increasing u, +y along
// decreasing v, +z the normal, handedness from tangent.w, rotated with the material's uv
// rotation): the world position and the rows of the world → local matrix. Nothing here depends on
// the lights, so the light list has no limit from the varyings.
#version 460
#include "render_interface.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_FRAME) uniform Frame { RenderFrame frame; };
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;
layout(location = VKBTF_RENDER_VARYING_UV) out vec2 out_uv;
layout(location = VKBTF_RENDER_VARYING_POSITION) out vec3 out_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_X) out vec3 out_frame_x;
layout(location = VKBTF_RENDER_VARYING_FRAME_Y) out vec3 out_frame_y;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) out vec3 out_frame_z;

// No branch on a uniform here: lavapipe (Mesa 22.3) inlines such a uniform and compiles the vertex
// shader again at every draw, keeping each copy until the device is destroyed (docs/reliability.md, Soak).
void main() {
  vec4 world = frame.model * vec4(in_position, 1.0);
  mat3 m3 = mat3(frame.model);
  vec3 N = normalize(m3 * in_normal);
  vec3 t = m3 * in_tangent.xyz;
  vec3 T = normalize(t - N * dot(N, t));
  vec3 B = in_tangent.w * cross(N, T);
  vec2 rot = normalize(frame.uv_transform.xy);  // (cos r, sin r) of the material rotation
  vec2 uv = in_uv;
  out_uv = vec2(frame.uv_transform.x * uv.x - frame.uv_transform.y * uv.y,
                frame.uv_transform.y * uv.x + frame.uv_transform.x * uv.y);
  out_position = world.xyz;
  // A world vector d in the mesh frame is (d·T, d·B, d·N); the material frame's +x follows
  // increasing rotated u: (cos r·x + sin r·y, −sin r·x + cos r·y, z). These are its rows.
  out_frame_x = rot.x * T + rot.y * B;
  out_frame_y = -rot.y * T + rot.x * B;
  out_frame_z = N;
  gl_Position = frame.view_projection * world;
}
