// BTF renderer, triplanar mesh pass (render_triplanar.h): world position to clip space, the world
// normal, and the vertex's node-space position and node rotation, which the fragment stages turn
// into three projections with their own tangent frames. Vertex layout (12 floats, as the UV
// pass's): position, normal, node position x y, node position z and rotation x y z (w ≥ 0 implied).
#version 460
#include "render_interface.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_FRAME) uniform Frame { RenderFrame frame; };
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_node_xy;
layout(location = 3) in vec4 in_node_z_rotation;
layout(location = VKBTF_RENDER_VARYING_POSITION) out vec3 out_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) out vec3 out_normal;
layout(location = VKBTF_RENDER_VARYING_NODE_POSITION) out vec3 out_node_position;
layout(location = VKBTF_RENDER_VARYING_NODE_ROTATION) out vec4 out_node_rotation;

// No branch on a uniform here (btf_mesh.vert).
void main() {
  vec4 world = frame.model * vec4(in_position, 1.0);
  out_position = world.xyz;
  out_normal = normalize(mat3(frame.model) * in_normal);
  out_node_position = vec3(in_node_xy, in_node_z_rotation.x);
  vec3 r = in_node_z_rotation.yzw;
  out_node_rotation = vec4(r, sqrt(max(1.0 - dot(r, r), 0.0)));
  gl_Position = frame.view_projection * world;
}
