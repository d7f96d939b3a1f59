// Built-in procedural meshes and UV tangent frames (docs/design.md §2: +x is increasing u, +y is
// decreasing v, mirrored UVs give w = −1).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>

#include "core/error.hpp"
#include "io/mesh.hpp"
#include "io/mesh_builtin.hpp"

using namespace vkbtf;

namespace {

// Signed volume by the divergence theorem: positive when the faces are counter-clockwise from outside.
double signed_volume(const Mesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                     c = m.positions[m.indices[t + 2]];
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

// Number of edges not shared by exactly two triangles, after welding equal positions (seams, poles).
std::size_t open_edges(const Mesh& m) {
  std::map<std::tuple<long, long, long>, uint32_t> weld;
  std::vector<uint32_t> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    const auto key = std::make_tuple(std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4));
    id[i] = weld.emplace(key, static_cast<uint32_t>(weld.size())).first->second;
  }
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) ++directed[{id[m.indices[t + k]], id[m.indices[t + (k + 1) % 3]]}];
  std::size_t open = 0;
  for (const auto& [e, count] : directed) {
    auto twin = directed.find({e.second, e.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) ++open;
  }
  return open;
}

Mesh quad_with_uvs(glm::vec2 (*uv_of)(glm::vec2 xz)) {
  Mesh m;
  m.name = "quad";
  for (const glm::vec2 xz : {glm::vec2{0, 0}, glm::vec2{1, 0}, glm::vec2{1, 1}, glm::vec2{0, 1}}) {
    m.positions.push_back({xz.x, 0, xz.y});
    m.normals.push_back({0, 1, 0});
    m.uvs.push_back(uv_of(xz));
  }
  m.indices = {0, 3, 2, 0, 2, 1};  // counter-clockwise seen from +Y
  generate_tangents(m);
  return m;
}

}  // namespace

TEST_CASE("built-in meshes: valid, unit normals, UVs in range, orthonormal frames, closed and outward", "[render]") {
  for (const auto& info : builtin_meshes()) {
    INFO("mesh " << info.name);
    const Mesh m = make_builtin_mesh(info.name);
    CHECK(m.name == "builtin:" + info.name);
    REQUIRE_NOTHROW(validate_mesh(m, m.name));
    int bad_normal = 0, bad_uv = 0, bad_tangent = 0, mirrored = 0, back_faces = 0;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
      const glm::vec3 n = m.normals[i], t = glm::vec3(m.tangents[i]);
      if (std::fabs(glm::length(n) - 1) > 1e-5f) ++bad_normal;
      if (m.uvs[i].x < 0 || m.uvs[i].x > info.u_extent || m.uvs[i].y < 0 || m.uvs[i].y > info.v_extent) ++bad_uv;
      if (std::fabs(glm::length(t) - 1) > 1e-5f || std::fabs(glm::dot(n, t)) > 1e-5f) ++bad_tangent;
      if (m.tangents[i].w != 1.0f) ++mirrored;
    }
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                      c = m.positions[m.indices[t + 2]];
      const glm::vec3 fn = glm::cross(b - a, c - a);
      const glm::vec3 vn = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
      if (glm::dot(fn, vn) <= 0) ++back_faces;
    }
    CHECK(bad_normal == 0);
    CHECK(bad_uv == 0);
    CHECK(bad_tangent == 0);
    CHECK(mirrored == 0);  // the parameterisations are not mirrored
    CHECK(back_faces == 0);
    if (info.name != "plane") {
      CHECK(open_edges(m) == 0);
      CHECK(signed_volume(m) > 0);
    }
  }
}

TEST_CASE("built-in meshes: exact sizes and volumes", "[render]") {
  const double pi = 3.14159265358979323846;
  CHECK(make_builtin_mesh("torus").triangle_count() == 30000);
  CHECK(make_builtin_mesh("torus:16").triangle_count() == 16 * 6 * 2);
  CHECK(make_builtin_mesh("plane:4").triangle_count() == 32);
  CHECK(make_builtin_mesh("plane", 2).vertex_count() == 9);
  // Inscribed polyhedra converge to the solids: within 0.5 % at the default detail.
  CHECK(signed_volume(make_builtin_mesh("sphere")) == Approx(4.0 / 3.0 * pi).epsilon(5e-3));
  CHECK(signed_volume(make_builtin_mesh("torus")) == Approx(2 * pi * pi * 1.0 / 9.0).epsilon(5e-3));
  CHECK(signed_volume(make_builtin_mesh("knot")) > 0.2);
  CHECK_THROWS_WITH(make_builtin_mesh("teapot"), Catch::Contains("builtin:teapot") && Catch::Contains("unknown"));
  CHECK_THROWS_WITH(make_builtin_mesh("torus:2"), Catch::Contains("builtin:torus:2") && Catch::Contains("outside"));
  CHECK_THROWS_WITH(make_builtin_mesh("sphere:x"), Catch::Contains("not a whole number"));
  CHECK_THROWS_WITH(load_mesh("builtin:cube"), Catch::Contains("builtin:cube"));
}

TEST_CASE("built-in meshes: the sphere's frame is the analytic one and continuous across the seam", "[render]") {
  const Mesh m = make_builtin_mesh("sphere:32");
  std::map<std::tuple<long, long, long>, glm::vec4> first;
  int seam_pairs = 0;
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const glm::vec3 p = m.positions[i];
    const float r_xz = std::sqrt(p.x * p.x + p.z * p.z);
    if (r_xz < 0.2f) continue;  // near the poles the per-vertex average is not the analytic tangent
    // u grows with φ where P = (sinθ cosφ, cosθ, −sinθ sinφ): dP/dφ ∝ (−sinφ, 0, −cosφ) = (p.z, 0, −p.x)/r.
    const glm::vec3 expect = glm::vec3(p.z, 0, -p.x) / r_xz;
    CHECK(glm::dot(glm::vec3(m.tangents[i]), expect) > 0.995f);
    const auto key = std::make_tuple(std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4));
    auto [it, fresh] = first.emplace(key, m.tangents[i]);
    if (!fresh) {  // the seam: the same point with u = 0 and u = 2 is two vertices, same frame
      ++seam_pairs;
      CHECK(glm::dot(glm::vec3(it->second), glm::vec3(m.tangents[i])) > 0.999f);
    }
  }
  CHECK(seam_pairs > 0);
}

TEST_CASE("tangents: axis-aligned, rotated and mirrored UVs on a plane", "[render]") {
  // u = x, v = z: T = +x, w = +1 (w·cross(N, T) = −z is decreasing v).
  const Mesh a = quad_with_uvs([](glm::vec2 xz) { return xz; });
  for (const auto& t : a.tangents) {
    CHECK(t.x == Approx(1).margin(1e-6));
    CHECK(t.y == Approx(0).margin(1e-6));
    CHECK(t.z == Approx(0).margin(1e-6));
    CHECK(t.w == 1.0f);
  }
  // UVs rotated by 30°: u = cos30·x + sin30·z, so dP/du = (cos30, 0, sin30).
  const Mesh r = quad_with_uvs([](glm::vec2 xz) {
    const float c = std::cos(0.5235987756f), s = std::sin(0.5235987756f);
    return glm::vec2{c * xz.x + s * xz.y, -s * xz.x + c * xz.y};
  });
  for (const auto& t : r.tangents) {
    CHECK(t.x == Approx(std::cos(0.5235987756)).margin(1e-6));
    CHECK(t.z == Approx(std::sin(0.5235987756)).margin(1e-6));
    CHECK(t.w == 1.0f);
  }
  // Mirrored: u = −x. T = −x, and w·cross(N, T) = w·(+z) must be decreasing v (−z): w = −1.
  const Mesh m = quad_with_uvs([](glm::vec2 xz) { return glm::vec2{1 - xz.x, xz.y}; });
  for (const auto& t : m.tangents) {
    CHECK(t.x == Approx(-1).margin(1e-6));
    CHECK(t.w == -1.0f);
  }
  // Flipped v (v = −z) without mirrored u: also a mirror, w = −1, T still +x.
  const Mesh f = quad_with_uvs([](glm::vec2 xz) { return glm::vec2{xz.x, 1 - xz.y}; });
  for (const auto& t : f.tangents) {
    CHECK(t.x == Approx(1).margin(1e-6));
    CHECK(t.w == -1.0f);
  }
}
