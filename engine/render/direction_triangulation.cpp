// Delaunay triangulation of a direction set with libqhull_r, the fixed tie-break for co-circular
// points, canonical triangle order, eq. 6 inverses and adjacency.
#include "render/direction_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <utility>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "core/error.hpp"

namespace vkbtf::render {

namespace {

constexpr double kSamePointTol = 1e-9;   // two directions closer than this in the disk coincide
constexpr double kCocircularTol = 1e-9;  // |distance to circumcentre − radius| below this: on the circle

double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {  // twice the signed area of abc
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

struct Circle {
  glm::dvec2 centre{};
  double radius = 0;
};

Circle circumcircle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const double d = 2.0 * cross(a, b, c);
  const glm::dvec2 ab = b - a, ac = c - a;
  const double ab2 = ab.x * ab.x + ab.y * ab.y, ac2 = ac.x * ac.x + ac.y * ac.y;
  const glm::dvec2 off{(ac.y * ab2 - ab.y * ac2) / d, (ab.x * ac2 - ac.x * ab2) / d};
  return {a + off, std::sqrt(off.x * off.x + off.y * off.y)};
}

// Runs qhull's 2-d Delaunay triangulation; returns the lower-hull (real) triangles.
std::vector<std::array<int32_t, 3>> qhull_delaunay(const std::string& set_name, const std::vector<glm::dvec2>& pts) {
  std::vector<coordT> coords(pts.size() * 2);
  for (std::size_t i = 0; i < pts.size(); ++i) coords[2 * i] = pts[i].x, coords[2 * i + 1] = pts[i].y;

  char* err_text = nullptr;
  std::size_t err_size = 0;
  FILE* err_file = open_memstream(&err_text, &err_size);
  VKBTF_CHECK(err_file != nullptr, "direction set " << set_name << ": cannot open a message stream for qhull");

  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err_file);
  char options[] = "qhull d Qt Qbb Qc Qz";
  const int exit_code =
      qh_new_qhull(qh, 2, static_cast<int>(pts.size()), coords.data(), False, options, nullptr, err_file);
  std::vector<std::array<int32_t, 3>> tris;
  bool bad_facet = false;
  if (exit_code == 0) {
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      std::array<int32_t, 3> t{};
      int count = 0;
      vertexT* vertex;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        if (count < 3) t[count] = id;
        ++count;
        if (id < 0 || id >= static_cast<int>(pts.size())) bad_facet = true;
      }
      if (count != 3) bad_facet = true;
      tris.push_back(t);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int cur_long = 0, tot_long = 0;
  qh_memfreeshort(qh, &cur_long, &tot_long);
  std::fclose(err_file);
  const std::string message = err_text ? std::string(err_text, err_size) : std::string();
  std::free(err_text);
  VKBTF_CHECK(exit_code == 0, "direction set " << set_name << ": qhull failed (code " << exit_code << "): " << message);
  if (bad_facet) VKBTF_FATAL("qhull returned a non-triangular or out-of-range Delaunay facet for " << set_name);
  return tris;
}

}  // namespace

glm::dvec2 project_to_disk(const Direction& d) {
  const glm::dvec3 v = d.vec();
  return {v.x, v.y};
}

DirectionTriangulation::DirectionTriangulation(const DirectionSet& set) : set_name_(set.name()) {
  VKBTF_CHECK(set.size() >= 3, "direction set " << set_name_ << ": " << set.size()
                                                << " directions cannot be triangulated (at least 3 needed)");
  for (const auto& d : set) points_.push_back(project_to_disk(d));
  for (std::size_t i = 0; i < points_.size(); ++i)
    for (std::size_t j = i + 1; j < points_.size(); ++j) {
      const glm::dvec2 e = points_[i] - points_[j];
      VKBTF_CHECK(std::sqrt(e.x * e.x + e.y * e.y) > kSamePointTol,
                  "direction set " << set_name_ << ": directions " << i << " (θ " << set[i].theta_deg << ", φ "
                                   << set[i].phi_deg << ") and " << j << " (θ " << set[j].theta_deg << ", φ "
                                   << set[j].phi_deg << ") project to the same point of the disk");
    }
  bool has_area = false;
  for (std::size_t i = 2; i < points_.size() && !has_area; ++i)
    has_area = std::fabs(cross(points_[0], points_[1], points_[i])) > 1e-12;
  VKBTF_CHECK(has_area, "direction set " << set_name_ << ": all directions lie on one line of the disk");

  for (auto t : qhull_delaunay(set_name_, points_)) {
    if (cross(points_[t[0]], points_[t[1]], points_[t[2]]) < 0) std::swap(t[1], t[2]);
    DirectionTriangle tri;
    tri.v = t;
    triangles_.push_back(tri);
  }
  std::vector<char> used(points_.size(), 0);
  for (const auto& t : triangles_)
    for (int32_t v : t.v) used[v] = 1;
  for (std::size_t i = 0; i < used.size(); ++i)
    VKBTF_CHECK(used[i], "direction set " << set_name_ << ": direction " << i << " (θ " << set[i].theta_deg << ", φ "
                                          << set[i].phi_deg << ") is too close to another to be triangulated");
  canonicalise_and_connect();
  retriangulate_cocircular_cells();
  canonicalise_and_connect();
}

std::array<double, 3> DirectionTriangulation::weights(int32_t t, glm::dvec2 p) const {
  const auto& m = triangles_[t].inv;
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i) w[i] = m[i][0] * p.x + m[i][1] * p.y + m[i][2];
  return w;
}

// Co-circular tie-break. Where k >= 4 points lie on one empty circle the Delaunay triangulation
// is not unique, and qhull's Qt picks one of the triangulations of that convex cell by its own
// internal order. We replace every such cell by a fixed one: the cell's vertices sorted
// counter-clockwise, fanned from the vertex with the smallest direction index. The result is a
// function of the point set only (not of qhull's facet order or version).
void DirectionTriangulation::retriangulate_cocircular_cells() {
  const std::size_t nt = triangles_.size();
  std::vector<Circle> circles(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& v = triangles_[t].v;
    circles[t] = circumcircle(points_[v[0]], points_[v[1]], points_[v[2]]);
  }
  std::vector<std::size_t> parent(nt);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  bool any = false;
  for (std::size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      const int32_t n = triangles_[t].neighbour[i];
      if (n < 0 || static_cast<std::size_t>(n) < t) continue;
      // The vertex of n not on the shared edge.
      int32_t far = -1;
      for (int32_t w : triangles_[n].v)
        if (w != triangles_[t].v[(i + 1) % 3] && w != triangles_[t].v[(i + 2) % 3]) far = w;
      const glm::dvec2 e = points_[far] - circles[t].centre;
      if (std::fabs(std::sqrt(e.x * e.x + e.y * e.y) - circles[t].radius) <= kCocircularTol) {
        parent[root(static_cast<std::size_t>(n))] = root(t);
        any = true;
      }
    }
  if (!any) return;

  std::map<std::size_t, std::vector<std::size_t>> cells;
  for (std::size_t t = 0; t < nt; ++t) cells[root(t)].push_back(t);
  std::vector<DirectionTriangle> out;
  for (const auto& [cell_root, members] : cells) {
    if (members.size() == 1) {
      out.push_back(triangles_[members[0]]);
      continue;
    }
    std::vector<int32_t> verts;
    double area = 0;
    for (std::size_t t : members) {
      const auto& v = triangles_[t].v;
      verts.insert(verts.end(), v.begin(), v.end());
      area += cross(points_[v[0]], points_[v[1]], points_[v[2]]);
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    glm::dvec2 c{0, 0};
    for (int32_t v : verts) c += points_[v];
    c /= static_cast<double>(verts.size());
    std::sort(verts.begin(), verts.end(), [&](int32_t a, int32_t b) {
      return std::atan2(points_[a].y - c.y, points_[a].x - c.x) < std::atan2(points_[b].y - c.y, points_[b].x - c.x);
    });
    std::rotate(verts.begin(), std::min_element(verts.begin(), verts.end()), verts.end());
    std::vector<DirectionTriangle> fan;
    double fan_area = 0;
    bool convex = verts.size() == members.size() + 2;
    for (std::size_t k = 1; convex && k + 1 < verts.size(); ++k) {
      DirectionTriangle tri;
      tri.v = {verts[0], verts[k], verts[k + 1]};
      const double a = cross(points_[tri.v[0]], points_[tri.v[1]], points_[tri.v[2]]);
      convex = a > 0;
      fan_area += a;
      fan.push_back(tri);
    }
    // A cell is a convex polygon inscribed in its circle; if tolerances ever merged something
    // else, keep qhull's (valid) triangles for it.
    if (convex && std::fabs(fan_area - area) <= 1e-12 * std::max(1.0, area)) {
      out.insert(out.end(), fan.begin(), fan.end());
    } else {
      for (std::size_t t : members) out.push_back(triangles_[t]);
    }
  }
  triangles_ = std::move(out);
}

// Rotates each triangle so its smallest index comes first, sorts the triangles, and recomputes
// adjacency, the eq. 6 inverses and the hull loop.
void DirectionTriangulation::canonicalise_and_connect() {
  for (auto& t : triangles_) {
    std::rotate(t.v.begin(), std::min_element(t.v.begin(), t.v.end()), t.v.end());
    t.neighbour = {-1, -1, -1};
  }
  std::sort(triangles_.begin(), triangles_.end(),
            [](const DirectionTriangle& a, const DirectionTriangle& b) { return a.v < b.v; });
  std::map<std::pair<int32_t, int32_t>, std::pair<int32_t, int32_t>> edge_owner;  // directed edge → (tri, slot)
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const auto& v = triangles_[t].v;
      const auto key = std::make_pair(v[(i + 1) % 3], v[(i + 2) % 3]);
      if (edge_owner.count(key)) VKBTF_FATAL("direction triangulation of " << set_name_ << " repeats an edge");
      edge_owner[key] = {static_cast<int32_t>(t), i};
    }
  hull_.clear();
  std::map<int32_t, HullEdge> hull_from;  // hull start vertex → edge
  for (const auto& [edge, owner] : edge_owner) {
    auto twin = edge_owner.find({edge.second, edge.first});
    if (twin != edge_owner.end()) {
      triangles_[owner.first].neighbour[owner.second] = twin->second.first;
    } else {
      hull_from[edge.first] = {owner.first, owner.second};
    }
  }
  for (auto& t : triangles_) {
    const glm::dvec2 p0 = points_[t.v[0]], p1 = points_[t.v[1]], p2 = points_[t.v[2]];
    const double det = cross(p0, p1, p2);
    const glm::dvec2 p[3] = {p0, p1, p2};
    for (int i = 0; i < 3; ++i) {
      const glm::dvec2 a = p[(i + 1) % 3], b = p[(i + 2) % 3];
      t.inv[i] = {(a.y - b.y) / det, (b.x - a.x) / det, (a.x * b.y - b.x * a.y) / det};
    }
  }
  if (hull_from.empty()) VKBTF_FATAL("direction triangulation of " << set_name_ << " has no hull");
  int32_t start = hull_from.begin()->first, at = start;
  do {
    auto it = hull_from.find(at);
    if (it == hull_from.end() || hull_.size() > hull_from.size())
      VKBTF_FATAL("direction triangulation of " << set_name_ << ": the hull is not one loop");
    hull_.push_back(it->second);
    const auto& t = triangles_[it->second.triangle];
    at = t.v[(it->second.slot + 2) % 3];
  } while (at != start);
  if (hull_.size() != hull_from.size())
    VKBTF_FATAL("direction triangulation of " << set_name_ << ": the hull is not one loop");
}

}  // namespace vkbtf::render
