// Delaunay triangulation of a direction set in the projected disk (docs/design.md §6): triangles,
// the per-triangle inverse matrices of eq. 6 for exact barycentric weights, and adjacency.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "btf/directions.hpp"

namespace vkbtf::render {

// (x, y) = (sinθ cosφ, sinθ sinφ): the disk a direction set is triangulated in.
[[nodiscard]] glm::dvec2 project_to_disk(const Direction& d);

// One Delaunay triangle. `v` are direction indices in counter-clockwise order in the disk, the
// smallest index first. `inv` is the inverse of [[x0 x1 x2], [y0 y1 y2], [1 1 1]] (row-major), so
// the barycentric weight of v[i] at a point p is inv[i][0]·p.x + inv[i][1]·p.y + inv[i][2].
// `neighbour[i]` is the triangle across the edge opposite v[i] (the edge v[i+1] → v[i+2]), −1 on
// the hull; w_i < 0 means the point lies beyond exactly that edge.
struct DirectionTriangle {
  std::array<int32_t, 3> v{};
  std::array<std::array<double, 3>, 3> inv{};
  std::array<int32_t, 3> neighbour{-1, -1, -1};
};

// An edge of the convex hull, in counter-clockwise order around the hull: `triangle` owns it as
// the edge opposite its vertex slot `slot`; it runs from v[slot+1] to v[slot+2].
struct HullEdge {
  int32_t triangle = -1;
  int32_t slot = -1;
};

class DirectionTriangulation {
 public:
  // Triangulates with libqhull_r ("d Qt Qbb Qc Qz"), then applies the fixed tie-break for
  // co-circular points (see the .cpp and docs/rendering-geometry.md). vkbtf::Error if the set has
  // fewer than 3 directions, two directions that project to the same point, or no area.
  explicit DirectionTriangulation(const DirectionSet& set);

  [[nodiscard]] const std::string& set_name() const { return set_name_; }
  [[nodiscard]] std::size_t point_count() const { return points_.size(); }
  [[nodiscard]] const std::vector<glm::dvec2>& points() const { return points_; }
  [[nodiscard]] const std::vector<DirectionTriangle>& triangles() const { return triangles_; }
  // Hull edges in counter-clockwise order; hull_edges()[k] ends where hull_edges()[k+1] starts.
  [[nodiscard]] const std::vector<HullEdge>& hull_edges() const { return hull_; }

  // Barycentric weights of point p in triangle t (eq. 6), not clamped.
  [[nodiscard]] std::array<double, 3> weights(int32_t t, glm::dvec2 p) const;

 private:
  void retriangulate_cocircular_cells();
  void canonicalise_and_connect();

  std::string set_name_;
  std::vector<glm::dvec2> points_;
  std::vector<DirectionTriangle> triangles_;
  std::vector<HullEdge> hull_;
};

}  // namespace vkbtf::render
