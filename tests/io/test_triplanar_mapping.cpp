// The triplanar mapping's mesh side for meshes without UVs (io/mesh_triplanar.hpp): the box face
// table has unit scale and no mirroring; on a plane the +Y face is the plane's own UVs up to the
// documented affine map; a cube keeps its corners and each face's projection has unit scale; node
// space follows the node, not the world; node frames; auto maps a whole file triplanar when one
// primitive lacks UVs. Also the .glb writer and the procedural vase round-trip through the loader.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "io/gltf_mesh.hpp"
#include "io/gltf_write.hpp"
#include "io/gltf_writer.hpp"
#include "io/mesh_triplanar.hpp"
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

TEST_CASE("triplanar mapping: the box face table has unit scale and handedness +1 on all six faces", "[io]") {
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

TEST_CASE(
    "triplanar mapping: the built-in plane keeps its vertices, in its own space, and the +Y face's (u, v) is 2·uv − 1",
    "[io]") {
  const Mesh uv = load_mesh("builtin:plane");
  const Mesh tri = load_mesh("builtin:plane", {MeshMapping::Triplanar});
  REQUIRE(tri.triplanar());
  CHECK(tri.uvs.empty());
  CHECK(tri.tangents.empty());
  CHECK(tri.positions == uv.positions);
  CHECK(tri.indices == uv.indices);
  CHECK(tri.node_positions == uv.positions);
  for (const glm::vec4& r : tri.node_rotations) CHECK(r == glm::vec4(0, 0, 0, 1));
  for (std::size_t i = 0; i < uv.vertex_count(); ++i) {
    const glm::vec2 e = box_uv(tri.node_positions[i], box_face(glm::dvec3(uv.normals[i])));
    CHECK(e.x == Approx(2 * uv.uvs[i].x - 1).margin(1e-6));
    CHECK(e.y == Approx(2 * uv.uvs[i].y - 1).margin(1e-6));
  }
}

TEST_CASE(
    "triplanar mapping: a glTF cube without UVs keeps its 8 corners, each face's projection has unit scale, unmirrored",
    "[io]") {
  test::ScratchDir dir("triplanar_cube");
  cube({}).write_glb(dir / "cube.glb");
  const Mesh m = load_gltf_mesh(dir / "cube.glb");
  REQUIRE(m.triangle_count() == 12);
  REQUIRE(m.triplanar());
  CHECK(m.vertex_count() == 8);  // no vertex duplicated per face
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    CAPTURE(t / 3);
    const uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const glm::vec3 e1 = m.node_positions[i1] - m.node_positions[i0], e2 = m.node_positions[i2] - m.node_positions[i0];
    const glm::vec3 face_n = glm::normalize(glm::cross(e1, e2));
    const int f = box_face(glm::dvec3(face_n));
    const glm::vec2 d1 = box_uv(m.node_positions[i1], f) - box_uv(m.node_positions[i0], f),
                    d2 = box_uv(m.node_positions[i2], f) - box_uv(m.node_positions[i0], f);
    const float det = d1.x * d2.y - d2.x * d1.y;
    const glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
    CHECK(glm::length(dpdu) == Approx(1));  // 1 uv unit = 1 unit of node space
    CHECK(glm::length(dpdv) == Approx(1));
    CHECK(glm::dot(dpdu, dpdv) == Approx(0).margin(1e-6));
    CHECK(glm::dot(glm::cross(face_n, dpdu), -dpdv) == Approx(1));  // not mirrored
  }
  // --mapping uv refuses it; the node's transform moves the mapping with it.
  CHECK_THROWS_WITH(load_gltf_mesh(dir / "cube.glb", {MeshMapping::Uv}), Catch::Contains("no TEXCOORD_0"));
  cube({{"translation", {5, -2, 3}}, {"rotation", {0, 0.6, 0, 0.8}}}).write_glb(dir / "moved.glb");
  const Mesh moved = load_gltf_mesh(dir / "moved.glb");
  CHECK(moved.node_positions == m.node_positions);
  CHECK(moved.positions != m.positions);
  for (const glm::vec4& r : moved.node_rotations) {
    CHECK(r.x == Approx(0).margin(1e-6));
    CHECK(r.y == Approx(0.6));
    CHECK(r.z == Approx(0).margin(1e-6));
    CHECK(r.w == Approx(0.8));
  }
}

TEST_CASE("triplanar mapping: replaces a file's UVs, node space is before the node's scale and translation", "[io]") {
  test::ScratchDir dir("triplanar_force");
  const Mesh torus = make_builtin_mesh("torus", 24);
  write_glb(torus, dir / "torus.glb", GlbNode{{1, 2, 3}, {0, 0, 0, 1}, {2, 2, 2}, true});
  const Mesh uv = load_gltf_mesh(dir / "torus.glb");
  CHECK(uv.uvs == torus.uvs);
  CHECK(!uv.triplanar());
  CHECK(uv.positions[0] == torus.positions[0] * 2.0f + glm::vec3(1, 2, 3));
  const Mesh tri = load_gltf_mesh(dir / "torus.glb", {MeshMapping::Triplanar});
  CHECK(tri.triangle_count() == torus.triangle_count());
  CHECK(tri.vertex_count() == torus.vertex_count());
  CHECK(tri.uvs.empty());
  for (std::size_t i = 0; i < tri.vertex_count(); ++i) {
    CHECK(tri.node_positions[i] == torus.positions[i]);
    CHECK(tri.node_rotations[i] == glm::vec4(0, 0, 0, 1));  // the scale is not a rotation
  }
}

TEST_CASE(
    "triplanar mapping: a node frame's rotation turns the node axes to the transform's directions, a mirror flips x",
    "[io]") {
  // Rotation of 90° about +Z after a scale (3, 1, 0.5): x → +Y, y → −X.
  const glm::dmat3 rot90(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  const glm::dmat3 scaled = rot90 * glm::dmat3(glm::dvec3(3, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 0.5));
  const NodeFrame f = node_frame(scaled);
  CHECK(!f.mirror_x);
  CHECK(f.rotation.w >= 0);
  CHECK(glm::length(glm::dvec4(f.rotation)) == Approx(1));
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 axis = glm::dvec3(a == 0, a == 1, a == 2);
    const glm::dvec3 got = rotate_by_quaternion(glm::dvec4(f.rotation), axis);
    const glm::dvec3 want = glm::normalize(scaled * axis);
    CHECK(glm::length(got - want) < 1e-6);
  }
  // A mirror along x: the frame of the node with x negated, which is the rotation again.
  const glm::dmat3 mirrored = scaled * glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
  const NodeFrame m = node_frame(mirrored);
  CHECK(m.mirror_x);
  CHECK(glm::length(glm::dvec4(m.rotation) - glm::dvec4(f.rotation)) < 1e-6);
  // A half turn (w = 0) stays a unit quaternion with w >= 0.
  const NodeFrame half = node_frame(glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1)));
  CHECK(half.rotation.w == Approx(0).margin(1e-9));
  CHECK(std::abs(half.rotation.z) == Approx(1));
}

TEST_CASE("triplanar mapping: auto maps the whole mesh when one primitive has no UVs, keeps UVs when all have them",
          "[io]") {
  test::ScratchDir dir("triplanar_mixed");
  // A triangle with UVs under a translated node, with or without the cube (no UVs) beside it.
  const auto write = [&](bool with_cube, const std::filesystem::path& file) {
    GltfWriter g = with_cube ? cube({}) : GltfWriter{};
    const int pos = g.vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int uv = g.vec2({0, 0, 1, 0, 0, 1});
    const int triangle = g.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}});
    const int node = g.node({{"mesh", triangle}, {"translation", {3, 0, 0}}});
    g.scene(with_cube ? std::vector<int>{0, node} : std::vector<int>{node});
    g.write_glb(file);
  };
  write(true, dir / "mixed.glb");
  const Mesh mixed = load_gltf_mesh(dir / "mixed.glb");
  REQUIRE(mixed.triplanar());
  CHECK(mixed.vertex_count() == 11);
  CHECK(mixed.uvs.empty());
  CHECK(mixed.node_positions[9] == glm::vec3(1, 0, 0));  // the triangle's own space, before its translation
  CHECK(mixed.positions[9] == glm::vec3(4, 0, 0));
  CHECK_THROWS_WITH(load_gltf_mesh(dir / "mixed.glb", {MeshMapping::Uv}), Catch::Contains("no TEXCOORD_0"));
  write(false, dir / "uv.glb");
  const Mesh uv = load_gltf_mesh(dir / "uv.glb");
  CHECK(!uv.triplanar());
  CHECK(uv.uvs == std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}});
  CHECK(uv.tangents.size() == 3);
  CHECK(load_gltf_mesh(dir / "uv.glb", {MeshMapping::Triplanar}).triplanar());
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
