// Locating a direction in a triangulated direction set (docs/design.md §6): the triangle lookup
// cubemap, then exact eq. 6 weights with walking across edges and clamping to the hull. The data
// is packed exactly as the fragment shader reads it, and locate() is the shader's algorithm.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/direction_triangulation.hpp"

namespace vkbtf::render {

// One located direction: the triangle, its three direction indices and their weights (>= 0, sum
// 1). `clamped` is true when the point was outside the hull (or below the horizon) and was moved
// to the nearest point of the hull; then at most two weights are non-zero.
template <typename Real>
struct DirectionWeights {
  int32_t triangle = -1;
  std::array<int32_t, 3> vertex{};
  std::array<Real, 3> weight{};
  bool clamped = false;
  int walk_steps = 0;  // edges crossed inside the hull plus hull edges walked along
};

// Point of the projected disk a direction is looked up at: (x, y) of the normalised direction
// above the horizon; below it (z < 0) the horizon point of the same azimuth, (x, y)/|(x, y)|
// (straight down, x = y = 0, looks up the centre).
template <typename Real>
[[nodiscard]] glm::vec<2, Real, glm::defaultp> lookup_point(glm::vec<3, Real, glm::defaultp> dir);

// Cubemap texel of a direction, by the Vulkan cube face selection rules (major axis; ties go to
// x, then y): returns (face, column, row); face 0..5 = +X, −X, +Y, −Y, +Z, −Z.
[[nodiscard]] std::array<int, 3> cube_texel(glm::dvec3 dir, int face_size);
// The direction through the centre of a cubemap texel (not normalised).
[[nodiscard]] glm::dvec3 cube_texel_direction(int face, int column, int row, int face_size);

class DirectionLookup {
 public:
  static constexpr int kDefaultFaceSize = 32;
  static constexpr int kMaxWalkSteps = 16;  // edges crossed inside the hull, then along it (each)

  explicit DirectionLookup(const DirectionTriangulation& tri, int face_size = kDefaultFaceSize);

  [[nodiscard]] int face_size() const { return face_size_; }
  [[nodiscard]] int triangle_count() const { return triangle_count_; }
  [[nodiscard]] int hull_edge_count() const { return hull_count_; }

  // R32_UINT cubemap, 6 layers (+X, −X, +Y, −Y, +Z, −Z) of face_size² texels, rows top to bottom:
  // texel (face, column, row) is at (face · N + row) · N + column. Each is a triangle index.
  [[nodiscard]] const std::vector<uint32_t>& cubemap() const { return cubemap_; }
  // RGBA32F texel buffer, 4 floats a texel (layout in docs/rendering-geometry.md):
  //   texel 0: (triangle count T, hull edge count H, face size N, 0)
  //   texel 1 + 4t + i, i < 3: (row i of the eq. 6 inverse, float(vertex i))
  //   texel 1 + 4t + 3: neighbours across the edges opposite vertex 0, 1, 2 as floats: a triangle
  //                     index, or −1 − k for hull edge k; w = 0
  //   texel 1 + 4T + 2k: hull edge k from a to b: (a.x, a.y, b.x, b.y)
  //   texel 1 + 4T + 2k + 1: (float(triangle), float(slot), float(vertex a), float(vertex b)), slot = the
  //                          vertex opposite it; a, b = the direction indices of its ends
  [[nodiscard]] const std::vector<float>& geometry_texels() const { return texels_f_; }
  [[nodiscard]] std::size_t geometry_texel_count() const { return texels_f_.size() / 4; }

  // The shader's algorithm in double precision on the same layout (the exact reference)...
  [[nodiscard]] DirectionWeights<double> locate(glm::dvec3 dir) const;
  // ...and in single precision on the float texels, as the GPU runs it.
  [[nodiscard]] DirectionWeights<float> locate_float(glm::vec3 dir) const;

 private:
  int face_size_;
  int triangle_count_;
  int hull_count_;
  std::vector<uint32_t> cubemap_;
  std::vector<double> texels_d_;
  std::vector<float> texels_f_;
};

}  // namespace vkbtf::render
