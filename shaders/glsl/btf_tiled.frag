// BTF renderer fragment stage: a tile set on a mesh, textureLod at the level of the continuous tiling coordinate (shading code in render_shading.h).
#version 460
#define VKBTF_FETCH_LOD
#include "render_shading.h"
void main() { vkbtf_btf_main(); }
