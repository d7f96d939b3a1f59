// Deferred BTF path, resolve pass: one triangle covering the target (the stencil test keeps the
// pixels of one draw); the fragment stage reads its inputs from the G-buffer at gl_FragCoord.
#version 460
void main() {
  vec2 corner = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
