// GPU core test: one triangle covering the viewport, from gl_VertexIndex alone (no vertex input);
// uv (0,0) at the top-left corner of the target, (1,1) at the bottom-right.
#version 460
layout(location = 0) out vec2 uv;
void main() {
  vec2 corner = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
  uv = corner;
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
