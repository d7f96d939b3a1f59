// Deferred BTF path, resolve pass: the BTF shading once per covered pixel (render_resolve.h).
#version 460
#include "render_resolve.h"
void main() { vkbtf_resolve_main(); }
