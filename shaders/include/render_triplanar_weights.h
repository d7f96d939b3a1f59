// The triplanar mapping's blend weights (docs/gltf.md, "Meshes without UVs"), one source for the
// shaders (render_triplanar.h) and C++ (tests): from the normal n in the node's axes,
//   w_a ∝ max(|n_a| / |n| − δ, 0)^k, δ = VKBTF_TRIPLANAR_DELTA, k = 4,
// normalised to sum 1, then every weight below VKBTF_TRIPLANAR_CUT set to 0 and the rest
// renormalised, so most of a curved surface (66 % of all normal directions) and all of a flat face
// aligned with an axis take one projection. Normals within about 34° of an axis (|n_b| / |n_a| <
// 0.67 towards one other axis) take that axis alone; along the 45° line between two axes the two
// weigh 1/2 each; along a body diagonal the three weigh 1/3. Projection a shows the box face of n_a's sign (0 +X, 1 −X, 2 +Y, ...).
#ifndef VKBTF_RENDER_TRIPLANAR_WEIGHTS_H
#define VKBTF_RENDER_TRIPLANAR_WEIGHTS_H

#define VKBTF_TRIPLANAR_DELTA 0.45
#define VKBTF_TRIPLANAR_CUT 0.01

#ifdef __cplusplus
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
namespace vkbtf::gpu_interface {
using glm::vec3;
#define VKBTF_SHARED_FUNCTION inline
#else
#define VKBTF_SHARED_FUNCTION
#endif

// The three weights (x, y, z projections); a zero normal gives the +Y projection alone.
VKBTF_SHARED_FUNCTION vec3 vkbtf_triplanar_weights(vec3 n) {
  float len = length(n);
  if (!(len > 1e-30f)) return vec3(0.0f, 1.0f, 0.0f);
  vec3 a = max(abs(n) / len - vec3(float(VKBTF_TRIPLANAR_DELTA)), vec3(0.0f));
  vec3 p = a * a;
  p = p * p;
  vec3 w = p / (p.x + p.y + p.z);
  w = w * step(vec3(float(VKBTF_TRIPLANAR_CUT)), w);
  return w / (w.x + w.y + w.z);
}

// The box face projection `axis` (0, 1, 2) shows: 2·axis for a positive n_axis, 2·axis + 1 else.
VKBTF_SHARED_FUNCTION int vkbtf_triplanar_face(vec3 n, int axis) { return 2 * axis + (n[axis] >= 0.0f ? 0 : 1); }

#ifdef __cplusplus
}  // namespace vkbtf::gpu_interface
#endif
#undef VKBTF_SHARED_FUNCTION
#endif
