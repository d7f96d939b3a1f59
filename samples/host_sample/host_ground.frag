#version 460
// A two-colour checkerboard of 1 x 1 world-unit squares (linear colours; the target is sRGB).
layout(location = 0) in vec2 ground_xz;
layout(location = 0) out vec4 colour;
void main() {
  const ivec2 cell = ivec2(floor(ground_xz));
  const bool odd = ((cell.x + cell.y) & 1) != 0;
  colour = odd ? vec4(0.05, 0.30, 0.05, 1.0) : vec4(0.20, 0.60, 0.20, 1.0);
}
