// glTF 2.0 internals shared by the loader's files (not installed): the parsed document (JSON and
// buffer bytes), schema-checked field access that names the field in its errors, buffer views
// (with EXT_meshopt_compression decoding) and accessor reading.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/mesh.hpp"

namespace vkbtf::gltf {

using nlohmann::json;

inline constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
                     kFloat = 5126;

struct Document {
  std::filesystem::path path;
  json root;
  std::vector<std::vector<uint8_t>> buffers;                       // each buffer's bytes (empty: a meshopt fallback)
  std::vector<std::optional<std::vector<uint8_t>>> decoded_views;  // meshopt-decoded buffer views

  [[noreturn]] void fail(const std::string& problem) const;

  // The top-level array `key` (empty when absent; an error when present and not an array), and
  // its element i, which must be an object ("nodes[3]: expected an object").
  [[nodiscard]] const json& array(const char* key) const;
  [[nodiscard]] const json& element(const char* key, std::size_t i) const;
};

// Reads the file (.glb container or JSON), checks asset.version and extensionsRequired, and loads
// every buffer (GLB binary chunk, data: URI or a file next to the document).
[[nodiscard]] Document read_document(const std::filesystem::path& path, const MeshLoadOptions& options);

// Field access on an object `obj` whose location is `where` (e.g. "accessors[2]"). Absent
// optional fields give the default; present fields of the wrong type or range are errors naming
// "where.key".
enum class Kind { Object, Array, String, Number, Integer, Boolean };
[[nodiscard]] const json* field(const Document& d, const json& obj, const std::string& where, const char* key,
                                Kind kind, bool required = false);
[[nodiscard]] int64_t int_field(const Document& d, const json& obj, const std::string& where, const char* key,
                                int64_t fallback, int64_t lo, int64_t hi, bool required = false);
// An index into the top-level array `target` (-1 when absent and optional).
[[nodiscard]] int index_field(const Document& d, const json& obj, const std::string& where, const char* key,
                              const char* target, bool required = false);
[[nodiscard]] bool bool_field(const Document& d, const json& obj, const std::string& where, const char* key,
                              bool fallback);
// `count` finite numbers (any count when 0); empty when absent.
[[nodiscard]] std::vector<double> numbers_field(const Document& d, const json& obj, const std::string& where,
                                                const char* key, std::size_t count);

// The bytes of buffer view `view` (decoded when it is meshopt-compressed) and its byteStride (0
// when not given).
struct ViewBytes {
  std::span<const uint8_t> bytes;
  std::size_t stride = 0;
};
[[nodiscard]] ViewBytes view_bytes(Document& d, int view, const std::string& where);
void decode_meshopt_view(Document& d, int view, const json& ext, const std::string& where);  // gltf_extensions.cpp

struct AccessorInfo {
  int index = -1;
  std::size_t count = 0;
  int component_type = 0, components = 0;
  bool normalized = false;
  std::string where;  // "accessors[i]"
};
[[nodiscard]] AccessorInfo accessor_info(const Document& d, int accessor);
[[nodiscard]] std::size_t component_size(int component_type);

// An accepted storage of an attribute: component type and whether it must be normalised
// (-1: either).
struct Format {
  int component_type;
  int normalized;
};
// vkbtf::Error naming `what` unless the accessor has `components` components in one of `formats`.
void check_format(const Document& d, const AccessorInfo& a, const std::string& what, int components,
                  std::initializer_list<Format> formats);

// All elements as floats (count × components, normalised integers mapped to [0, 1] / [−1, 1]),
// sparse substitution applied; every value checked finite.
[[nodiscard]] std::vector<float> read_floats(Document& d, const AccessorInfo& a, const std::string& what);
// An unsigned integer scalar accessor (indices, sparse indices) as uint32.
[[nodiscard]] std::vector<uint32_t> read_uints(Document& d, const AccessorInfo& a, const std::string& what);

// Integers from raw bytes as float; `normalized` maps them as glTF says.
void convert_components(const uint8_t* src, std::size_t count, std::size_t stride, int component_type, int components,
                        bool normalized, float* dst);

}  // namespace vkbtf::gltf
