// Benchmark profile of the tile-set pass: the tiling hash and the view and light locates only (render_shading.h).
#version 460
#define VKBTF_FETCH_LOD
#define VKBTF_PROFILE_LOCATE
#include "render_shading.h"
void main() { vkbtf_btf_main(); }
