// A procedural vase (a thick-walled lathe: base, belly, neck, rolled lip, inside) with UVs in
// metres, for demo and test assets written as glTF by the project itself.
#pragma once
#include "io/mesh.hpp"

namespace vkbtf {

// `around` segments around the axis (≥ 3), `along` segments along the profile (≥ 8). 0.30 m tall
// on +Y from y = 0, base centre at the origin; u = angle · 0.11 m (the belly's radius), v = profile
// length from the top of the lip down, both in metres, so the material has one scale everywhere
// around the belly; tangent handedness +1 (not mirrored). 2·around·along triangles minus the
// 2·around that collapse on the axis.
[[nodiscard]] Mesh make_vase_mesh(int around = 192, int along = 96);

}  // namespace vkbtf
