// The triangle lookup cubemap and the locate walk (docs/design.md §6) against brute force: every
// texel, 100 000 random directions (near edges, vertices, outside the hull, below the horizon).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>

#include "btf/directions.hpp"
#include "render/direction_lookup.hpp"
#include "render/direction_triangulation.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

struct Brute {
  bool inside = false;
  std::vector<int32_t> containing;    // triangles that contain p (with tolerance)
  std::map<int32_t, double> weights;  // direction index → weight
  glm::dvec2 clamped{};               // p moved to the hull (p itself when inside)
};

Brute brute_force(const DirectionTriangulation& tri, glm::dvec2 p, double tol = 1e-12) {
  Brute b;
  for (std::size_t t = 0; t < tri.triangles().size(); ++t) {
    const auto w = tri.weights(static_cast<int32_t>(t), p);
    if (std::min({w[0], w[1], w[2]}) < -tol) continue;
    if (!b.inside)
      for (int i = 0; i < 3; ++i) b.weights[tri.triangles()[t].v[i]] += w[i];
    b.inside = true;
    b.containing.push_back(static_cast<int32_t>(t));
  }
  if (b.inside) {
    b.clamped = p;
    return b;
  }
  double best = 1e300;
  for (const auto& h : tri.hull_edges()) {
    const auto& v = tri.triangles()[h.triangle].v;
    const int32_t ia = v[(h.slot + 1) % 3], ib = v[(h.slot + 2) % 3];
    const glm::dvec2 a = tri.points()[ia], ab = tri.points()[ib] - a, ap = p - a;
    const double s = std::clamp((ap.x * ab.x + ap.y * ab.y) / (ab.x * ab.x + ab.y * ab.y), 0.0, 1.0);
    const glm::dvec2 q = a + s * ab, e = p - q;
    const double dist = e.x * e.x + e.y * e.y;
    if (dist < best) {
      best = dist;
      b.weights = {{ia, 1 - s}, {ib, s}};
      b.clamped = q;
    }
  }
  return b;
}

template <typename Real>
double weight_difference(const DirectionWeights<Real>& r, const std::map<int32_t, double>& expected) {
  std::map<int32_t, double> got;
  for (int i = 0; i < 3; ++i) got[r.vertex[i]] += r.weight[i];
  double worst = 0;
  for (const auto& [v, w] : got) worst = std::max(worst, std::fabs(w - (expected.count(v) ? expected.at(v) : 0.0)));
  for (const auto& [v, w] : expected) worst = std::max(worst, std::fabs(w - (got.count(v) ? got.at(v) : 0.0)));
  return worst;
}

glm::dvec3 lift(glm::dvec2 q) { return {q.x, q.y, std::sqrt(std::max(0.0, 1.0 - q.x * q.x - q.y * q.y))}; }

// Test directions: uniform above and below the horizon, near edges, near vertices, beyond the hull.
std::vector<glm::dvec3> test_directions(const DirectionTriangulation& tri, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  auto uni = [&] { return (rng() >> 8) * (1.0 / 16777216.0); };
  const double two_pi = 6.283185307179586;
  double hull_r = 0;
  for (const auto& p : tri.points()) hull_r = std::max(hull_r, std::sqrt(p.x * p.x + p.y * p.y));
  std::vector<glm::dvec3> dirs;
  for (int i = 0; i < count; ++i) {
    const int kind = i % 5;
    const double phi = two_pi * uni();
    if (kind == 0 || kind == 1) {  // uniform on the sphere (half of them below the horizon)
      const double z = 2 * uni() - 1, r = std::sqrt(1 - z * z);
      dirs.push_back({r * std::cos(phi), r * std::sin(phi), z});
    } else if (kind == 2) {  // near an edge, on either side
      const auto& t = tri.triangles()[rng() % tri.triangles().size()];
      const int e = static_cast<int>(rng() % 3);
      const glm::dvec2 a = tri.points()[t.v[e]], b = tri.points()[t.v[(e + 1) % 3]];
      const glm::dvec2 ab = b - a, nrm = glm::dvec2{-ab.y, ab.x} / std::sqrt(ab.x * ab.x + ab.y * ab.y);
      const double off = (uni() < 0.5 ? -1 : 1) * std::pow(10.0, -12 + 8 * uni());
      dirs.push_back(lift(a + uni() * ab + off * nrm));
    } else if (kind == 3) {  // near a vertex
      const glm::dvec2 v = tri.points()[rng() % tri.points().size()];
      const double off = std::pow(10.0, -12 + 8 * uni());
      dirs.push_back(lift(v + off * glm::dvec2{std::cos(phi), std::sin(phi)}));
    } else {  // between the hull's radius and the horizon
      const double r = hull_r + (1 - hull_r) * uni();
      dirs.push_back(lift({r * std::cos(phi), r * std::sin(phi)}));
    }
  }
  return dirs;
}

void check_cubemap(const DirectionTriangulation& tri, int face_size) {
  INFO("set " << tri.set_name() << ", face size " << face_size);
  const DirectionLookup lut(tri, face_size);
  const int n = lut.face_size();
  REQUIRE(lut.cubemap().size() == static_cast<std::size_t>(6 * n * n));
  int inside = 0, outside = 0, failures = 0;
  for (int face = 0; face < 6; ++face)
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col) {
        const glm::dvec3 d = cube_texel_direction(face, col, row, n);
        CHECK(cube_texel(d, n) == std::array<int, 3>{face, col, row});
        const uint32_t t = lut.cubemap()[(static_cast<std::size_t>(face) * n + row) * n + col];
        REQUIRE(t < tri.triangles().size());
        const Brute b = brute_force(tri, lookup_point<double>(d));
        if (b.inside) {
          ++inside;
          if (std::find(b.containing.begin(), b.containing.end(), static_cast<int32_t>(t)) == b.containing.end())
            ++failures;
        } else {  // the texel's triangle holds the nearest point of the hull
          ++outside;
          const auto w = tri.weights(static_cast<int32_t>(t), b.clamped);
          if (std::min({w[0], w[1], w[2]}) < -1e-9) ++failures;
        }
      }
  CHECK(failures == 0);
  CHECK(inside > 0);
  CHECK(outside > 0);
}

}  // namespace

TEST_CASE("direction lookup: every cubemap texel agrees with brute-force point-in-triangle", "[render]") {
  for (const auto& set : {bonn81(), ubo151(), test13()}) {
    const DirectionTriangulation tri(set);
    check_cubemap(tri, DirectionLookup::kDefaultFaceSize);
    check_cubemap(tri, 7);
  }
}

TEST_CASE("direction lookup: random directions match brute force in double and float", "[render]") {
  for (const auto& set : {bonn81(), ubo151(), test13()}) {
    INFO("set " << set.name());
    const DirectionTriangulation tri(set);
    const DirectionLookup lut(tri);
    const auto dirs = test_directions(tri, 100000, 20261213u);
    double worst_d = 0, worst_f = 0;
    int wrong_triangle = 0, bad_weights = 0, exhausted = 0, wrong_clamp = 0, max_steps = 0, max_steps_above = 0;
    for (const auto& d : dirs) {
      const Brute b = brute_force(tri, lookup_point<double>(d));
      const auto r = lut.locate(d);
      const auto rf = lut.locate_float(glm::vec3(d));
      worst_d = std::max(worst_d, weight_difference(r, b.weights));
      worst_f = std::max(worst_f, weight_difference(rf, b.weights));
      max_steps = std::max({max_steps, r.walk_steps, rf.walk_steps});
      if (d.z >= 0) max_steps_above = std::max({max_steps_above, r.walk_steps, rf.walk_steps});
      if (r.walk_steps >= DirectionLookup::kMaxWalkSteps || rf.walk_steps >= DirectionLookup::kMaxWalkSteps)
        ++exhausted;
      // The triangle must hold brute force's (clamped) point; near an edge or a vertex either
      // triangle that holds it within 1e-9 is right (the weights agree there).
      const auto wt = tri.weights(r.triangle, b.clamped);
      if (std::min({wt[0], wt[1], wt[2]}) < -1e-9) ++wrong_triangle;
      // Strictly outside by more than the inside tolerance: must be clamped.
      if (!brute_force(tri, lookup_point<double>(d), 1e-10).inside && !r.clamped) ++wrong_clamp;
      double sum = 0, sum_f = 0;
      for (int i = 0; i < 3; ++i) {
        sum += r.weight[i], sum_f += rf.weight[i];
        if (r.weight[i] < -1e-7 || rf.weight[i] < -1e-7) ++bad_weights;
      }
      if (std::fabs(sum - 1) > 1e-12 || std::fabs(sum_f - 1) > 1e-6) ++bad_weights;
    }
    UNSCOPED_INFO("max walk steps " << max_steps << " (" << max_steps_above << " above the horizon)"
                                    << ", worst weight error double " << worst_d << ", float " << worst_f);
    CHECK(wrong_triangle == 0);
    CHECK(bad_weights == 0);
    CHECK(exhausted == 0);
    CHECK(wrong_clamp == 0);
    CHECK(worst_d <= 1e-6);
    CHECK(worst_f <= 2e-5);
  }
}

TEST_CASE("direction lookup: a sampled direction gets weight 1 on its own index", "[render]") {
  for (const auto& set : {bonn81(), ubo151(), test13()}) {
    INFO("set " << set.name());
    const DirectionLookup lut{DirectionTriangulation(set)};
    for (std::size_t i = 0; i < set.size(); ++i) {
      INFO("direction " << i);
      const auto r = lut.locate(set[i].vec());
      CHECK(weight_difference(r, {{static_cast<int32_t>(i), 1.0}}) <= 1e-9);
      const auto rf = lut.locate_float(glm::vec3(set[i].vec()));
      CHECK(weight_difference(rf, {{static_cast<int32_t>(i), 1.0}}) <= 1e-5);
    }
  }
}

TEST_CASE("direction lookup: below the horizon looks up the horizon point of the same azimuth", "[render]") {
  const DirectionTriangulation tri(bonn81());
  const DirectionLookup lut(tri);
  // Straight out at φ = 0 and 30° below it land on the outer ring's φ = 0 sample (θ = 75).
  const auto idx = bonn81().find(75, 0).value();
  for (const glm::dvec3 d : {glm::dvec3{1, 0, 0}, glm::dvec3{1, 0, -0.5}, glm::dvec3{0.2, 0, -1}}) {
    const auto r = lut.locate(d);
    CHECK(r.clamped);
    CHECK(weight_difference(r, {{static_cast<int32_t>(idx), 1.0}}) <= 1e-12);
  }
  CHECK_THROWS(DirectionLookup(tri, 0));
}
