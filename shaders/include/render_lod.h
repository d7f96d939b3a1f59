// The mip level of the BTF layers at a fragment, shared by the forward passes (render_shading.h)
// and the deferred G-buffer pass (btf_gbuffer_*.frag), which stores it for the resolve.
#ifndef VKBTF_RENDER_LOD_H
#define VKBTF_RENDER_LOD_H

// λ = log2 of the longer screen-space footprint axis of the material uv in texels of level 0
// (`size`), the Vulkan formula without anisotropy.
float vkbtf_uv_lod(vec2 uv, ivec2 size) {
  vec2 dx = dFdx(uv) * vec2(size), dy = dFdy(uv) * vec2(size);
  return 0.5 * log2(max(dot(dx, dx), dot(dy, dy)));
}

#endif
