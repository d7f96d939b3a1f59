// Box mapping (triplanar with infinite sharpness) for meshes without UVs: on a plane it is the
// plane's own UVs up to the documented affine map; on a cube every face has unit scale and no
// mirroring; it follows the node, not the world; built-in meshes take it too. Also the .glb
// writer and the procedural vase round-trip through the loader.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "io/gltf_mesh.hpp"
#include "io/gltf_write.hpp"
#include "io/gltf_writer.hpp"
#include "io/mesh_box_mapping.hpp"
#include "io/mesh_builtin.hpp"
#include "io/mesh_vase.hpp"
#include "support.hpp"

using namespace vkbtf;
using test::GltfWriter;

namespace {

// The unit cube [0,1]³ as 8 shared corners and 12 outward triangles, no normals, no UVs.
GltfWriter cube(const nlohmann::json& node) {
  GltfWriter g;
  const int pos = g.vec3({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  const int idx = g.u16(
      {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 6, 2, 3, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5});
  g.mesh({{"POSITION", pos}}, idx);
  nlohmann::json n = node;
  n["mesh"] = 0;
  g.node(n);
  g.scene({0});
  return g;
}

}  // namespace

TEST_CASE("box mapping: the face table has unit scale and handedness +1 on all six faces", "[io]") {
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    CAPTURE(f);
    const glm::vec3 n = normals[f];
    CHECK(box_face(glm::dvec3(n) * 3.0 + glm::dvec3(0.1, 0.2, 0.3) * 0.5) == f);
    // dP/du and dP/dv: the face's projection is linear, so invert it on two unit steps.
    const glm::vec3 a = n == glm::vec3(1, 0, 0) || n == glm::vec3(-1, 0, 0) ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 b = glm::cross(n, a);
    const glm::vec2 da = box_uv(a, f) - box_uv(glm::vec3(0), f), db = box_uv(b, f) - box_uv(glm::vec3(0), f);
    const float det = da.x * db.y - db.x * da.y;
    REQUIRE(std::abs(det) == 1.0f);
    const glm::vec3 dpdu = (a * db.y - b * da.y) / det, dpdv = (b * da.x - a * db.x) / det;
    CHECK(glm::length(dpdu) == 1.0f);
    CHECK(glm::length(dpdv) == 1.0f);
    CHECK(glm::dot(glm::cross(n, dpdu), -dpdv) == 1.0f);  // w = +1: cross(N, T) is decreasing v
  }
}

TEST_CASE("box mapping: on the built-in plane it is the plane's UVs mapped by uv' = 2·uv − 1", "[io]") {
  const Mesh uv = load_mesh("builtin:plane");
  const Mesh box = load_mesh("builtin:plane", {MeshMapping::Triplanar});
  REQUIRE(box.vertex_count() == uv.vertex_count());  // one face: nothing duplicated
  REQUIRE(box.indices.size() == uv.indices.size());
  for (std::size_t k = 0; k < uv.indices.size(); ++k) {  // corner by corner (vertices are renumbered)
    const uint32_t a = uv.indices[k], b = box.indices[k];
    CHECK(box.positions[b] == uv.positions[a]);
    CHECK(box.uvs[b].x == Approx(2 * uv.uvs[a].x - 1).margin(1e-6));
    CHECK(box.uvs[b].y == Approx(2 * uv.uvs[a].y - 1).margin(1e-6));
    CHECK(box.tangents[b].x == Approx(uv.tangents[a].x).margin(1e-6));
    CHECK(box.tangents[b].z == Approx(uv.tangents[a].z).margin(1e-6));
    CHECK(box.tangents[b].w == uv.tangents[a].w);
  }
}

TEST_CASE("box mapping: a glTF cube without UVs gets six unmirrored unit-scale projections", "[io]") {
  test::ScratchDir dir("box_cube");
  cube({}).write_glb(dir / "cube.glb");
  const Mesh m = load_gltf_mesh(dir / "cube.glb");
  REQUIRE(m.triangle_count() == 12);
  CHECK(m.vertex_count() == 24);  // each corner once per face it touches
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    CAPTURE(t / 3);
    const uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const glm::vec3 e1 = m.positions[i1] - m.positions[i0], e2 = m.positions[i2] - m.positions[i0];
    const glm::vec2 d1 = m.uvs[i1] - m.uvs[i0], d2 = m.uvs[i2] - m.uvs[i0];
    const float det = d1.x * d2.y - d2.x * d1.y;
    const glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
    CHECK(glm::length(dpdu) == Approx(1));  // 1 uv unit = 1 scene unit
    CHECK(glm::length(dpdv) == Approx(1));
    CHECK(glm::dot(dpdu, dpdv) == Approx(0).margin(1e-6));
    const glm::vec3 face_n = glm::normalize(glm::cross(e1, e2));
    CHECK(glm::dot(glm::cross(face_n, dpdu), -dpdv) == Approx(1));  // not mirrored
    for (uint32_t i : {i0, i1, i2}) CHECK(m.tangents[i].w == 1.0f);
  }
  // --mapping uv refuses it; the node's transform moves the mapping with it.
  CHECK_THROWS_WITH(load_gltf_mesh(dir / "cube.glb", {MeshMapping::Uv}), Catch::Contains("no TEXCOORD_0"));
  cube({{"translation", {5, -2, 3}}, {"rotation", {0, 0.6, 0, 0.8}}}).write_glb(dir / "moved.glb");
  const Mesh moved = load_gltf_mesh(dir / "moved.glb");
  CHECK(moved.uvs == m.uvs);
  CHECK(moved.positions != m.positions);
}

TEST_CASE("box mapping: triplanar replaces a file's UVs, a torus keeps one UV per face group", "[io]") {
  test::ScratchDir dir("box_force");
  const Mesh torus = make_builtin_mesh("torus", 24);
  write_glb(torus, dir / "torus.glb", GlbNode{{1, 2, 3}, {0, 0, 0, 1}, {2, 2, 2}, true});
  const Mesh uv = load_gltf_mesh(dir / "torus.glb");
  CHECK(uv.uvs == torus.uvs);
  CHECK(uv.positions[0] == torus.positions[0] * 2.0f + glm::vec3(1, 2, 3));
  const Mesh box = load_gltf_mesh(dir / "torus.glb", {MeshMapping::Triplanar});
  CHECK(box.triangle_count() == torus.triangle_count());
  CHECK(box.vertex_count() > torus.vertex_count());
  // UVs are in the node's space (before the ×2 and the translation): each vertex's uv is its
  // face's projection of the torus's own position.
  for (std::size_t t = 0; t < box.indices.size(); t += 3) {
    const glm::vec3 p[3] = {(box.positions[box.indices[t]] - glm::vec3(1, 2, 3)) / 2.0f,
                            (box.positions[box.indices[t + 1]] - glm::vec3(1, 2, 3)) / 2.0f,
                            (box.positions[box.indices[t + 2]] - glm::vec3(1, 2, 3)) / 2.0f};
    const int f = box_face(glm::cross(glm::dvec3(p[1] - p[0]), glm::dvec3(p[2] - p[0])));
    for (int k = 0; k < 3; ++k) {
      const glm::vec2 e = box_uv(p[k], f), got = box.uvs[box.indices[t + static_cast<std::size_t>(k)]];
      CHECK(got.x == Approx(e.x).margin(1e-5));
      CHECK(got.y == Approx(e.y).margin(1e-5));
    }
  }
}

TEST_CASE("vase: written as .glb and read back with the same geometry", "[io]") {
  test::ScratchDir dir("vase");
  const Mesh v = make_vase_mesh(48, 32);
  CHECK(v.triangle_count() == 2 * 48 * 32 - 2 * 48);  // two rings of cells meet the axis
  for (const glm::vec4& t : v.tangents) CHECK(t.w == 1.0f);
  float lo = 1e9f, hi = -1e9f;
  for (const glm::vec3& p : v.positions) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  CHECK(lo == Approx(0).margin(1e-6));
  CHECK(hi <= 0.303f + 1e-6f);  // the lip rolls half a wall over the top
  CHECK(hi > 0.28f);
  write_glb(v, dir / "vase.glb", GlbNode{{0, 0, 0}, {0, 0.2588190451, 0, 0.9659258263}, {1, 1, 1}, true});
  const Mesh back = load_gltf_mesh(dir / "vase.glb");
  REQUIRE(back.vertex_count() == v.vertex_count());
  CHECK(back.indices == v.indices);
  CHECK(back.uvs == v.uvs);
  CHECK(glm::length(back.positions[100]) == Approx(glm::length(v.positions[100])).epsilon(1e-6));  // rotated about +Y
  CHECK(back.positions[100].y == Approx(v.positions[100].y).margin(1e-6));
}
