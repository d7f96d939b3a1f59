// Renderer test: the GLSL tiling hash (render_tiling.h) at given integer coordinates, so a test can
// compare it with engine/synth/tiling.cpp bit for bit: (horizontal colour, vertical colour, atlas
// cell column, atlas cell row) per coordinate pair.
#version 460
#define VKBTF_LOCAL_SIZE_X 64
#include "dispatch_grid.h"
#include "render_test_interface.h"
#include "render_tiling.h"
layout(std430, set = 0, binding = 0) readonly buffer Coords { ivec2 coords[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Out { ivec4 results[]; };
layout(push_constant) uniform Push { RenderTestHashPush push; };
void main() {
  uint n = vkbtf_linear_invocation();
  if (n >= push.count) return;
  ivec2 c = coords[n];
  results[n] = ivec4(vkbtf_edge_colour(0x68u, c.x, c.y, push.seed32), vkbtf_edge_colour(0x76u, c.x, c.y, push.seed32),
                     vkbtf_tile_atlas_cell(c.x, c.y, push.seed32));
}
