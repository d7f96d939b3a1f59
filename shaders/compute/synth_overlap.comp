// Overlap sums of candidate diamond sets (docs/design.md §5, engine/synth/gpu_overlap_scorer.hpp).
// Work group g scores the four overlaps of set g / 4 in quadrant g % 4 (both horizontal colours
// h against both vertical colours v): over the band's texel pairs and the RGBA chunks of the
// bound feature part it sums |F_ah − F_bv|² and |F_ah|² (a: horizontal diamond texel, b: vertical
// diamond texel). Each of the four texels of a band position is fetched once for the four
// overlaps, and the reference norm, which does not depend on v, is summed once per h.
#version 460
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "synth_overlap_interface.h"
#define VKBTF_LOCAL_SIZE_X SYNTH_OVERLAP_LOCAL_SIZE
#include "dispatch_grid.h"

// Feature part: texel t, chunk j at element t * p.chunks + j.
layout(set = 0, binding = 0) uniform samplerBuffer features;
// Per (quadrant, band texel): texel-index offsets from the horizontal (x) and vertical (y) centre.
layout(set = 0, binding = 1) uniform isamplerBuffer band_offsets;
// Per set: texel indices (y * width + x) of the centres horizontal[0], horizontal[1], vertical[0], vertical[1].
layout(std430, set = 0, binding = 2) readonly buffer Centres { ivec4 centres[]; };
// Per group two vec4: (Σ|F_a0 − F_b0|², Σ|F_a0 − F_b1|², Σ|F_a1 − F_b0|², Σ|F_a1 − F_b1|²),
// (Σ|F_a0|², Σ|F_a1|², 0, 0).
layout(std430, set = 0, binding = 3) buffer Sums { vec4 sums[]; };
layout(push_constant) uniform Push { SynthOverlapPush p; };

shared vec4 subgroup_diffs[SYNTH_OVERLAP_LOCAL_SIZE];
shared vec2 subgroup_norms[SYNTH_OVERLAP_LOCAL_SIZE];

void main() {
  const uint group = vkbtf_linear_group();
  if (group >= p.groups) return;  // the whole group leaves: no barrier is skipped by part of it
  const uint set = group / SYNTH_OVERLAP_GROUPS_PER_SET;
  const uint quadrant = group % SYNTH_OVERLAP_GROUPS_PER_SET;
  const ivec4 c = centres[set];
  const int chunks = int(p.chunks);

  // Subgroup s takes the pairs s, s + S, s + 2S, ... (S subgroups); its lanes step together over
  // the chunks of one pair, so each subgroup reads every feature vector front to back in runs of
  // subgroup-size consecutive texels: coalesced on a GPU, cache-line sequential on lavapipe.
  // The pair loop is uniform in the subgroup, so the offset fetch needs no divergent branch.
  vec4 d00 = vec4(0), d01 = vec4(0), d10 = vec4(0), d11 = vec4(0), n0 = vec4(0), n1 = vec4(0);
  for (uint pair = gl_SubgroupID; pair < p.band_size; pair += gl_NumSubgroups) {
    const ivec2 o = texelFetch(band_offsets, int(quadrant * p.band_size + pair)).xy;
    const int a0 = (c.x + o.x) * chunks, a1 = (c.y + o.x) * chunks;
    const int b0 = (c.z + o.y) * chunks, b1 = (c.w + o.y) * chunks;
    for (int chunk = int(gl_SubgroupInvocationID); chunk < chunks; chunk += int(gl_SubgroupSize)) {
      const vec4 fa0 = texelFetch(features, a0 + chunk);
      const vec4 fa1 = texelFetch(features, a1 + chunk);
      const vec4 fb0 = texelFetch(features, b0 + chunk);
      const vec4 fb1 = texelFetch(features, b1 + chunk);
      vec4 e = fa0 - fb0;
      d00 += e * e;
      e = fa0 - fb1;
      d01 += e * e;
      e = fa1 - fb0;
      d10 += e * e;
      e = fa1 - fb1;
      d11 += e * e;
      n0 += fa0 * fa0;
      n1 += fa1 * fa1;
    }
  }

  // Reduce: subgroupAdd within each subgroup (whatever its size), then one shared-memory stage.
  const vec4 ones = vec4(1);
  const vec4 diffs = subgroupAdd(vec4(dot(d00, ones), dot(d01, ones), dot(d10, ones), dot(d11, ones)));
  const vec2 norms = subgroupAdd(vec2(dot(n0, ones), dot(n1, ones)));
  if (subgroupElect()) {
    subgroup_diffs[gl_SubgroupID] = diffs;
    subgroup_norms[gl_SubgroupID] = norms;
  }
  memoryBarrierShared();
  barrier();
  if (gl_LocalInvocationIndex == 0) {
    vec4 diff_total = vec4(0);
    vec2 norm_total = vec2(0);
    for (uint i = 0; i < gl_NumSubgroups; ++i) {
      diff_total += subgroup_diffs[i];
      norm_total += subgroup_norms[i];
    }
    const vec4 norm_slot = vec4(norm_total, 0, 0);
    const uint slot = 2 * group;
    sums[slot] = p.accumulate != 0 ? sums[slot] + diff_total : diff_total;
    sums[slot + 1] = p.accumulate != 0 ? sums[slot + 1] + norm_slot : norm_slot;
  }
}
