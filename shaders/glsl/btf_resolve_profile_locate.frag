// Benchmark profile of the deferred resolve: the G-buffer reads, tiling hash and the view and light locates only.
#version 460
#define VKBTF_PROFILE_LOCATE
#include "render_resolve.h"
void main() { vkbtf_resolve_main(); }
