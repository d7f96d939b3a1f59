// Delaunay triangulation of direction sets (docs/design.md §6): counts, empty circumcircles, adjacency,
// coverage of the hull, the co-circular tie-break and bad sets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "btf/directions.hpp"
#include "core/error.hpp"
#include "render/direction_triangulation.hpp"

using namespace vkbtf;
using render::DirectionTriangulation;

namespace {

double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// Convex hull by Andrew's monotone chain (strictly convex corners only), counter-clockwise.
std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<glm::dvec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 1e-12) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 1e-12) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double polygon_area(const std::vector<glm::dvec2>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

// Returns the number of adjacent triangle pairs whose four points are co-circular.
int check_triangulation(const DirectionSet& set) {
  int cocircular_pairs = 0;
  INFO("set " << set.name());
  const DirectionTriangulation tri(set);
  const auto& pts = tri.points();
  const auto& tris = tri.triangles();
  const std::size_t n = set.size();
  const auto hull = convex_hull(pts);
  const std::size_t h = hull.size();
  CHECK(tris.size() == 2 * n - 2 - h);
  CHECK(tri.hull_edges().size() == h);

  double area = 0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& v = tris[t].v;
    INFO("triangle " << t << " = " << v[0] << " " << v[1] << " " << v[2]);
    const double a2 = cross(pts[v[0]], pts[v[1]], pts[v[2]]);
    CHECK(a2 > 0);  // counter-clockwise
    CHECK(v[0] < v[1]);
    CHECK(v[0] < v[2]);
    area += 0.5 * a2;
    // Empty circumcircle: no other point strictly inside (in-circle determinant).
    for (std::size_t q = 0; q < n; ++q) {
      if (static_cast<int32_t>(q) == v[0] || static_cast<int32_t>(q) == v[1] || static_cast<int32_t>(q) == v[2])
        continue;
      double m[3][3];
      for (int i = 0; i < 3; ++i) {
        const glm::dvec2 d = pts[v[i]] - pts[q];
        m[i][0] = d.x, m[i][1] = d.y, m[i][2] = d.x * d.x + d.y * d.y;
      }
      const double incircle = m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2]) -
                              m[0][1] * (m[1][0] * m[2][2] - m[2][0] * m[1][2]) +
                              m[0][2] * (m[1][0] * m[2][1] - m[2][0] * m[1][1]);
      INFO("point " << q);
      CHECK(incircle <= 1e-12);  // > 0 means strictly inside for a counter-clockwise triangle
    }
    // Eq. 6: the weights at the triangle's own vertices are the identity.
    for (int i = 0; i < 3; ++i) {
      const auto w = tri.weights(static_cast<int32_t>(t), pts[v[i]]);
      for (int j = 0; j < 3; ++j) CHECK(w[j] == Approx(i == j ? 1.0 : 0.0).margin(1e-12));
    }
    // Adjacency: symmetric, across the same edge.
    for (int i = 0; i < 3; ++i) {
      const int32_t nb = tris[t].neighbour[i];
      const int32_t a = v[(i + 1) % 3], b = v[(i + 2) % 3];
      if (nb < 0) continue;
      REQUIRE(nb < static_cast<int32_t>(tris.size()));
      int back = -1;
      for (int j = 0; j < 3; ++j)
        if (tris[nb].v[(j + 1) % 3] == b && tris[nb].v[(j + 2) % 3] == a) back = j;
      REQUIRE(back >= 0);
      CHECK(tris[nb].neighbour[back] == static_cast<int32_t>(t));
      // Tie-break: where the four points are co-circular, the shared diagonal runs through the
      // smallest of the four indices (the cell is fanned from its smallest index).
      const int32_t far = tris[nb].v[back];
      double m[3][3];
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 d = pts[v[k]] - pts[far];
        m[k][0] = d.x, m[k][1] = d.y, m[k][2] = d.x * d.x + d.y * d.y;
      }
      const double incircle = m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2]) -
                              m[0][1] * (m[1][0] * m[2][2] - m[2][0] * m[1][2]) +
                              m[0][2] * (m[1][0] * m[2][1] - m[2][0] * m[1][1]);
      if (std::fabs(incircle) < 1e-12) {
        ++cocircular_pairs;
        CHECK(std::min(a, b) == std::min({a, b, v[i], far}));
      }
    }
  }
  CHECK(area == Approx(polygon_area(hull)).epsilon(1e-12));
  // The hull edges form one counter-clockwise loop over the hull's corners.
  const auto& he = tri.hull_edges();
  double loop_area = 0;
  for (std::size_t k = 0; k < he.size(); ++k) {
    const auto& t = tris[he[k].triangle];
    CHECK(t.neighbour[he[k].slot] == -1);
    const auto& nt = tris[he[(k + 1) % he.size()].triangle];
    CHECK(t.v[(he[k].slot + 2) % 3] == nt.v[(he[(k + 1) % he.size()].slot + 1) % 3]);
    const glm::dvec2 p = pts[t.v[(he[k].slot + 1) % 3]], q = pts[t.v[(he[k].slot + 2) % 3]];
    loop_area += 0.5 * (p.x * q.y - q.x * p.y);
  }
  CHECK(loop_area == Approx(polygon_area(hull)).epsilon(1e-12));
  return cocircular_pairs / 2;  // each pair is seen from both sides
}

}  // namespace

TEST_CASE("direction triangulation: bonn81, ubo151, test13 are Delaunay and cover the hull", "[render]") {
  CHECK(check_triangulation(bonn81()) == 0);
  CHECK(check_triangulation(ubo151()) > 0);  // the dome has co-circular cells: the tie-break matters
  CHECK(check_triangulation(test13()) > 0);
  check_triangulation(make_ring_set("offset rings", {{0, 1}, {20, 5, 10}, {50, 11, 3}, {80, 17, 1}}));
  // Aligned rings: every neighbouring pair of cells is an isosceles trapezoid, hence co-circular.
  CHECK(check_triangulation(make_ring_set("aligned", {{20, 8}, {40, 8}, {60, 8}})) > 0);
}

TEST_CASE("direction triangulation: co-circular cells are fanned from their smallest index", "[render]") {
  // Four points on one circle: both diagonals are Delaunay; the rule picks the one through index 0.
  const DirectionTriangulation sq(DirectionSet("square", {{30, 0}, {30, 90}, {30, 180}, {30, 270}}));
  REQUIRE(sq.triangles().size() == 2);
  CHECK(sq.triangles()[0].v == std::array<int32_t, 3>{0, 1, 2});
  CHECK(sq.triangles()[1].v == std::array<int32_t, 3>{0, 2, 3});
  // The same square listed from φ = 90: now the diagonal runs through φ = 90 and φ = 270.
  const DirectionTriangulation sq2(DirectionSet("square", {{30, 90}, {30, 180}, {30, 270}, {30, 0}}));
  REQUIRE(sq2.triangles().size() == 2);
  CHECK(sq2.triangles()[0].v == std::array<int32_t, 3>{0, 1, 2});
  CHECK(sq2.triangles()[1].v == std::array<int32_t, 3>{0, 2, 3});
  // A regular octagon, smallest index in the middle of the list: a fan from index 0.
  std::vector<Direction> oct;
  for (int k : {5, 6, 7, 0, 1, 2, 3, 4}) oct.push_back({45, 45.0 * k});  // index 0 is at φ = 225
  const DirectionTriangulation o(DirectionSet("octagon", oct));
  REQUIRE(o.triangles().size() == 6);
  for (const auto& t : o.triangles()) CHECK(t.v[0] == 0);
  // Deterministic: the same set gives the same triangles.
  const DirectionTriangulation a(ubo151()), b(ubo151());
  REQUIRE(a.triangles().size() == b.triangles().size());
  for (std::size_t t = 0; t < a.triangles().size(); ++t) CHECK(a.triangles()[t].v == b.triangles()[t].v);
}

TEST_CASE("direction triangulation: sets that cannot be triangulated give clear errors", "[render]") {
  CHECK_THROWS_WITH(DirectionTriangulation(DirectionSet("two", {{0, 0}, {30, 0}})),
                    Catch::Contains("two") && Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(DirectionTriangulation(DirectionSet("dup", {{0, 0}, {30, 10}, {30, 10}, {60, 100}})),
                    Catch::Contains("dup") && Catch::Contains("same point"));
  CHECK_THROWS_WITH(DirectionTriangulation(DirectionSet("line", {{0, 0}, {30, 0}, {60, 180}})),
                    Catch::Contains("line") && Catch::Contains("one line"));
}
