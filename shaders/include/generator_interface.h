// The generator's GPU/CPU interface (generate_*.comp and engine/btf/generator): push constants
// and the per-texel hit record. The same structs are used by the CPU reference.
#ifndef VKBTF_GENERATOR_INTERFACE_H
#define VKBTF_GENERATOR_INTERFACE_H
#include "interface_common.h"
#ifdef __cplusplus
namespace vkbtf::gpu_interface { using glm::vec3; }
#endif
VKBTF_INTERFACE_BEGIN

// Frames are ivec4(origin column, origin row, width, height): the absolute texel (column, row)
// of index (0, 0) and the size. Texel (c, r) of the image has its centre at (c + 0.5, r + 0.5).
struct GenPush {
  ivec4 lattice;    // the surface lattice (heights and attributes)
  ivec4 grid;       // the direct grid (visibility, direct radiance): receivers grown by the bounce margin
  ivec4 receivers;  // the receiver grid (indirect irradiance): the image grown by the view margin
  ivec4 image;      // image width, height, hit-march steps, first light of this dispatch
  ivec4 lights;     // lights in this dispatch, lights in the stores, bounce rays per point, 0
  vec4 dir;         // the view (hit and shade kernels) or the light (shadow kernel): unit x, y, z;
                    // for a light, w = rise per texel of the lamp disc's lowest rim
  vec4 params;      // march top (above every height), shadow softness, shadow step, lamp radius (rad; 0: a point)
  vec4 bounce;      // surround irradiance, 1 with indirect light (0: direct only), bounce reach, ray offset
};
VKBTF_ASSERT_SIZE(GenPush, 128);

// What the view ray sees at one output texel: the surface attributes interpolated at the hit,
// with the shading frame and n·v finished once per view.
struct GenHit {
  vec4 albedo_ks;  // albedo RGB, glossy weight
  vec4 normal_u;   // unit normal (sample frame), hit column (absolute, continuous)
  vec4 tangent_r;  // unit tangent perpendicular to the normal, hit row
  vec4 lobe;       // roughness along and across the tangent, hit height, max(n·v, 0.1)
};
VKBTF_ASSERT_SIZE(GenHit, 64);

VKBTF_INTERFACE_END
#endif
