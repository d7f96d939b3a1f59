// Interface of synth_overlap.comp (the GPU overlap scorer, engine/synth/gpu_overlap_scorer.hpp),
// shared between GLSL and C++: work-group size, groups per candidate set, push constants.
#ifndef VKBTF_SYNTH_OVERLAP_INTERFACE_H
#define VKBTF_SYNTH_OVERLAP_INTERFACE_H
#include "interface_common.h"
// Invocations per work group; one group per (set, quadrant), two vec4 of sums each.
#define SYNTH_OVERLAP_LOCAL_SIZE 64
#define SYNTH_OVERLAP_GROUPS_PER_SET 4
#define SYNTH_OVERLAP_SUMS_PER_GROUP 2
VKBTF_INTERFACE_BEGIN
struct SynthOverlapPush {
  uint groups;      // work groups with work: sets of the batch * SYNTH_OVERLAP_GROUPS_PER_SET
  uint band_size;   // texel pairs per overlap (TileGeometry::band().size())
  uint chunks;      // RGBA chunks per texel in the bound feature part
  uint accumulate;  // 0: write the sums; 1: add them to the sums of earlier parts
};
VKBTF_ASSERT_SIZE(SynthOverlapPush, 16);
VKBTF_INTERFACE_END
#endif
