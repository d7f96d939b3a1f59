// The triplanar mapping's shading (docs/gltf.md, "Meshes without UVs"; io/mesh_triplanar.hpp):
// three planar projections of the node-space position, each with its own tangent frame (its u
// axis, a fixed node axis from the box face table, turned by the node's rotation and the draw's
// model matrix, made orthogonal to the world normal; B = cross(N, T), never mirrored) and its own
// mip level, blended by render_triplanar_weights.h. The BTF is evaluated once per projection of
// non-zero weight, in a loop of 1 to 3 steps per lane, so a block of fragments on a face aligned
// with an axis pays one evaluation. Sections, chosen by what the including stage defines:
//   VKBTF_TRIPLANAR_GBUFFER: the deferred G-buffer pass (btf_gbuffer_triplanar.frag; layout in
//     render_gbuffer.h);
//   after render_resolve.h: the deferred resolve (btf_resolve_triplanar.frag);
//   else, after render_shading.h with VKBTF_SHADING_TRIPLANAR: the forward pass (btf_mesh_triplanar.frag).
#ifndef VKBTF_RENDER_TRIPLANAR_H
#define VKBTF_RENDER_TRIPLANAR_H
#include "render_interface.h"
#include "render_lod.h"
#include "render_triplanar_weights.h"

// `q` (x, y, z, w; unit) applied to `v`.
vec3 vkbtf_rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

// Box face `face`'s (u, v) of node-space position p and the node-space direction of increasing u
// (the table of io/mesh_triplanar.hpp: +X (−z, −y), −X (z, −y), +Y (x, z), −Y (x, −z), +Z (x, −y), −Z (−x, −y)).
void vkbtf_triplanar_projection(int face, vec3 p, out vec2 uv, out vec3 u_axis) {
  int axis = face / 2;
  bool negative = face - 2 * axis == 1;
  if (axis == 0) {
    uv = vec2(negative ? p.z : -p.z, -p.y);
    u_axis = vec3(0.0, 0.0, negative ? 1.0 : -1.0);
  } else if (axis == 1) {
    uv = vec2(p.x, negative ? -p.z : p.z);
    u_axis = vec3(1.0, 0.0, 0.0);
  } else {
    uv = vec2(negative ? -p.x : p.x, -p.y);
    u_axis = vec3(negative ? -1.0 : 1.0, 0.0, 0.0);
  }
}

// The mip level of each projection's material uv (uv scale `scale`; the rotation and the face's
// signs keep lengths): in uniform control flow (screen-space derivatives).
vec3 vkbtf_triplanar_lods(vec3 p, float scale, ivec2 size) {
  return vec3(vkbtf_uv_lod(scale * p.zy, size), vkbtf_uv_lod(scale * p.xz, size), vkbtf_uv_lod(scale * p.xy, size));
}

#if defined(VKBTF_TRIPLANAR_GBUFFER)
#include "render_gbuffer.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_FRAME) uniform Frame { RenderFrame frame; };
layout(location = VKBTF_RENDER_VARYING_POSITION) in vec3 in_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) in vec3 in_normal;
layout(location = VKBTF_RENDER_VARYING_NODE_POSITION) in vec3 in_node_position;
layout(location = VKBTF_RENDER_VARYING_NODE_ROTATION) in vec4 in_node_rotation;

void vkbtf_gbuffer_triplanar_main() {
  vec3 lods = vkbtf_triplanar_lods(in_node_position, length(frame.uv_transform.xy), textureSize(layers[0], 0).xy);
  out_g0 = vec4(in_node_position, in_position.x);
  out_g1 = vec4(in_position.yz, in_normal.xy);
  out_g2 = vec4(in_normal.z, lods);
  out_g3 = in_node_rotation;
}
#else

// The radiance at the shading point (point_position already set) of node-space position p, node
// rotation q, interpolated world normal and the projections' mip levels.
vec3 vkbtf_shade_triplanar(vec3 p, vec4 q, vec3 normal, vec3 lods) {
  vec3 N = normalize(normal);
  mat3 model = mat3(frame.model);  // rotation and uniform scale: its transpose maps normals back
  vec4 r = normalize(q);
  vec3 node_normal = vkbtf_rotate(vec4(-r.xyz, r.w), transpose(model) * N);
  vec3 w = vkbtf_triplanar_weights(node_normal);
  vec2 rot = normalize(frame.uv_transform.xy);  // (cos r, sin r) of the material rotation
  // The projections of non-zero weight in axis order, and their number: a loop of 1 to 3 steps per
  // lane (lavapipe runs a loop until no lane wants another step, but a branch, or a loop of 0 or 1
  // steps that the compiler turns into one, on both sides: three such blocks cost three
  // evaluations everywhere).
  bool use_x = w.x > 0.0, use_y = w.y > 0.0;
  int count = int(use_x) + int(use_y) + int(w.z > 0.0);
  int first = use_x ? 0 : (use_y ? 1 : 2), second = use_x && use_y ? 1 : 2;
  vec3 radiance = vec3(0.0);
  for (int k = 0; k < count; ++k) {
    int a = k == 0 ? first : (k == 1 ? second : 2);
    vec2 uv;
    vec3 u_axis;
    vkbtf_triplanar_projection(vkbtf_triplanar_face(node_normal, a), p, uv, u_axis);
    vec3 t = model * vkbtf_rotate(r, u_axis);
    vec3 T = normalize(t - N * dot(N, t));
    vec3 B = cross(N, T);
    // The frame rows as btf_mesh.vert builds them, the material rotation included.
    frame_x = rot.x * T + rot.y * B;
    frame_y = -rot.y * T + rot.x * B;
    frame_z = N;
    fetch_lod = lods[a];
    any_light = false;
    vec2 material_uv = vec2(frame.uv_transform.x * uv.x - frame.uv_transform.y * uv.y,
                            frame.uv_transform.y * uv.x + frame.uv_transform.x * uv.y);
    radiance += w[a] * vkbtf_shade_uv(material_uv);
  }
  return radiance;
}

#if defined(VKBTF_RENDER_RESOLVE_H)
void vkbtf_resolve_triplanar_main() {
  vec4 g0, g1, g2, g3;
  vkbtf_read_gbuffer(g0, g1, g2, g3);
  point_position = vec3(g0.w, g1.xy);
  out_color = vec4(vkbtf_shade_triplanar(g0.xyz, g3, vec3(g1.zw, g2.x), g2.yzw), 1.0);
}
#else
layout(location = VKBTF_RENDER_VARYING_POSITION) in vec3 in_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) in vec3 in_normal;
layout(location = VKBTF_RENDER_VARYING_NODE_POSITION) in vec3 in_node_position;
layout(location = VKBTF_RENDER_VARYING_NODE_ROTATION) in vec4 in_node_rotation;

void vkbtf_triplanar_forward_main() {
  point_position = in_position;
  vec3 lods = vkbtf_triplanar_lods(in_node_position, length(frame.uv_transform.xy), textureSize(layers[0], 0).xy);
  out_color = vec4(vkbtf_shade_triplanar(in_node_position, in_node_rotation, in_normal, lods), 1.0);
}
#endif
#endif

#endif
