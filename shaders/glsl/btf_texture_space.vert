// BTF renderer, texture-space pass: one triangle covering the material's texel grid (uv (0,0) at
// the top-left), the local frame the identity and the position 0, so the frame block's camera
// (w = 0: the forced local view direction) and its directional lights are already local.
#version 460
#include "render_interface.h"
layout(location = VKBTF_RENDER_VARYING_UV) out vec2 out_uv;
layout(location = VKBTF_RENDER_VARYING_POSITION) out vec3 out_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_X) out vec3 out_frame_x;
layout(location = VKBTF_RENDER_VARYING_FRAME_Y) out vec3 out_frame_y;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) out vec3 out_frame_z;

void main() {
  vec2 corner = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
  out_uv = corner;
  out_position = vec3(0.0);
  out_frame_x = vec3(1.0, 0.0, 0.0);
  out_frame_y = vec3(0.0, 1.0, 0.0);
  out_frame_z = vec3(0.0, 0.0, 1.0);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
