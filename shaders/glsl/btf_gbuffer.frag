// Deferred BTF path, G-buffer pass (render_gbuffer.h): the mesh pass's varyings and mip level.
#version 460
#include "render_gbuffer.h"
void main() { vkbtf_gbuffer_main(); }
