// BTF renderer fragment stage: the triplanar mapping's forward pass, compressed materials and tile
// sets alike, textureLod at each projection's level (render_triplanar.h).
#version 460
#define VKBTF_FETCH_LOD
#define VKBTF_SHADING_TRIPLANAR
#include "render_shading.h"
#include "render_triplanar.h"
void main() { vkbtf_triplanar_forward_main(); }
