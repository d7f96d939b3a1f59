// Benchmark profile of the tile-set pass: the whole shader with implicit derivatives instead of
// textureGrad (wrong mip level in quads that straddle a tile border; measures what textureGrad costs).
#version 460
#define VKBTF_FETCH_IMPLICIT
#include "render_shading.h"
void main() { vkbtf_btf_main(); }
