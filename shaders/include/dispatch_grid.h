// GLSL (compute shaders only): the work-group size of a 1D compute shader and the linear
// work-group and invocation index of a dispatch made with vkbtf::gpu::dispatch_groups, which lays
// groups out on a 2D grid (x fastest). The shader defines VKBTF_LOCAL_SIZE_X before including this
// header and declares no local_size of its own: the header declares it, so the invocation index
// cannot read a work-group size that is not declared yet.
#ifndef VKBTF_DISPATCH_GRID_H
#define VKBTF_DISPATCH_GRID_H
#ifndef __cplusplus
#ifndef VKBTF_LOCAL_SIZE_X
#error "define VKBTF_LOCAL_SIZE_X (the work-group size) before including dispatch_grid.h"
#endif
layout(local_size_x = VKBTF_LOCAL_SIZE_X) in;
uint vkbtf_linear_group() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }
uint vkbtf_linear_invocation() { return vkbtf_linear_group() * uint(VKBTF_LOCAL_SIZE_X) + gl_LocalInvocationIndex; }
#endif
#endif
