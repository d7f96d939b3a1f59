// The material's physical size on a surface: from a file's texel size (mm) and the mesh's uv
// density, the --uv-scale that makes one texel cover that size. World units are metres (glTF's
// convention; the built-in meshes use the same units).
#pragma once
#include "io/mesh.hpp"

namespace vkbtf::render {

// sqrt(Σ world area / Σ uv area) over the triangles (metres of surface per uv unit, on average; a
// triplanar mesh: per unit of node space, its uv unit);
// vkbtf::Error "NAME: ..." when the mesh has no triangle with a non-zero uv area.
[[nodiscard]] double mesh_metres_per_uv(const Mesh& mesh);

// Material repeats per mesh uv unit so that one texel of a material `width_texels` wide covers
// texel_size_mm on the surface: mesh_metres_per_uv · 1000 / (width_texels · texel_size_mm).
[[nodiscard]] double physical_uv_scale(const Mesh& mesh, double texel_size_mm, unsigned width_texels);

}  // namespace vkbtf::render
