// Binary glTF writer: the mesh's attributes packed into one BIN chunk, min/max on POSITION as the
// specification requires, the JSON chunk padded with spaces and the BIN chunk with zeros.
#include "io/gltf_write.hpp"

#include <cstring>
#include <fstream>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "core/atomic_output.hpp"
#include "core/error.hpp"

namespace vkbtf {

void write_glb(const Mesh& mesh, const std::filesystem::path& path, const GlbNode& node) {
  validate_mesh(mesh, path.string());
  using nlohmann::json;
  std::vector<uint8_t> bin;
  json views = json::array(), accessors = json::array();
  auto add = [&](const void* data, std::size_t bytes, int ctype, const char* type, std::size_t count, int target) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", ctype}, {"count", count}, {"type", type}});
    return static_cast<int>(accessors.size() - 1);
  };
  const std::size_t n = mesh.vertex_count();
  const int pos = add(mesh.positions.data(), n * 12, 5126, "VEC3", n, 34962);
  glm::vec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  accessors[static_cast<std::size_t>(pos)]["min"] = {lo.x, lo.y, lo.z};
  accessors[static_cast<std::size_t>(pos)]["max"] = {hi.x, hi.y, hi.z};
  json attributes = {{"POSITION", pos},
                     {"NORMAL", add(mesh.normals.data(), n * 12, 5126, "VEC3", n, 34962)},
                     {"TEXCOORD_0", add(mesh.uvs.data(), n * 8, 5126, "VEC2", n, 34962)}};
  if (node.write_tangents) attributes["TANGENT"] = add(mesh.tangents.data(), n * 16, 5126, "VEC4", n, 34962);
  const int indices = add(mesh.indices.data(), mesh.indices.size() * 4, 5125, "SCALAR", mesh.indices.size(), 34963);
  while (bin.size() % 4) bin.push_back(0);
  json n0 = {{"mesh", 0}, {"name", mesh.name.empty() ? "mesh" : mesh.name}};
  if (node.translation != std::array<double, 3>{0, 0, 0}) n0["translation"] = node.translation;
  if (node.rotation != std::array<double, 4>{0, 0, 0, 1}) n0["rotation"] = node.rotation;
  if (node.scale != std::array<double, 3>{1, 1, 1}) n0["scale"] = node.scale;
  const json doc = {{"asset", {{"version", "2.0"}, {"generator", "vkbtf"}}},
                    {"scene", 0},
                    {"scenes", {{{"nodes", {0}}}}},
                    {"nodes", {n0}},
                    {"meshes", {{{"primitives", {{{"attributes", attributes}, {"indices", indices}}}}}}},
                    {"accessors", accessors},
                    {"bufferViews", views},
                    {"buffers", {{{"byteLength", bin.size()}}}}};
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  VKBTF_CHECK(12 + 8 + text.size() + 8 + bin.size() < (uint64_t{1} << 32), path.string()
                                                                               << ": the mesh is too large for a .glb");
  std::vector<uint8_t> out;
  out.reserve(28 + text.size() + bin.size());
  auto u32 = [&](std::size_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  };
  u32(0x46546C67), u32(2), u32(12 + 8 + text.size() + 8 + bin.size());
  u32(text.size()), u32(0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  u32(bin.size()), u32(0x004E4942);
  out.insert(out.end(), bin.begin(), bin.end());

  AtomicOutput atomic(path);
  {
    std::ofstream f(atomic.temp_path(), std::ios::binary);
    f.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
    VKBTF_CHECK(f.good(), path.string() << ": cannot write the mesh file");
  }
  atomic.commit();
}

}  // namespace vkbtf
