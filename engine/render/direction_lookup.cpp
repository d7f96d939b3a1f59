// The triangle lookup cubemap, the packed geometry texels and the locate walk that the fragment
// shader ports line by line (flat arrays, int indices, no recursion, bounded loops).
#include "render/direction_lookup.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vkbtf::render {

namespace {

template <typename Real>
using Vec2 = glm::vec<2, Real, glm::defaultp>;
template <typename Real>
using Vec3 = glm::vec<3, Real, glm::defaultp>;

// Inside tolerance on a weight: a point this far outside an edge counts as on it. Keeps points on
// an edge from stepping back and forth between its two triangles.
template <typename Real>
constexpr Real inside_eps();
template <>
constexpr double inside_eps<double>() {
  return 1e-12;
}
template <>
constexpr float inside_eps<float>() {
  return 1e-6f;
}

template <typename Real>
int cube_texel_index(Vec3<Real> d, int n) {
  const Real ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  int face;
  Real ma, sc, tc;
  if (ax >= ay && ax >= az) {
    face = d.x >= 0 ? 0 : 1, ma = ax, sc = d.x >= 0 ? -d.z : d.z, tc = -d.y;
  } else if (ay >= az) {
    face = d.y >= 0 ? 2 : 3, ma = ay, sc = d.x, tc = d.y >= 0 ? d.z : -d.z;
  } else {
    face = d.z >= 0 ? 4 : 5, ma = az, sc = d.z >= 0 ? d.x : -d.x, tc = -d.y;
  }
  if (!(ma > 0)) return (4 * n + n / 2) * n + n / 2;  // zero vector: centre of +Z
  const Real s = Real(0.5) * (sc / ma + 1), t = Real(0.5) * (tc / ma + 1);
  const int col = std::clamp(static_cast<int>(std::floor(s * Real(n))), 0, n - 1);
  const int row = std::clamp(static_cast<int>(std::floor(t * Real(n))), 0, n - 1);
  return (face * n + row) * n + col;
}

// texel(i).c of the packed geometry
template <typename Real>
struct Texels {
  const Real* data;
  Real at(int texel, int c) const { return data[4 * texel + c]; }
};

// The locate walk. `start` is the first triangle; `max_inside` / `max_hull` bound the two loops.
template <typename Real>
DirectionWeights<Real> walk(Texels<Real> tex, Vec2<Real> p, int32_t start, int max_inside, int max_hull) {
  const int tri_count = static_cast<int>(tex.at(0, 0));
  const int hull_count = static_cast<int>(tex.at(0, 1));
  DirectionWeights<Real> r;
  int t = start, hull_k = -1;
  Real w[3];
  for (;;) {
    const int base = 1 + 4 * t;
    int worst = 0;
    for (int i = 0; i < 3; ++i) {
      w[i] = tex.at(base + i, 0) * p.x + tex.at(base + i, 1) * p.y + tex.at(base + i, 2);
      if (w[i] < w[worst]) worst = i;
    }
    if (w[worst] >= -inside_eps<Real>() || r.walk_steps >= max_inside) break;
    const int next = static_cast<int>(tex.at(base + 3, worst));
    if (next < 0) {
      hull_k = -1 - next;
      break;
    }
    t = next;
    ++r.walk_steps;
  }
  if (hull_k < 0) {  // inside (or the walk ran out): clamp tiny negatives and renormalise
    Real sum = 0;
    for (int i = 0; i < 3; ++i) sum += (w[i] = std::max(w[i], Real(0)));
    for (int i = 0; i < 3; ++i) {
      r.weight[i] = w[i] / sum;
      r.vertex[i] = static_cast<int32_t>(tex.at(1 + 4 * t + i, 3));
    }
    r.triangle = t;
    return r;
  }
  // Outside the hull beyond hull edge k: walk along the hull to the edge nearest p, then clamp.
  const int hull_base = 1 + 4 * tri_count;
  auto edge_param = [&](int k) {
    const int e = hull_base + 2 * k;
    const Vec2<Real> a{tex.at(e, 0), tex.at(e, 1)}, b{tex.at(e, 2), tex.at(e, 3)};
    const Vec2<Real> ab = b - a, ap = p - a;
    return (ap.x * ab.x + ap.y * ab.y) / (ab.x * ab.x + ab.y * ab.y);
  };
  int heading = 0;
  for (int it = 0; it < max_hull; ++it) {
    const Real s = edge_param(hull_k);
    if (s < 0 && heading <= 0) {
      hull_k = (hull_k + hull_count - 1) % hull_count, heading = -1;
    } else if (s > 1 && heading >= 0) {
      hull_k = (hull_k + 1) % hull_count, heading = 1;
    } else {
      break;
    }
    ++r.walk_steps;
  }
  const Real s = std::clamp(edge_param(hull_k), Real(0), Real(1));
  const int e = hull_base + 2 * hull_k + 1;
  r.triangle = static_cast<int32_t>(tex.at(e, 0));
  const int slot = static_cast<int>(tex.at(e, 1));
  r.weight[slot] = 0;
  r.weight[(slot + 1) % 3] = 1 - s;
  r.weight[(slot + 2) % 3] = s;
  for (int i = 0; i < 3; ++i) r.vertex[i] = static_cast<int32_t>(tex.at(1 + 4 * r.triangle + i, 3));
  r.clamped = true;
  return r;
}

}  // namespace

template <typename Real>
glm::vec<2, Real, glm::defaultp> lookup_point(glm::vec<3, Real, glm::defaultp> d) {
  if (d.z >= 0) {
    const Real len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return len > 0 ? Vec2<Real>{d.x / len, d.y / len} : Vec2<Real>{0, 0};
  }
  const Real len = std::sqrt(d.x * d.x + d.y * d.y);
  return len > 0 ? Vec2<Real>{d.x / len, d.y / len} : Vec2<Real>{0, 0};
}
template glm::dvec2 lookup_point<double>(glm::dvec3);
template glm::vec2 lookup_point<float>(glm::vec3);

std::array<int, 3> cube_texel(glm::dvec3 dir, int face_size) {
  const int i = cube_texel_index<double>(dir, face_size);
  return {i / (face_size * face_size), i % face_size, (i / face_size) % face_size};
}

glm::dvec3 cube_texel_direction(int face, int column, int row, int face_size) {
  const double sc = 2.0 * (column + 0.5) / face_size - 1.0, tc = 2.0 * (row + 0.5) / face_size - 1.0;
  switch (face) {
    case 0: return {1, -tc, -sc};
    case 1: return {-1, -tc, sc};
    case 2: return {sc, 1, tc};
    case 3: return {sc, -1, -tc};
    case 4: return {sc, -tc, 1};
    default: return {-sc, -tc, -1};
  }
}

DirectionLookup::DirectionLookup(const DirectionTriangulation& tri, int face_size)
    : face_size_(face_size),
      triangle_count_(static_cast<int>(tri.triangles().size())),
      hull_count_(static_cast<int>(tri.hull_edges().size())) {
  VKBTF_CHECK(face_size >= 1 && face_size <= 1024, "direction lookup for " << tri.set_name() << ": cubemap face size "
                                                                           << face_size << " is outside [1, 1024]");
  // Texel buffer: header, 4 texels a triangle, 2 a hull edge.
  const auto& tris = tri.triangles();
  const auto& pts = tri.points();
  std::vector<int32_t> hull_of_edge(3 * tris.size(), -1);
  for (std::size_t k = 0; k < tri.hull_edges().size(); ++k) {
    const auto& h = tri.hull_edges()[k];
    hull_of_edge[3 * h.triangle + h.slot] = static_cast<int32_t>(k);
  }
  texels_d_.assign(4 * (1 + 4 * tris.size() + 2 * tri.hull_edges().size()), 0.0);
  auto put = [&](std::size_t texel, double a, double b, double c, double d) {
    texels_d_[4 * texel] = a, texels_d_[4 * texel + 1] = b, texels_d_[4 * texel + 2] = c, texels_d_[4 * texel + 3] = d;
  };
  put(0, triangle_count_, hull_count_, face_size_, 0);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    for (int i = 0; i < 3; ++i)
      put(1 + 4 * t + i, tris[t].inv[i][0], tris[t].inv[i][1], tris[t].inv[i][2], tris[t].v[i]);
    double nb[3];
    for (int i = 0; i < 3; ++i)
      nb[i] = tris[t].neighbour[i] >= 0 ? tris[t].neighbour[i] : -1.0 - hull_of_edge[3 * t + i];
    put(1 + 4 * t + 3, nb[0], nb[1], nb[2], 0);
  }
  for (std::size_t k = 0; k < tri.hull_edges().size(); ++k) {
    const auto& h = tri.hull_edges()[k];
    const auto& v = tris[h.triangle].v;
    const glm::dvec2 a = pts[v[(h.slot + 1) % 3]], b = pts[v[(h.slot + 2) % 3]];
    const std::size_t base = 1 + 4 * tris.size() + 2 * k;
    put(base, a.x, a.y, b.x, b.y);
    put(base + 1, h.triangle, h.slot, v[(h.slot + 1) % 3], v[(h.slot + 2) % 3]);
  }
  texels_f_.assign(texels_d_.begin(), texels_d_.end());

  // Cubemap: each texel walks from the previous texel's triangle to the one holding its centre's
  // lookup point (unbounded walks here: a Delaunay walk always ends).
  const int n = face_size_;
  cubemap_.assign(static_cast<std::size_t>(6) * n * n, 0);
  const int unbounded = triangle_count_ + hull_count_ + 8;
  int32_t hint = 0;
  for (int face = 0; face < 6; ++face)
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col) {
        const glm::dvec3 d = cube_texel_direction(face, col, row, n);
        const auto r = walk<double>({texels_d_.data()}, lookup_point<double>(d), hint, unbounded, hull_count_);
        cubemap_[(static_cast<std::size_t>(face) * n + row) * n + col] = static_cast<uint32_t>(r.triangle);
        hint = r.triangle;
      }
}

DirectionWeights<double> DirectionLookup::locate(glm::dvec3 dir) const {
  const int32_t start = static_cast<int32_t>(cubemap_[cube_texel_index<double>(dir, face_size_)]);
  return walk<double>({texels_d_.data()}, lookup_point<double>(dir), start, kMaxWalkSteps, kMaxWalkSteps);
}

DirectionWeights<float> DirectionLookup::locate_float(glm::vec3 dir) const {
  const int32_t start = static_cast<int32_t>(cubemap_[cube_texel_index<float>(dir, face_size_)]);
  return walk<float>({texels_f_.data()}, lookup_point<float>(dir), start, kMaxWalkSteps, kMaxWalkSteps);
}

}  // namespace vkbtf::render
