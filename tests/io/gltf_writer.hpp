// Test helper: builds glTF 2.0 documents in memory (one buffer; each added array gets its own
// buffer view and accessor) and writes them as .gltf with an embedded data URI, as .gltf with an
// external .bin, or as .glb. The JSON stays editable (doc) so tests can break any field.
#pragma once
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vkbtf::test {

inline std::string base64(const std::vector<unsigned char>& in) {
  static const char* const abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const uint32_t b = (uint32_t{in[i]} << 16) | (i + 1 < in.size() ? uint32_t{in[i + 1]} << 8 : 0u) |
                       (i + 2 < in.size() ? uint32_t{in[i + 2]} : 0u);
    out += abc[(b >> 18) & 63];
    out += abc[(b >> 12) & 63];
    out += i + 1 < in.size() ? abc[(b >> 6) & 63] : '=';
    out += i + 2 < in.size() ? abc[b & 63] : '=';
  }
  return out;
}

struct GltfWriter {
  using json = nlohmann::json;
  static constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126;

  std::vector<unsigned char> bin;
  json doc = {{"asset", {{"version", "2.0"}}},
              {"bufferViews", json::array()},
              {"accessors", json::array()},
              {"meshes", json::array()},
              {"nodes", json::array()}};

  // Raw bytes as a new buffer view (4-byte aligned) of buffer 0; returns its index.
  int view(const void* data, std::size_t bytes, std::size_t stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + bytes);
    if (bytes) std::memcpy(bin.data() + offset, data, bytes);
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (stride) v["byteStride"] = stride;
    doc["bufferViews"].push_back(v);
    return static_cast<int>(doc["bufferViews"].size() - 1);
  }
  template <typename T>
  int view(const std::vector<T>& values) {
    return view(values.data(), values.size() * sizeof(T));
  }

  int accessor(int view_index, int component_type, const char* type, std::size_t count, bool normalized = false) {
    json a = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view_index >= 0) a["bufferView"] = view_index;
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(a);
    return static_cast<int>(doc["accessors"].size() - 1);
  }
  template <typename T>
  int add(const std::vector<T>& values, int component_type, const char* type, std::size_t count,
          bool normalized = false) {
    return accessor(view(values), component_type, type, count, normalized);
  }
  int vec3(const std::vector<float>& v) { return add(v, kFloat, "VEC3", v.size() / 3); }
  int vec2(const std::vector<float>& v) { return add(v, kFloat, "VEC2", v.size() / 2); }
  int vec4(const std::vector<float>& v) { return add(v, kFloat, "VEC4", v.size() / 4); }
  int u16(const std::vector<uint16_t>& v) { return add(v, kUShort, "SCALAR", v.size()); }
  int u32(const std::vector<uint32_t>& v) { return add(v, kUInt, "SCALAR", v.size()); }

  // A mesh of one primitive; returns the mesh index.
  int mesh(const json& attributes, int indices = -1, int mode = 4) {
    json p = {{"attributes", attributes}};
    if (indices >= 0) p["indices"] = indices;
    if (mode != 4) p["mode"] = mode;
    doc["meshes"].push_back({{"primitives", json::array({p})}});
    return static_cast<int>(doc["meshes"].size() - 1);
  }
  int node(const json& n) {
    doc["nodes"].push_back(n);
    return static_cast<int>(doc["nodes"].size() - 1);
  }
  void scene(const std::vector<int>& roots) {
    doc["scenes"] = json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
  }
  void require(const std::string& extension) {
    doc["extensionsUsed"].push_back(extension);
    doc["extensionsRequired"].push_back(extension);
  }

  std::vector<unsigned char> padded_bin() const {
    std::vector<unsigned char> b = bin;
    while (b.size() % 4) b.push_back(0);
    return b;
  }
  json with_buffer(const json& buffer0) const {
    json d = doc;
    if (!d.contains("buffers")) d["buffers"] = json::array({buffer0});
    else d["buffers"][0] = buffer0;
    return d;
  }
  std::string gltf_text() const {
    const auto b = padded_bin();
    return with_buffer({{"byteLength", b.size()}, {"uri", "data:application/octet-stream;base64," + base64(b)}})
        .dump(1);
  }
  std::vector<unsigned char> glb() const {
    const auto b = padded_bin();
    std::string text = with_buffer({{"byteLength", b.size()}}).dump();
    while (text.size() % 4) text += ' ';
    std::vector<unsigned char> out;
    auto w32 = [&](std::size_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    w32(0x46546C67), w32(2), w32(12 + 8 + text.size() + 8 + b.size());
    w32(text.size()), w32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    w32(b.size()), w32(0x004E4942);
    out.insert(out.end(), b.begin(), b.end());
    return out;
  }

  void write_gltf(const std::filesystem::path& p) const { std::ofstream(p, std::ios::binary) << gltf_text(); }
  void write_glb(const std::filesystem::path& p) const {
    const auto bytes = glb();
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  // `p` (.gltf) referring to `bin_name` (a relative URI, may need percent-encoding) written beside it.
  void write_gltf_external(const std::filesystem::path& p, const std::string& bin_uri,
                           const std::string& bin_file) const {
    const auto b = padded_bin();
    std::ofstream(p, std::ios::binary) << with_buffer({{"byteLength", b.size()}, {"uri", bin_uri}}).dump(1);
    std::ofstream(p.parent_path() / bin_file, std::ios::binary)
        .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  }
};

}  // namespace vkbtf::test
