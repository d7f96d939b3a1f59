// glTF 2.0 loading: a small file written here (JSON with a base64 buffer, and the same as .glb)
// loads with the right counts and values; bad files give clear errors naming the file.
#include <catch2/catch.hpp>

#include <cstring>
#include <fstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/gltf_mesh.hpp"
#include "io/mesh.hpp"
#include "io/gltf_writer.hpp"
#include "support.hpp"

using namespace vkbtf;
using nlohmann::json;

namespace {

using GltfBuilder = test::GltfWriter;

// Three meshes, four primitives, index types u16 / u8 / u32 / none, a node hierarchy with TRS
// and a matrix; mesh 1 has a TANGENT and no NORMAL.
GltfBuilder test_scene() {
  GltfBuilder g;
  const int quad_pos = g.vec3({0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1});
  const int quad_nrm = g.vec3({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0});
  const int quad_uv = g.vec2({0, 0, 1, 0, 1, 1, 0, 1});
  const int quad_idx = g.add(std::vector<uint16_t>{0, 3, 2, 0, 2, 1}, 5123, "SCALAR", 6);
  g.doc["meshes"].push_back({{"name", "quad"},
                             {"primitives",
                              {{{"attributes", {{"POSITION", quad_pos}, {"NORMAL", quad_nrm}, {"TEXCOORD_0", quad_uv}}},
                                {"indices", quad_idx}}}}});
  const int tri_pos = g.vec3({0, 0, 0, 0, 0, 1, 1, 0, 0});
  const int tri_uv = g.vec2({0, 0, 0, 1, 1, 0});
  const int tri_tan = g.vec4({1, 0, 0, -1, 1, 0, 0, -1, 1, 0, 0, -1});  // exporter says w = −1
  const int tri_idx = g.add(std::vector<uint8_t>{0, 1, 2}, 5121, "SCALAR", 3);
  g.doc["meshes"].push_back({{"name", "tri"},
                             {"primitives",
                              {{{"attributes", {{"POSITION", tri_pos}, {"TEXCOORD_0", tri_uv}, {"TANGENT", tri_tan}}},
                                {"indices", tri_idx}}}}});
  const int p2 = g.vec3({0, 0, 0, 0, 0, 1, 1, 0, 0});
  const int uv2 = g.vec2({0.5f, 0.5f, 0.5f, 1, 1, 0.5f});
  const int n2 = g.vec3({0, 1, 0, 0, 1, 0, 0, 1, 0});
  const int idx2 = g.add(std::vector<uint32_t>{0, 1, 2}, 5125, "SCALAR", 3);
  json attrs = {{"POSITION", p2}, {"NORMAL", n2}, {"TEXCOORD_0", uv2}};
  g.doc["meshes"].push_back(
      {{"name", "pair"}, {"primitives", {{{"attributes", attrs}, {"indices", idx2}}, {{"attributes", attrs}}}}});
  const double s = std::sqrt(0.5);
  g.doc["nodes"] = json::array({
      {{"mesh", 0}, {"translation", {1, 2, 3}}},
      {{"rotation", {0, s, 0, s}}, {"children", {2}}},  // 90° about +Y
      {{"mesh", 1}, {"scale", {2, 2, 2}}},
      {{"mesh", 2}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1}}},
  });
  g.doc["scenes"] = json::array({{{"nodes", {0, 1, 3}}}});
  g.doc["scene"] = 0;
  return g;
}

void write_text(const std::filesystem::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

void check_scene(const Mesh& m) {
  REQUIRE(m.vertex_count() == 13);
  REQUIRE(m.triangle_count() == 5);
  REQUIRE_NOTHROW(validate_mesh(m, "loaded"));
  // Mesh 0, translated by (1, 2, 3).
  CHECK(m.positions[2].x == Approx(2));
  CHECK(m.positions[2].y == Approx(2));
  CHECK(m.positions[2].z == Approx(4));
  CHECK(m.uvs[2] == glm::vec2(1, 1));
  CHECK(std::vector<uint32_t>(m.indices.begin(), m.indices.begin() + 6) == std::vector<uint32_t>{0, 3, 2, 0, 2, 1});
  CHECK(m.tangents[0].x == Approx(1).margin(1e-6));  // generated: u = x
  CHECK(m.tangents[0].w == 1.0f);
  // Mesh 1: scaled by 2, then rotated 90° about +Y: local (1, 0, 0) → (0, 0, −2).
  CHECK(m.positions[6].x == Approx(0).margin(1e-6));
  CHECK(m.positions[6].z == Approx(-2));
  CHECK(m.normals[4].y == Approx(1).margin(1e-6));    // computed from the faces
  CHECK(m.tangents[4].z == Approx(-1).margin(1e-6));  // the file's tangent, rotated
  CHECK(m.tangents[4].w == 1.0f);                     // re-derived from the UVs: u = x, v = z is not mirrored
  CHECK(std::vector<uint32_t>(m.indices.begin() + 6, m.indices.begin() + 9) == std::vector<uint32_t>{4, 5, 6});
  // Mesh 2, two primitives (u32 indices, then none), translated by the matrix.
  CHECK(m.positions[9].x == Approx(6));
  CHECK(m.positions[12].x == Approx(6));
  CHECK(m.uvs[12] == glm::vec2(1, 0.5f));
  CHECK(std::vector<uint32_t>(m.indices.begin() + 9, m.indices.end()) == std::vector<uint32_t>{7, 8, 9, 10, 11, 12});
}

}  // namespace

TEST_CASE("glTF: a JSON file with a base64 buffer and the same .glb load with the right values", "[render]") {
  test::ScratchDir dir("gltf");
  const GltfBuilder g = test_scene();
  write_text(dir / "scene.gltf", g.gltf_text());
  test::write_bytes(dir / "scene.glb", g.glb());
  const Mesh a = load_gltf_mesh(dir / "scene.gltf");
  check_scene(a);
  const Mesh b = load_mesh((dir / "scene.glb").string());
  check_scene(b);
  CHECK(a.positions == b.positions);
  CHECK(a.indices == b.indices);
  CHECK(a.name == "scene");
}

TEST_CASE("glTF: bad files give clear errors naming the file", "[render]") {
  test::ScratchDir dir("gltf_bad");
  {  // no UVs, when the mapping must be the file's UVs
    GltfBuilder g = test_scene();
    g.doc["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
    const auto p = dir / "nouv.gltf";
    write_text(p, g.gltf_text());
    CHECK_THROWS_WITH(
        load_gltf_mesh(p, {MeshMapping::Uv}),
        p.string() + ": meshes[0].primitives[0]: mesh has no TEXCOORD_0 (UVs), which BTF rendering needs");
    CHECK(load_gltf_mesh(p).triangle_count() == 5);  // box-mapped by default
  }
  {  // truncated .glb
    const auto bytes = test_scene().glb();
    const auto p = dir / "cut.glb";
    test::write_bytes(p, std::vector<unsigned char>(bytes.begin(), bytes.begin() + bytes.size() * 6 / 10));
    CHECK_THROWS_WITH(load_gltf_mesh(p), Catch::StartsWith(p.string() + ": not a valid glTF 2.0 binary"));
  }
  {  // an index out of range
    GltfBuilder g = test_scene();
    const int bad = g.add(std::vector<uint16_t>{0, 3, 7, 0, 2, 1}, 5123, "SCALAR", 6);
    g.doc["meshes"][0]["primitives"][0]["indices"] = bad;
    const auto p = dir / "index.gltf";
    write_text(p, g.gltf_text());
    CHECK_THROWS_WITH(load_gltf_mesh(p), Catch::StartsWith(p.string() + ":") && Catch::Contains("index 7") &&
                                             Catch::Contains("out of range"));
  }
  {  // an absurd accessor count, far beyond its buffer view
    GltfBuilder g = test_scene();
    g.doc["accessors"][0]["count"] = 1000000000;
    const auto p = dir / "count.glb";
    test::write_bytes(p, g.glb());
    CHECK_THROWS_WITH(load_gltf_mesh(p), Catch::StartsWith(p.string() + ":") && Catch::Contains("1000000000"));
  }
  {  // a buffer view beyond its buffer
    GltfBuilder g = test_scene();
    g.doc["bufferViews"][1]["byteLength"] = 100000;
    const auto p = dir / "view.gltf";
    write_text(p, g.gltf_text());
    CHECK_THROWS_WITH(load_gltf_mesh(p), Catch::StartsWith(p.string() + ":"));
  }
  {  // not JSON, missing file, wrong extension, node cycle
    const auto p = dir / "junk.gltf";
    write_text(p, "{ this is not json");
    CHECK_THROWS_WITH(load_gltf_mesh(p), Catch::StartsWith(p.string() + ": not a valid glTF 2.0 JSON"));
    CHECK_THROWS_WITH(load_gltf_mesh(dir / "missing.glb"),
                      Catch::Contains("missing.glb") && Catch::Contains("cannot open"));
    CHECK_THROWS_WITH(load_mesh((dir / "mesh.obj").string()),
                      Catch::Contains("mesh.obj") && Catch::Contains("unsupported"));
    GltfBuilder g = test_scene();
    g.doc["nodes"][2]["children"] = {1};
    const auto c = dir / "cycle.gltf";
    write_text(c, g.gltf_text());
    CHECK_THROWS_WITH(load_gltf_mesh(c), Catch::StartsWith(c.string() + ":") && Catch::Contains("cycle"));
  }
}
