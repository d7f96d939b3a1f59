// Deferred BTF path, G-buffer pass with 3 layers (render_gbuffer.h): the mesh pass's varyings and mip level.
#version 460
#define VKBTF_GBUFFER_LAYERS 3
#include "render_gbuffer.h"
void main() { vkbtf_gbuffer_main(); }
