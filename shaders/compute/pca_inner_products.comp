// Inner products of two column sets over all P values of a view: out(i, j) = Σ_q a_i[q] · b_j[q].
// The PCA uses it for the Gram matrix G = X'ᵀX' (a = b = the centred images) and for the
// projection B = ẼᵀX' and S = ẼᵀẼ (a = the stored eigen-textures). Each work group owns one
// 8 × 8 tile of column pairs and one chunk of texels; each invocation accumulates its share in
// float, the group reduces with subgroupAdd and one shared-memory stage, and writes 64 partial
// sums. The CPU adds the partials of all chunks in double. Groups are numbered chunk-major (all
// tiles of chunk 0, then of chunk 1, …), so consecutive groups reuse the same chunk of every
// column from the cache instead of streaming the whole view once per tile.
#version 460
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "pca_interface.h"
#define VKBTF_LOCAL_SIZE_X 64
#include "dispatch_grid.h"

layout(set = 0, binding = 0) uniform samplerBuffer columns_a;
layout(set = 0, binding = 1) uniform samplerBuffer columns_b;
layout(std430, set = 0, binding = 2) writeonly buffer Partials { float partials[]; };
layout(push_constant) uniform Push { PcaInnerPush p; };

// The 8 × 8 tile is four 4 × 4 blocks held in named mat4 accumulators (no arrays: an indexed
// local array costs a scratch-memory access per use on llvmpipe). For 4 columns a_0..a_3 in the
// columns of A and b_0..b_3 in B, (Aᵀ B)[j][i] = a_i · b_j.
// One row per subgroup: there are at most 64 subgroups in a group of 64 invocations.
shared vec4 subgroup_sums[VKBTF_PCA_GROUP_SIZE][16];

vec4 fetch_a(uint column, uint q) {
  return column < p.columns_a ? texelFetch(columns_a, int(column * p.texels_per_column + q)) : vec4(0.0);
}
vec4 fetch_b(uint column, uint q) {
  return column < p.columns_b ? texelFetch(columns_b, int(column * p.texels_per_column + q)) : vec4(0.0);
}

void main() {
  const uint group = vkbtf_linear_group();
  if (group >= p.tiles_a * p.tiles_b * p.chunks) return;  // uniform over the group
  const uint tiles = p.tiles_a * p.tiles_b;
  const uint tile = group % tiles;
  const uint chunk = group / tiles;
  const uint ta = tile / p.tiles_b;
  const uint tb = tile % p.tiles_b;
  if (p.symmetric != 0u && ta > tb) return;  // uniform over the group

  const uint a0 = ta * 8u, b0 = tb * 8u;
  mat4 acc00 = mat4(0.0), acc01 = mat4(0.0), acc10 = mat4(0.0), acc11 = mat4(0.0);
  const uint begin = chunk * p.chunk_texels;
  const uint end = min(begin + p.chunk_texels, p.texels_per_column);
  for (uint q = begin + gl_LocalInvocationIndex; q < end; q += VKBTF_PCA_GROUP_SIZE) {
    const mat4 A0 = mat4(fetch_a(a0, q), fetch_a(a0 + 1u, q), fetch_a(a0 + 2u, q), fetch_a(a0 + 3u, q));
    const mat4 A1 = mat4(fetch_a(a0 + 4u, q), fetch_a(a0 + 5u, q), fetch_a(a0 + 6u, q), fetch_a(a0 + 7u, q));
    const mat4 B0 = mat4(fetch_b(b0, q), fetch_b(b0 + 1u, q), fetch_b(b0 + 2u, q), fetch_b(b0 + 3u, q));
    const mat4 B1 = mat4(fetch_b(b0 + 4u, q), fetch_b(b0 + 5u, q), fetch_b(b0 + 6u, q), fetch_b(b0 + 7u, q));
    const mat4 tA0 = transpose(A0), tA1 = transpose(A1);
    acc00 += tA0 * B0;
    acc01 += tA0 * B1;
    acc10 += tA1 * B0;
    acc11 += tA1 * B1;
  }
  // Partial k = i * 8 + j is a_i · b_j: block (i / 4, j / 4), column j % 4, row i % 4. Stored as
  // 16 vec4: index (block_row * 2 + block_col) * 4 + column.
  vec4 sums[16] = vec4[16](acc00[0], acc00[1], acc00[2], acc00[3], acc01[0], acc01[1], acc01[2], acc01[3],
                           acc10[0], acc10[1], acc10[2], acc10[3], acc11[0], acc11[1], acc11[2], acc11[3]);
  for (uint v = 0u; v < 16u; ++v) {
    const vec4 s = subgroupAdd(sums[v]);
    if (subgroupElect()) subgroup_sums[gl_SubgroupID][v] = s;
  }
  barrier();
  if (gl_LocalInvocationIndex < 64u) {
    const uint i = gl_LocalInvocationIndex / 8u, j = gl_LocalInvocationIndex % 8u;
    const uint v = ((i / 4u) * 2u + j / 4u) * 4u + j % 4u;
    float total = 0.0;
    for (uint s = 0u; s < gl_NumSubgroups; ++s) total += subgroup_sums[s][v][i % 4u];
    partials[(tile * p.chunks + chunk) * 64u + gl_LocalInvocationIndex] = total;
  }
}
