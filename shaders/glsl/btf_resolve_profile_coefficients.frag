// Benchmark profile of the deferred resolve: everything but the layer fetches (+ the lights' combined coefficients).
#version 460
#define VKBTF_PROFILE_COEFFICIENTS
#include "render_resolve.h"
void main() { vkbtf_resolve_main(); }
