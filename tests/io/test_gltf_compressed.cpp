// Compressed glTF: KHR_draco_mesh_compression and EXT_meshopt_compression files encoded here with
// the same libraries the loader decodes with (Draco's encoder, meshoptimizer's encoders) load to
// exactly the geometry that was encoded; corrupt compressed data is an error naming the field.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>

#include <glm/geometric.hpp>

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include "core/error.hpp"
#include "io/gltf_mesh.hpp"
#include "io/gltf_writer.hpp"
#include "io/mesh_builtin.hpp"
#include "support.hpp"

using namespace vkbtf;
using test::GltfWriter;
using json = nlohmann::json;

namespace {

// Each triangle as its three (position, uv) corners, rotated so the smallest corner comes first
// (winding kept), the list sorted: equal for meshes that draw the same triangles in any order.
using Corner = std::array<float, 5>;
std::vector<std::array<Corner, 3>> triangles(const Mesh& m) {
  std::vector<std::array<Corner, 3>> out;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    std::array<Corner, 3> c;
    for (std::size_t k = 0; k < 3; ++k) {
      const uint32_t i = m.indices[t + k];
      c[k] = {m.positions[i].x, m.positions[i].y, m.positions[i].z, m.uvs[i].x, m.uvs[i].y};
    }
    const auto first = std::min_element(c.begin(), c.end()) - c.begin();
    std::rotate(c.begin(), c.begin() + first, c.end());
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A small source mesh: the built-in sphere at low detail.
Mesh source() { return make_builtin_mesh("sphere", 8); }

}  // namespace

TEST_CASE("glTF: a Draco-compressed file (KHR_draco_mesh_compression) decodes to the encoded triangles", "[io]") {
  test::ScratchDir dir("gltf_draco");
  const Mesh src = source();
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(static_cast<int>(src.triangle_count()));
  const int pos_att = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int uv_att = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  for (std::size_t t = 0; t < src.triangle_count(); ++t) {
    const uint32_t a = src.indices[3 * t], b = src.indices[3 * t + 1], c = src.indices[3 * t + 2];
    builder.SetAttributeValuesForFace(pos_att, draco::FaceIndex(static_cast<uint32_t>(t)), &src.positions[a],
                                      &src.positions[b], &src.positions[c]);
    builder.SetAttributeValuesForFace(uv_att, draco::FaceIndex(static_cast<uint32_t>(t)), &src.uvs[a], &src.uvs[b],
                                      &src.uvs[c]);
  }
  const std::unique_ptr<draco::Mesh> dm = builder.Finalize();
  REQUIRE(dm);
  draco::Encoder encoder;
  encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);  // no quantisation: lossless
  draco::EncoderBuffer encoded;
  REQUIRE(encoder.EncodeMeshToBuffer(*dm, &encoded).ok());

  GltfWriter g;
  g.require("KHR_draco_mesh_compression");
  const int view = g.view(encoded.data(), encoded.size());
  const int pa = g.accessor(-1, GltfWriter::kFloat, "VEC3", dm->num_points());
  const int ua = g.accessor(-1, GltfWriter::kFloat, "VEC2", dm->num_points());
  const int ia = g.accessor(-1, GltfWriter::kUInt, "SCALAR", std::size_t{dm->num_faces()} * 3);
  json prim = {{"attributes", {{"POSITION", pa}, {"TEXCOORD_0", ua}}},
               {"indices", ia},
               {"extensions",
                {{"KHR_draco_mesh_compression",
                  {{"bufferView", view},
                   {"attributes",
                    {{"POSITION", dm->attribute(pos_att)->unique_id()},
                     {"TEXCOORD_0", dm->attribute(uv_att)->unique_id()}}}}}}}};
  g.doc["meshes"].push_back({{"primitives", {prim}}});
  g.node({{"mesh", 0}});
  g.scene({0});
  g.write_glb(dir / "draco.glb");
  const Mesh m = load_gltf_mesh(dir / "draco.glb");
  CHECK(m.triangle_count() == src.triangle_count());
  CHECK(triangles(m) == triangles(src));

  // Corrupt the compressed bytes: an error naming the extension, not a crash.
  GltfWriter bad = g;
  const auto off = bad.doc["bufferViews"][static_cast<std::size_t>(view)]["byteOffset"].get<std::size_t>();
  std::fill(bad.bin.begin() + static_cast<std::ptrdiff_t>(off), bad.bin.begin() + static_cast<std::ptrdiff_t>(off + 12),
            0xAB);
  bad.write_glb(dir / "bad.glb");
  CHECK_THROWS_WITH(
      load_gltf_mesh(dir / "bad.glb"),
      Catch::Contains("meshes[0].primitives[0].extensions.KHR_draco_mesh_compression: the Draco data does not decode"));
  // A Draco attribute id the data does not have.
  GltfWriter wrong = g;
  wrong.doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] = 9;
  wrong.write_glb(dir / "wrong.glb");
  CHECK_THROWS_WITH(load_gltf_mesh(dir / "wrong.glb"),
                    Catch::Contains("attributes.POSITION: the Draco data has no attribute with id 9"));
}

TEST_CASE("glTF: a meshopt-compressed file (EXT_meshopt_compression) decodes exactly", "[io]") {
  test::ScratchDir dir("gltf_meshopt");
  const Mesh src = source();
  const std::size_t n = src.vertex_count();
  struct Vertex {
    float p[3], uv[2];
  };
  std::vector<Vertex> vertices(n);
  for (std::size_t i = 0; i < n; ++i)
    vertices[i] = {{src.positions[i].x, src.positions[i].y, src.positions[i].z}, {src.uvs[i].x, src.uvs[i].y}};
  std::vector<unsigned char> vbuf(meshopt_encodeVertexBufferBound(n, sizeof(Vertex)));
  vbuf.resize(meshopt_encodeVertexBuffer(vbuf.data(), vbuf.size(), vertices.data(), n, sizeof(Vertex)));
  std::vector<unsigned char> ibuf(meshopt_encodeIndexBufferBound(src.indices.size(), n));
  ibuf.resize(meshopt_encodeIndexBuffer(ibuf.data(), ibuf.size(), src.indices.data(), src.indices.size()));
  REQUIRE((!vbuf.empty() && !ibuf.empty()));

  GltfWriter g;
  g.require("EXT_meshopt_compression");
  const int vsrc = g.view(vbuf.data(), vbuf.size()), isrc = g.view(ibuf.data(), ibuf.size());
  const std::size_t voff = g.doc["bufferViews"][static_cast<std::size_t>(vsrc)]["byteOffset"];
  const std::size_t ioff = g.doc["bufferViews"][static_cast<std::size_t>(isrc)]["byteOffset"];
  // The decoded views live in buffer 1, a fallback placeholder without data.
  g.doc["bufferViews"].push_back({{"buffer", 1},
                                  {"byteLength", n * sizeof(Vertex)},
                                  {"byteStride", sizeof(Vertex)},
                                  {"extensions",
                                   {{"EXT_meshopt_compression",
                                     {{"buffer", 0},
                                      {"byteOffset", voff},
                                      {"byteLength", vbuf.size()},
                                      {"byteStride", sizeof(Vertex)},
                                      {"count", n},
                                      {"mode", "ATTRIBUTES"}}}}}});
  g.doc["bufferViews"].push_back({{"buffer", 1},
                                  {"byteLength", src.indices.size() * 4},
                                  {"extensions",
                                   {{"EXT_meshopt_compression",
                                     {{"buffer", 0},
                                      {"byteOffset", ioff},
                                      {"byteLength", ibuf.size()},
                                      {"byteStride", 4},
                                      {"count", src.indices.size()},
                                      {"mode", "TRIANGLES"}}}}}});
  const int vview = static_cast<int>(g.doc["bufferViews"].size() - 2), iview = vview + 1;
  const int pa = g.accessor(vview, GltfWriter::kFloat, "VEC3", n);
  const int ua = g.accessor(vview, GltfWriter::kFloat, "VEC2", n);
  g.doc["accessors"][static_cast<std::size_t>(ua)]["byteOffset"] = 12;
  const int ia = g.accessor(iview, GltfWriter::kUInt, "SCALAR", src.indices.size());
  g.mesh({{"POSITION", pa}, {"TEXCOORD_0", ua}}, ia);
  g.node({{"mesh", 0}});
  g.scene({0});
  const auto bin = g.padded_bin();
  g.doc["buffers"] = json::array({{{"byteLength", bin.size()}},
                                  {{"byteLength", n * sizeof(Vertex) + src.indices.size() * 4},
                                   {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}});
  g.write_glb(dir / "meshopt.glb");
  const Mesh m = load_gltf_mesh(dir / "meshopt.glb");
  CHECK(m.positions == src.positions);
  CHECK(m.uvs == src.uvs);
  CHECK(m.indices == src.indices);

  // Normals through the OCTAHEDRAL filter: 8-bit octahedral, stored as normalised bytes.
  std::vector<float> nrm4(n * 4);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) nrm4[4 * i + static_cast<std::size_t>(c)] = src.normals[i][c];
  std::vector<unsigned char> oct(n * 4);
  meshopt_encodeFilterOct(oct.data(), n, 4, 8, nrm4.data());
  std::vector<unsigned char> nbuf(meshopt_encodeVertexBufferBound(n, 4));
  nbuf.resize(meshopt_encodeVertexBuffer(nbuf.data(), nbuf.size(), oct.data(), n, 4));
  GltfWriter gn = g;
  const int nsrc = gn.view(nbuf.data(), nbuf.size());
  gn.doc["bufferViews"].push_back(
      {{"buffer", 1},
       {"byteLength", n * 4},
       {"byteStride", 4},
       {"extensions",
        {{"EXT_meshopt_compression",
          {{"buffer", 0},
           {"byteOffset", gn.doc["bufferViews"][static_cast<std::size_t>(nsrc)]["byteOffset"]},
           {"byteLength", nbuf.size()},
           {"byteStride", 4},
           {"count", n},
           {"mode", "ATTRIBUTES"},
           {"filter", "OCTAHEDRAL"}}}}}});
  gn.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
      gn.accessor(static_cast<int>(gn.doc["bufferViews"].size() - 1), GltfWriter::kByte, "VEC3", n, true);
  gn.doc["buffers"][1]["byteLength"] = n * sizeof(Vertex) + src.indices.size() * 4 + n * 4;
  gn.write_glb(dir / "normals.glb");
  const Mesh mn = load_gltf_mesh(dir / "normals.glb");
  float worst = 1;
  for (std::size_t i = 0; i < n; ++i) worst = std::min(worst, glm::dot(mn.normals[i], src.normals[i]));
  CHECK(worst > 0.999f);  // 8-bit octahedral: within about 2.5°
  CHECK(worst < 1.0f);    // and really quantised

  GltfWriter bad = g;
  bad.bin[voff] = 0x00;  // the vertex stream's header byte
  bad.write_glb(dir / "bad.glb");
  CHECK_THROWS_WITH(
      load_gltf_mesh(dir / "bad.glb"),
      Catch::Contains("bufferViews[2].extensions.EXT_meshopt_compression: the compressed data does not decode"));
  GltfWriter length = g;
  length.doc["bufferViews"][2]["byteLength"] = 4;
  length.write_glb(dir / "length.glb");
  CHECK_THROWS_WITH(load_gltf_mesh(dir / "length.glb"), Catch::Contains("differs from the buffer view's byteLength 4"));
  GltfWriter mode = g;
  mode.doc["bufferViews"][2]["extensions"]["EXT_meshopt_compression"]["mode"] = "VERTICES";
  mode.write_glb(dir / "mode.glb");
  CHECK_THROWS_WITH(load_gltf_mesh(dir / "mode.glb"),
                    Catch::Contains("mode: \"VERTICES\" is not ATTRIBUTES, TRIANGLES or INDICES"));
}
