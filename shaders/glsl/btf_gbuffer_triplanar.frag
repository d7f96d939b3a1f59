// Deferred BTF path, G-buffer pass of triplanar meshes (render_gbuffer.h's triplanar layout).
#version 460
#define VKBTF_TRIPLANAR_GBUFFER
#include "render_triplanar.h"
void main() { vkbtf_gbuffer_triplanar_main(); }
