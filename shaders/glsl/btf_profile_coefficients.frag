// Benchmark profile of the tile-set pass: everything but the layer fetches (hash, locates, the lights' combined coefficients).
#version 460
#define VKBTF_FETCH_LOD
#define VKBTF_PROFILE_COEFFICIENTS
#include "render_shading.h"
void main() { vkbtf_btf_main(); }
