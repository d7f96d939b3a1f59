// glTF 2.0 loader: files written here (gltf_writer.hpp) covering the containers (.glb, external
// .bin, data URI), quantised attributes of every allowed type, strips and fans, missing normals,
// node hierarchies, skins, morph targets, sparse accessors, required extensions and schema errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include <glm/geometric.hpp>

#include "core/error.hpp"
#include "io/gltf_mesh.hpp"
#include "io/gltf_writer.hpp"
#include "io/mesh.hpp"
#include "support.hpp"

using namespace vkbtf;
using test::GltfWriter;
using json = nlohmann::json;

namespace {

// One triangle (0,0,0) (1,0,0) (0,1,0) with UVs, u16 indices; node 0 draws it.
GltfWriter triangle() {
  GltfWriter g;
  const int pos = g.vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int uv = g.vec2({0, 1, 1, 1, 0, 0});
  g.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, g.u16({0, 1, 2}));
  g.node({{"mesh", 0}});
  g.scene({0});
  return g;
}

Mesh load(const test::ScratchDir& dir, const GltfWriter& g, const std::string& name, const MeshLoadOptions& o = {}) {
  const auto p = dir / name;
  g.write_gltf(p);
  return load_gltf_mesh(p, o);
}

std::string error_of(const test::ScratchDir& dir, const GltfWriter& g, const std::string& name) {
  const auto p = dir / name;
  g.write_gltf(p);
  try {
    (void)load_gltf_mesh(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

template <typename T>
std::vector<T> raw(std::initializer_list<T> v) {
  return std::vector<T>(v);
}

}  // namespace

TEST_CASE("glTF: .glb, .gltf with an external .bin and a data URI give the same mesh", "[io]") {
  test::ScratchDir dir("gltf_containers");
  const GltfWriter g = triangle();
  g.write_glb(dir / "a.glb");
  g.write_gltf(dir / "b.gltf");
  g.write_gltf_external(dir / "c.gltf", "data%20file.bin", "data file.bin");
  const Mesh a = load_gltf_mesh(dir / "a.glb"), b = load_gltf_mesh(dir / "b.gltf"), c = load_gltf_mesh(dir / "c.gltf");
  REQUIRE(a.triangle_count() == 1);
  CHECK(a.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  CHECK(a.normals == std::vector<glm::vec3>(3, glm::vec3(0, 0, 1)));
  CHECK(a.uvs == std::vector<glm::vec2>{{0, 1}, {1, 1}, {0, 0}});
  CHECK((a.positions == b.positions && a.positions == c.positions && a.uvs == c.uvs && a.indices == c.indices));
  std::filesystem::remove(dir / "data file.bin");
  CHECK_THROWS_WITH(load_gltf_mesh(dir / "c.gltf"), Catch::StartsWith((dir / "c.gltf").string() + ": buffers[0].uri") &&
                                                        Catch::Contains("does not exist"));
}

TEST_CASE("glTF: KHR_mesh_quantization, every allowed position and UV storage", "[io]") {
  test::ScratchDir dir("gltf_quant");
  struct Type {
    int ctype;
    double max;
    bool is_signed;
  };
  for (const Type t : {Type{GltfWriter::kByte, 127, true}, Type{GltfWriter::kUByte, 255, false},
                       Type{GltfWriter::kShort, 32767, true}, Type{GltfWriter::kUShort, 65535, false}})
    for (const bool normalized : {false, true}) {
      CAPTURE(t.ctype, normalized);
      GltfWriter g;
      g.require("KHR_mesh_quantization");
      // positions (0,0,0) (m,0,0) (0,m,0) and uvs (0,0) (m,0) (0,m), m the largest value; elements 4-byte aligned.
      const std::size_t bytes = t.ctype == GltfWriter::kByte || t.ctype == GltfWriter::kUByte ? 1 : 2;
      const std::size_t pstride = bytes == 1 ? 4 : 8, ustride = 4;
      std::vector<unsigned char> pos(3 * pstride, 0), uv(3 * ustride, 0);
      auto put = [&](std::vector<unsigned char>& v, std::size_t at) {
        const auto m = static_cast<uint32_t>(t.max);
        for (std::size_t b = 0; b < bytes; ++b) v[at + b] = static_cast<unsigned char>(m >> (8 * b));
      };
      put(pos, pstride * 1), put(pos, pstride * 2 + bytes);
      put(uv, ustride * 1), put(uv, ustride * 2 + bytes);
      const int pa = g.accessor(g.view(pos.data(), pos.size(), pstride), t.ctype, "VEC3", 3, normalized);
      const int ua = g.accessor(g.view(uv.data(), uv.size(), ustride), t.ctype, "VEC2", 3, normalized);
      g.mesh({{"POSITION", pa}, {"TEXCOORD_0", ua}});
      g.node({{"mesh", 0}});
      g.scene({0});
      const Mesh m = load(dir, g, "q.gltf");
      const float e = normalized ? 1.0f : static_cast<float>(t.max);
      CHECK(m.positions == std::vector<glm::vec3>{{0, 0, 0}, {e, 0, 0}, {0, e, 0}});
      CHECK(m.uvs == std::vector<glm::vec2>{{0, 0}, {e, 0}, {0, e}});
    }
  // Normals and tangents: normalised byte and short; a node scale undoes the position quantisation.
  for (const int ctype : {GltfWriter::kByte, GltfWriter::kShort}) {
    GltfWriter g;
    g.require("KHR_mesh_quantization");
    const int pa = g.add(raw<int16_t>({0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 0, 0}), GltfWriter::kShort, "VEC3", 3);
    g.doc["bufferViews"][0]["byteStride"] = 8;
    const int na = ctype == GltfWriter::kByte
                       ? g.add(raw<int8_t>({0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0}), ctype, "VEC3", 3, true)
                       : g.add(raw<int16_t>({0, 0, 32767, 0, 0, 0, 32767, 0, 0, 0, 32767, 0}), ctype, "VEC3", 3, true);
    if (ctype == GltfWriter::kByte) g.doc["bufferViews"][1]["byteStride"] = 4;
    else g.doc["bufferViews"][1]["byteStride"] = 8;
    const int ta =
        ctype == GltfWriter::kByte
            ? g.add(raw<int8_t>({127, 0, 0, 127, 127, 0, 0, 127, 127, 0, 0, 127}), ctype, "VEC4", 3, true)
            : g.add(raw<int16_t>({32767, 0, 0, 32767, 32767, 0, 0, 32767, 32767, 0, 0, 32767}), ctype, "VEC4", 3, true);
    const int ua = g.add(raw<uint16_t>({0, 65535, 65535, 65535, 0, 0}), GltfWriter::kUShort, "VEC2", 3, true);
    g.mesh({{"POSITION", pa}, {"NORMAL", na}, {"TANGENT", ta}, {"TEXCOORD_0", ua}});
    g.node({{"mesh", 0}, {"scale", {0.01, 0.01, 0.01}}});
    g.scene({0});
    const Mesh m = load(dir, g, "n.gltf");
    CHECK(m.positions[1].x == Approx(1).epsilon(1e-6));
    CHECK(m.positions[2].y == Approx(1).epsilon(1e-6));
    CHECK(m.normals == std::vector<glm::vec3>(3, glm::vec3(0, 0, 1)));
    for (const glm::vec4& t : m.tangents) {
      CHECK(t.x == Approx(1).epsilon(1e-6));
      CHECK(t.w == 1.0f);
    }
  }
  {  // an integer type quantisation does not allow: normals stored as unsigned bytes
    GltfWriter g = triangle();
    g.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
        g.add(raw<uint8_t>({0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0}), GltfWriter::kUByte, "VEC3", 3, true);
    CHECK_THAT(error_of(dir, g, "bad.gltf"),
               Catch::Contains(
                   "meshes[0].primitives[0].attributes.NORMAL (accessors[3]) is stored as normalised unsigned byte"));
  }
}

TEST_CASE("glTF: strips and fans, indexed or not, give the right triangles", "[io]") {
  test::ScratchDir dir("gltf_modes");
  GltfWriter g;
  const int pos = g.vec3({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.5f, 2, 0});
  const int uv = g.vec2({0, 0, 1, 0, 0, 1, 1, 1, 2, 0.5f});
  g.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, -1, 5);                   // strip of 5: 3 triangles
  g.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, g.u16({0, 1, 3, 2}), 6);  // fan of 4: 2 triangles
  g.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, -1, 1);                   // lines: skipped
  g.node({{"mesh", 0}}), g.node({{"mesh", 1}}), g.node({{"mesh", 2}});
  g.scene({0, 1, 2});
  const Mesh m = load(dir, g, "modes.gltf");
  REQUIRE(m.triangle_count() == 5);
  // Strip: (0 1 2), (2 1 3) (odd triangles swap the first two), (2 3 4); then the fan, offset by 5.
  CHECK(m.indices == std::vector<uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4, 5, 6, 8, 5, 8, 7});
  for (const glm::vec3& n : m.normals) CHECK(n == glm::vec3(0, 0, 1));  // every triangle faces +Z
}

TEST_CASE("glTF: missing normals are angle-weighted, NaN and out-of-range values are refused", "[io]") {
  test::ScratchDir dir("gltf_normals");
  // Vertex 0 at the origin: one 90° triangle facing +Z and two 45° triangles facing +Y.
  GltfWriter g;
  const int pos = g.vec3({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1});
  const int uv = g.vec2({0, 0, 1, 0, 0, 1, 1, 1, 0.5f, 0.5f});
  g.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, g.u16({0, 1, 2, 0, 3, 4, 0, 4, 1}));
  g.node({{"mesh", 0}});
  g.scene({0});
  const Mesh m = load(dir, g, "normals.gltf");
  const float s = std::sqrt(0.5f);
  CHECK(m.normals[0].x == Approx(0).margin(1e-6));
  CHECK(m.normals[0].y == Approx(s).epsilon(1e-6));  // area weighting would give (0, 0.89, 0.45)
  CHECK(m.normals[0].z == Approx(s).epsilon(1e-6));
  CHECK(m.normals[2] == glm::vec3(0, 0, 1));
  CHECK(m.normals[3] == glm::vec3(0, 1, 0));

  GltfWriter nan = triangle();
  const float inf = std::numeric_limits<float>::infinity();
  nan.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = nan.vec3({0, 0, 0, 1, inf, 0, 0, 1, 0});
  CHECK_THAT(
      error_of(dir, nan, "inf.gltf"),
      Catch::Contains("meshes[0].primitives[0].attributes.POSITION (accessors[3]): element 1 is NaN or infinite"));
  GltfWriter range = triangle();
  range.doc["meshes"][0]["primitives"][0]["indices"] = range.u16({0, 1, 3});
  CHECK_THAT(error_of(dir, range, "range.gltf"),
             Catch::Contains("meshes[0].primitives[0].indices: index 3 at position 2 is out of range (3 vertices)"));
}

TEST_CASE("glTF: a node hierarchy with translation, rotation, scale and a matrix", "[io]") {
  test::ScratchDir dir("gltf_nodes");
  GltfWriter g = triangle();
  const double s = std::sqrt(0.5);
  g.doc["nodes"] = json::array({
      {{"translation", {1, 0, 0}},
       {"rotation", {0, 0, s, s}},
       {"scale", {2, 2, 2}},
       {"children", {1}}},  // 90° about +Z
      {{"translation", {0, 1, 0}}, {"children", {2}}},
      {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 3, 1}}},
  });
  const Mesh m = load(dir, g, "tree.gltf");
  // local p → +(0,0,3) → +(0,1,0) → ×2 → rotate (x,y)→(−y,x) → +(1,0,0)
  auto expect = [](glm::vec3 p) {
    p += glm::vec3(0, 1, 3);
    p *= 2.0f;
    return glm::vec3(1 - p.y, p.x, p.z);
  };
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 e = expect(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}[static_cast<std::size_t>(i)]);
    CHECK(m.positions[static_cast<std::size_t>(i)].x == Approx(e.x).margin(1e-6));
    CHECK(m.positions[static_cast<std::size_t>(i)].y == Approx(e.y).margin(1e-6));
    CHECK(m.positions[static_cast<std::size_t>(i)].z == Approx(e.z).margin(1e-6));
  }
  CHECK(m.normals[0].z == Approx(1));  // a rotation about Z keeps the +Z facing
  // A mirroring scale flips the winding, so the front face still faces out.
  g.doc["nodes"][2] = {{"mesh", 0}, {"scale", {-1, 1, 1}}};
  const Mesh mirrored = load(dir, g, "mirror.gltf");
  CHECK(mirrored.indices == std::vector<uint32_t>{0, 2, 1});
  CHECK(mirrored.normals[0].z == Approx(1));
}

TEST_CASE("glTF: a skinned mesh is drawn in its joints' pose, its node's transform ignored", "[io]") {
  test::ScratchDir dir("gltf_skin");
  GltfWriter g;
  const int pos = g.vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int uv = g.vec2({0, 0, 1, 0, 0, 1});
  const int joints = g.add(raw<uint8_t>({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}), GltfWriter::kUByte, "VEC4", 3);
  const int weights = g.vec4({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0});
  // Inverse bind matrices: identity, and a translation by (0, −1, 0).
  const int ibm = g.add(std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                        GltfWriter::kFloat, "MAT4", 2);
  g.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
  g.node({{"mesh", 0}, {"skin", 0}, {"translation", {100, 0, 0}}});  // ignored
  g.node({{"children", {2}}});                                       // joint 0
  g.node({{"translation", {0, 5, 0}}});                              // joint 1
  g.doc["skins"] = json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", ibm}}});
  g.scene({0, 1});
  const Mesh m = load(dir, g, "skin.gltf");
  CHECK(m.positions[0] == glm::vec3(0, 0, 0));  // joint 0 only
  CHECK(m.positions[1] == glm::vec3(1, 4, 0));  // joint 1: +5 −1
  CHECK(m.positions[2] == glm::vec3(0, 3, 0));  // half and half: +2
  g.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
      g.add(raw<uint8_t>({0, 0, 0, 0, 7, 0, 0, 0, 0, 1, 0, 0}), GltfWriter::kUByte, "VEC4", 3);
  CHECK_THAT(error_of(dir, g, "badjoint.gltf"),
             Catch::Contains("JOINTS_0: vertex 1 names joint 7 of a skin with 2 joints"));
}

TEST_CASE("glTF: morph targets at the mesh's default weights, a node's weights overriding", "[io]") {
  test::ScratchDir dir("gltf_morph");
  GltfWriter g = triangle();
  const int d0 = g.vec3({0, 0, 2, 0, 0, 2, 0, 0, 2});
  // Target 1 as a sparse accessor without a buffer view: zeros, vertex 0 moved by (2, 0, 0).
  const int idx = g.view(raw<uint16_t>({0}));
  const int val = g.view(std::vector<float>{2, 0, 0});
  const int d1 = g.accessor(-1, GltfWriter::kFloat, "VEC3", 3);
  g.doc["accessors"][static_cast<std::size_t>(d1)]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", idx}, {"componentType", GltfWriter::kUShort}}},
      {"values", {{"bufferView", val}}}};
  g.doc["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", d0}}, {{"POSITION", d1}}});
  g.doc["meshes"][0]["weights"] = {0.5, 0.25};
  g.node({{"mesh", 0}, {"weights", {0, 1}}, {"translation", {10, 0, 0}}});
  g.scene({0, 1});
  const Mesh m = load(dir, g, "morph.gltf");
  REQUIRE(m.vertex_count() == 6);
  CHECK(m.positions[0] == glm::vec3(0.5f, 0, 1));  // 0.5·(0,0,2) + 0.25·(2,0,0)
  CHECK(m.positions[1] == glm::vec3(1, 0, 1));
  CHECK(m.positions[3] == glm::vec3(12, 0, 0));  // node weights (0, 1), translated
  CHECK(m.positions[4] == glm::vec3(11, 0, 0));
  g.doc["meshes"][0]["weights"] = {0.5};
  CHECK_THAT(error_of(dir, g, "weights.gltf"),
             Catch::Contains("meshes[0].weights has 1 weights but") && Catch::Contains("has 2 morph targets"));
}

TEST_CASE("glTF: a sparse accessor substitutes its values over the buffer view's", "[io]") {
  test::ScratchDir dir("gltf_sparse");
  GltfWriter g = triangle();
  const int idx = g.view(raw<uint8_t>({2}));
  const int val = g.view(std::vector<float>{0, 7, 0});
  g.doc["accessors"][0]["sparse"] = {{"count", 1},
                                     {"indices", {{"bufferView", idx}, {"componentType", GltfWriter::kUByte}}},
                                     {"values", {{"bufferView", val}}}};
  const Mesh m = load(dir, g, "sparse.gltf");
  CHECK(m.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 7, 0}});
  g.bin[g.doc["bufferViews"][static_cast<std::size_t>(idx)]["byteOffset"].get<std::size_t>()] = 9;
  CHECK_THAT(error_of(dir, g, "sparse_bad.gltf"),
             Catch::Contains("accessors[0].sparse.indices: sparse index 9 at position 0 is out of range (3 elements)"));
}

TEST_CASE("glTF: extensionsRequired: unknown ones refused by name, texture-only ones noted", "[io]") {
  test::ScratchDir dir("gltf_ext");
  GltfWriter g = triangle();
  g.require("EXT_mesh_gpu_instancing");
  CHECK_THAT(error_of(dir, g, "inst.gltf"),
             Catch::Contains("requires the extension EXT_mesh_gpu_instancing, which vkbtf does not support"));
  GltfWriter k = triangle();
  k.require("KHR_meshopt_compression");
  CHECK_THAT(error_of(dir, k, "khrmeshopt.gltf"),
             Catch::Contains("KHR_meshopt_compression") && Catch::Contains("0.18"));
  GltfWriter t = triangle();
  t.require("KHR_texture_transform");
  t.require("KHR_materials_clearcoat");
  std::vector<std::string> notes;
  const Mesh m = load(dir, t, "tex.gltf", {MeshMapping::Auto, &notes});
  CHECK(m.triangle_count() == 1);
  REQUIRE(notes.size() == 2);
  CHECK_THAT(notes[0], Catch::Contains("KHR_texture_transform concerns only textures or materials"));
}

TEST_CASE("glTF: a buffer file name the file system refuses is an error, not a crash", "[io]") {
  // Found by fuzz_gltf: a 5000-character uri made the file lookup throw past the loader.
  test::ScratchDir dir("gltf_long_uri");
  const GltfWriter g = triangle();
  const auto p = dir / "long.gltf";
  g.write_gltf_external(p, std::string(5000, 'a') + ".bin", "short.bin");
  std::string message = "(loaded)";
  try {
    (void)load_gltf_mesh(p);
  } catch (const Error& e) {
    message = e.what();
  }
  CHECK_THAT(message, Catch::Contains("buffers[0].uri: the buffer file") &&
                          Catch::Contains("cannot be looked up: File name too long"));
}

TEST_CASE("glTF: schema errors name the field, never 'no triangles'", "[io]") {
  test::ScratchDir dir("gltf_schema");
  struct Case {
    const char* what;
    std::function<void(json&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"count as a string", [](json& d) { d["accessors"][0]["count"] = "3"; },
       "accessors[0].count: expected an integer, found string"},
      {"primitives not an array", [](json& d) { d["meshes"][0]["primitives"] = 3; },
       "meshes[0].primitives: expected an array, found number"},
      {"mesh index out of range", [](json& d) { d["nodes"][0]["mesh"] = 4; },
       "nodes[0].mesh: meshes[4] does not exist (1 meshes)"},
      {"mesh index wrongly typed", [](json& d) { d["nodes"][0]["mesh"] = "0"; },
       "nodes[0].mesh: expected an integer, found string"},
      {"scene nodes not indices", [](json& d) { d["scenes"][0]["nodes"] = {"a"}; },
       "scenes[0].nodes[0]: \"a\" is not a node index"},
      {"default scene missing", [](json& d) { d["scene"] = 3; }, "scene: scenes[3] does not exist (1 scenes)"},
      {"component type unknown", [](json& d) { d["accessors"][1]["componentType"] = 5130; },
       "accessors[1].componentType: 5130 is not a glTF component type"},
      {"accessor type unknown", [](json& d) { d["accessors"][1]["type"] = "VEC5"; },
       "accessors[1].type: \"VEC5\" is not a glTF accessor type"},
      {"buffer view without length", [](json& d) { d["bufferViews"][0].erase("byteLength"); },
       "bufferViews[0].byteLength is missing"},
      {"attributes not an object", [](json& d) { d["meshes"][0]["primitives"][0]["attributes"] = json::array(); },
       "meshes[0].primitives[0].attributes: expected an object, found array"},
      {"translation of 2 numbers",
       [](json& d) {
         d["nodes"][0]["translation"] = {1, 2};
       },
       "nodes[0].translation: expected 3 numbers, found 2"},
      {"mode out of range", [](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; },
       "meshes[0].primitives[0].mode: 9 is outside [0, 6]"},
      {"two parents",
       [](json& d) {
         d["nodes"].push_back({{"children", {0}}});
         d["nodes"].push_back({{"children", {0}}});
       },
       "nodes[0] is already a child of nodes[1]"},
      {"version 1", [](json& d) { d["asset"]["version"] = "1.0"; },
       "asset.version is \"1.0\"; only glTF 2.x is supported"},
      {"a count alone asking for gigabytes",
       [](json& d) {
         d["accessors"][0].erase("bufferView");
         d["accessors"][0]["count"] = 200000000;
       },
       "accessors[0]: 200000000 elements without a buffer view exceed the 1024 MiB limit"},
      {"position as VEC2", [](json& d) { d["accessors"][0]["type"] = "VEC2"; },
       "attributes.POSITION (accessors[0]) has 2 components, expected 3"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    GltfWriter g = triangle();
    c.edit(g.doc);
    const std::string e = error_of(dir, g, "schema.gltf");
    CHECK_THAT(e, Catch::StartsWith((dir / "schema.gltf").string() + ": ") && Catch::Contains(c.message));
  }
  GltfWriter lines = triangle();
  lines.doc["meshes"][0]["primitives"][0]["mode"] = 1;
  CHECK_THAT(error_of(dir, lines, "lines.gltf"),
             Catch::Contains("no triangles in the default scene (1 point or line primitives skipped)"));
}
