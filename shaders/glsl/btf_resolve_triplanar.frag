// Deferred BTF path, resolve pass of triplanar meshes: the three blended projections (render_triplanar.h).
#version 460
#include "render_resolve.h"
#include "render_triplanar.h"
void main() { vkbtf_resolve_triplanar_main(); }
