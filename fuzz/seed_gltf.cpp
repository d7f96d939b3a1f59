// glTF 2.0 seed files for fuzz_gltf, built from the built-in meshes (see seed_gltf.hpp).
#include "seed_gltf.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "io/mesh_builtin.hpp"

namespace fs = std::filesystem;

namespace vkbtf::fuzz {
namespace {

std::string base64(const std::vector<unsigned char>& in) {
  static const char* const abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::uint32_t b = (std::uint32_t{in[i]} << 16) | (i + 1 < in.size() ? std::uint32_t{in[i + 1]} << 8 : 0u) |
                            (i + 2 < in.size() ? std::uint32_t{in[i + 2]} : 0u);
    out += abc[(b >> 18) & 63];
    out += abc[(b >> 12) & 63];
    out += i + 1 < in.size() ? abc[(b >> 6) & 63] : '=';
    out += i + 2 < in.size() ? abc[b & 63] : '=';
  }
  return out;
}

enum class IndexType { None, U8, U16, U32 };

// One buffer, one buffer view and accessor per attribute, one mesh, nodes as given.
struct Document {
  std::vector<unsigned char> bin;
  std::string views, accessors, attributes, indices;

  void add(const void* data, std::size_t bytes, int component_type, const char* type, std::size_t count,
           bool normalized, const char* attribute) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    const std::size_t index = views.empty() ? 0 : static_cast<std::size_t>(std::count(views.begin(), views.end(), '{'));
    views += std::string(views.empty() ? "" : ",") + "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
             ",\"byteLength\":" + std::to_string(bytes) + "}";
    accessors += std::string(accessors.empty() ? "" : ",") + "{\"bufferView\":" + std::to_string(index) +
                 ",\"componentType\":" + std::to_string(component_type) + ",\"count\":" + std::to_string(count) +
                 ",\"type\":\"" + type + "\"" + (normalized ? ",\"normalized\":true" : "") + "}";
    if (attribute)
      attributes += std::string(attributes.empty() ? "" : ",") + "\"" + attribute + "\":" + std::to_string(index);
    else indices = ",\"indices\":" + std::to_string(index);
  }

  [[nodiscard]] std::string json(const std::string& buffer_uri, const std::string& nodes, int mode) const {
    return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[" + nodes +
           "],\"meshes\":[{\"primitives\":[{\"attributes\":{" + attributes + "}" + indices +
           ",\"mode\":" + std::to_string(mode) + "}]}],\"accessors\":[" + accessors + "],\"bufferViews\":[" + views +
           "],\"buffers\":[{\"byteLength\":" + std::to_string(bin.size()) + buffer_uri + "}]}";
  }
};

Document document(const Mesh& m, IndexType index_type, bool normals, bool tangents, bool integer_uvs) {
  Document d;
  const std::size_t n = m.vertex_count();
  d.add(m.positions.data(), n * 12, 5126, "VEC3", n, false, "POSITION");
  if (normals) d.add(m.normals.data(), n * 12, 5126, "VEC3", n, false, "NORMAL");
  if (integer_uvs) {
    std::vector<std::uint16_t> uv;
    for (const auto& t : m.uvs)
      for (float c : {t.x, t.y}) uv.push_back(static_cast<std::uint16_t>(c * 65535.0f + 0.5f));
    d.add(uv.data(), uv.size() * 2, 5123, "VEC2", n, true, "TEXCOORD_0");
  } else {
    d.add(m.uvs.data(), n * 8, 5126, "VEC2", n, false, "TEXCOORD_0");
  }
  if (tangents) d.add(m.tangents.data(), n * 16, 5126, "VEC4", n, false, "TANGENT");
  const std::size_t count = m.indices.size();
  if (index_type == IndexType::U8 || index_type == IndexType::U16) {
    std::vector<unsigned char> bytes;
    for (std::uint32_t i : m.indices) {
      bytes.push_back(static_cast<unsigned char>(i));
      if (index_type == IndexType::U16) bytes.push_back(static_cast<unsigned char>(i >> 8));
    }
    d.add(bytes.data(), bytes.size(), index_type == IndexType::U8 ? 5121 : 5123, "SCALAR", count, false, nullptr);
  } else if (index_type == IndexType::U32) {
    d.add(m.indices.data(), count * 4, 5125, "SCALAR", count, false, nullptr);
  }
  return d;
}

// Without indices: the triangles' corners as separate vertices.
Mesh unindexed(const Mesh& m) {
  Mesh out;
  for (std::uint32_t i : m.indices) {
    out.positions.push_back(m.positions[i]);
    out.normals.push_back(m.normals[i]);
    out.uvs.push_back(m.uvs[i]);
    out.tangents.push_back(m.tangents[i]);
  }
  return out;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

void write_glb(const fs::path& p, const Document& d, const std::string& nodes) {
  std::string json = d.json("", nodes, 4);
  while (json.size() % 4) json += ' ';
  std::vector<unsigned char> bin = d.bin;
  while (bin.size() % 4) bin.push_back(0);
  std::vector<unsigned char> out;
  const auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534Au);  // JSON
  out.insert(out.end(), json.begin(), json.end());
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942u);  // BIN
  out.insert(out.end(), bin.begin(), bin.end());
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
}

}  // namespace

void write_gltf_seeds(const fs::path& folder) {
  const Mesh plane = make_builtin_mesh("plane", 1);
  const Mesh plane2 = make_builtin_mesh("plane", 2);
  const std::string one_node = "{\"mesh\":0}";
  const std::string tree =
      "{\"children\":[1],\"translation\":[1,0,0],\"scale\":[2,2,2]},"
      "{\"children\":[2],\"rotation\":[0,0.7071068,0,0.7071068]},"
      "{\"mesh\":0,\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,3,1]}";
  const auto embedded = [](const Document& d) {
    return ",\"uri\":\"data:application/octet-stream;base64," + base64(d.bin) + "\"";
  };
  {
    const Document d = document(plane, IndexType::U16, true, true, false);
    write(folder / "plane_u16.gltf", d.json(embedded(d), one_node, 4));
  }
  {
    const Document d = document(plane2, IndexType::U8, false, false, true);
    write(folder / "plane_u8_tree.gltf", d.json(embedded(d), tree, 4));
  }
  {
    const Document d = document(unindexed(plane), IndexType::None, true, false, false);
    write(folder / "plane_unindexed.gltf", d.json(embedded(d), one_node, 4));
  }
  write_glb(folder / "plane_u32.glb", document(plane2, IndexType::U32, true, true, false), one_node);
  write_glb(folder / "plane_tree.glb", document(plane, IndexType::U16, false, false, true), tree);
}

}  // namespace vkbtf::fuzz
