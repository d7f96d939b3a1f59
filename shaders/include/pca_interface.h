// Push constants of pca_inner_products.comp (shared between GLSL and C++): inner products of two
// sets of columns held in RGBA32F texel buffers, tiled 8 × 8 columns per work group.
#ifndef VKBTF_PCA_INTERFACE_H
#define VKBTF_PCA_INTERFACE_H
#include "interface_common.h"
#define VKBTF_PCA_TILE 8u        // columns per tile side: a group computes 8 × 8 inner products (fixed by the shader)
#define VKBTF_PCA_GROUP_SIZE 64u // invocations per work group
VKBTF_INTERFACE_BEGIN
struct PcaInnerPush {
  uint texels_per_column;  // Q = ceil(P / 4); column c occupies texels [c·Q, (c+1)·Q)
  uint columns_a;          // columns in texel buffer a
  uint columns_b;          // columns in texel buffer b
  uint tiles_a;            // ceil(columns_a / 8)
  uint tiles_b;            // ceil(columns_b / 8)
  uint chunks;             // the Q texels are split into this many chunks, one group each
  uint chunk_texels;       // texels per chunk
  uint symmetric;          // 1: a and b are the same columns, tiles below the diagonal are skipped
};
VKBTF_ASSERT_SIZE(PcaInnerPush, 32);
VKBTF_INTERFACE_END
#endif
