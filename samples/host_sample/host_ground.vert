#version 460
// The sample host's own geometry: a ground square at height y = -1 (x, z in -3 .. 3), two
// triangles from gl_VertexIndex, transformed by the host's world -> clip matrix.
layout(push_constant) uniform Push {
  mat4 view_projection;
} push;
layout(location = 0) out vec2 ground_xz;
void main() {
  const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(-1, 1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(1, -1));
  ground_xz = corners[gl_VertexIndex] * 3.0;
  gl_Position = push.view_projection * vec4(ground_xz.x, -1.0, ground_xz.y, 1.0);
}
