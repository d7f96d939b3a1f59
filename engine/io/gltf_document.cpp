// glTF 2.0 container and schema: the .glb chunks or the JSON text, asset.version, buffers (GLB
// binary chunk, base64 data: URIs, files next to the document) and checked field access.
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string_view>
#include <system_error>

#include "core/error.hpp"
#include "io/gltf_document.hpp"

namespace vkbtf::gltf {

void check_required_extensions(const Document& d, const MeshLoadOptions& options);  // gltf_extensions.cpp

namespace {

std::string join(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Object: return "an object";
    case Kind::Array: return "an array";
    case Kind::String: return "a string";
    case Kind::Number: return "a number";
    case Kind::Integer: return "an integer";
    default: return "a boolean";
  }
}

bool is_kind(const json& v, Kind k) {
  switch (k) {
    case Kind::Object: return v.is_object();
    case Kind::Array: return v.is_array();
    case Kind::String: return v.is_string();
    case Kind::Number: return v.is_number();
    case Kind::Integer:
      return v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>() &&
                                       std::fabs(v.get<double>()) < 9e15);
    default: return v.is_boolean();
  }
}

std::vector<uint8_t> read_file(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  VKBTF_CHECK(in, path.string() << ": cannot open " << what);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  VKBTF_CHECK(size >= 0 && size < (std::streamoff{1} << 32), path.string() << ": cannot read " << what);
  in.seekg(0);
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  VKBTF_CHECK(in || bytes.empty(), path.string() << ": cannot read " << what);
  return bytes;
}

uint32_t le32(const uint8_t* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;
  if (c == '/' || c == '_') return 63;
  return -1;
}

// Decodes base64 (standard or URL alphabet, '=' padding optional); nullopt on a bad character.
std::optional<std::vector<uint8_t>> base64_decode(std::string_view text) {
  std::vector<uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    const int v = base64_value(c);
    if (v < 0) return std::nullopt;
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>(acc >> bits));
    }
  }
  return out;
}

std::string percent_decode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

void load_buffers(Document& d, const std::vector<uint8_t>* bin_chunk) {
  const json& buffers = d.array("buffers");
  d.buffers.resize(buffers.size());
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const json& b = d.element("buffers", i);
    const std::string where = "buffers[" + std::to_string(i) + "]";
    const auto length = static_cast<std::size_t>(int_field(d, b, where, "byteLength", 0, 1, int64_t{1} << 40, true));
    const json* uri = field(d, b, where, "uri", Kind::String);
    std::vector<uint8_t> data;
    if (!uri) {
      const json* ext = field(d, b, where, "extensions", Kind::Object);
      const bool fallback = ext && ext->contains("EXT_meshopt_compression");
      if (i == 0 && bin_chunk) {
        data = *bin_chunk;
      } else if (fallback) {
        continue;  // a placeholder for meshopt-compressed views: never read
      } else {
        d.fail(where + " has no uri" + std::string(bin_chunk ? "" : " and the file has no binary chunk"));
      }
    } else {
      const std::string u = uri->get<std::string>();
      if (u.rfind("data:", 0) == 0) {
        const std::size_t comma = u.find(',');
        if (comma == std::string::npos || u.substr(0, comma).find(";base64") == std::string::npos)
          d.fail(where + ".uri: a data URI that is not base64");
        auto decoded = base64_decode(std::string_view(u).substr(comma + 1));
        if (!decoded) d.fail(where + ".uri: the data URI is not valid base64");
        data = std::move(*decoded);
      } else {
        const std::filesystem::path file = d.path.parent_path() / percent_decode(u);
        std::error_code status;  // a name the file system refuses (too long, ...) is an error too
        if (!std::filesystem::is_regular_file(file, status))
          d.fail(where + ".uri: the buffer file " + file.string() +
                 (status && status != std::errc::no_such_file_or_directory ? " cannot be looked up: " + status.message()
                                                                           : " does not exist"));
        data = read_file(file, "the buffer file");
      }
    }
    if (data.size() < length)
      d.fail(where + " holds " + std::to_string(data.size()) + " bytes, fewer than its byteLength " +
             std::to_string(length));
    data.resize(length);
    d.buffers[i] = std::move(data);
  }
}

}  // namespace

void Document::fail(const std::string& problem) const { throw file_error(path, problem); }

const json& Document::array(const char* key) const {
  static const json empty = json::array();
  const auto it = root.find(key);
  if (it == root.end()) return empty;
  if (!it->is_array()) fail(std::string(key) + ": expected an array");
  return *it;
}

const json& Document::element(const char* key, std::size_t i) const {
  const json& a = array(key);
  if (i >= a.size())
    fail(std::string(key) + "[" + std::to_string(i) + "] does not exist (" + std::to_string(a.size()) + " " + key +
         ")");
  if (!a[i].is_object()) fail(std::string(key) + "[" + std::to_string(i) + "]: expected an object");
  return a[i];
}

const json* field(const Document& d, const json& obj, const std::string& where, const char* key, Kind kind,
                  bool required) {
  const auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) d.fail(join(where, key) + " is missing");
    return nullptr;
  }
  if (!is_kind(*it, kind)) d.fail(join(where, key) + ": expected " + kind_name(kind) + ", found " + it->type_name());
  return &*it;
}

int64_t int_field(const Document& d, const json& obj, const std::string& where, const char* key, int64_t fallback,
                  int64_t lo, int64_t hi, bool required) {
  const json* v = field(d, obj, where, key, Kind::Integer, required);
  if (!v) return fallback;
  const double x = v->get<double>();
  if (x < static_cast<double>(lo) || x > static_cast<double>(hi))
    d.fail(join(where, key) + ": " + v->dump() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "]");
  return static_cast<int64_t>(x);
}

int index_field(const Document& d, const json& obj, const std::string& where, const char* key, const char* target,
                bool required) {
  const json* v = field(d, obj, where, key, Kind::Integer, required);
  if (!v) return -1;
  const double x = v->get<double>();
  const std::size_t n = d.array(target).size();
  if (x < 0 || x >= static_cast<double>(n))
    d.fail(join(where, key) + ": " + target + "[" + v->dump() + "] does not exist (" + std::to_string(n) + " " +
           target + ")");
  return static_cast<int>(x);
}

bool bool_field(const Document& d, const json& obj, const std::string& where, const char* key, bool fallback) {
  const json* v = field(d, obj, where, key, Kind::Boolean);
  return v ? v->get<bool>() : fallback;
}

std::vector<double> numbers_field(const Document& d, const json& obj, const std::string& where, const char* key,
                                  std::size_t count) {
  const json* v = field(d, obj, where, key, Kind::Array);
  if (!v) return {};
  if (count && v->size() != count)
    d.fail(join(where, key) + ": expected " + std::to_string(count) + " numbers, found " + std::to_string(v->size()));
  std::vector<double> out;
  out.reserve(v->size());
  for (const json& x : *v) {
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      d.fail(join(where, key) + ": expected finite numbers, found " + x.dump());
    out.push_back(x.get<double>());
  }
  return out;
}

Document read_document(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const std::string ext = path.extension().string();
  VKBTF_CHECK(ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB",
              path.string() << ": unsupported mesh file (expected .gltf, .glb or builtin:NAME)");
  VKBTF_CHECK(std::filesystem::is_regular_file(path), path.string() << ": cannot open the mesh file");
  const std::vector<uint8_t> bytes = read_file(path, "the mesh file");
  VKBTF_CHECK(!bytes.empty(), path.string() << ": the mesh file is empty");

  Document d;
  d.path = path;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string_view text;
  std::optional<std::vector<uint8_t>> bin;
  auto bad_glb = [&](const std::string& why) { d.fail("not a valid glTF 2.0 binary (.glb) file: " + why); };
  if (binary) {
    if (bytes.size() < 20) bad_glb("shorter than its header");
    if (le32(bytes.data() + 4) != 2) bad_glb("container version " + std::to_string(le32(bytes.data() + 4)) + ", not 2");
    const std::size_t total = le32(bytes.data() + 8);
    if (total > bytes.size())
      bad_glb("the header says " + std::to_string(total) + " bytes, the file has " + std::to_string(bytes.size()));
    std::size_t at = 12;
    while (at + 8 <= total) {
      const std::size_t len = le32(bytes.data() + at), type = le32(bytes.data() + at + 4);
      if (len > total - at - 8) bad_glb("chunk at byte " + std::to_string(at) + " runs past the end of the file");
      const uint8_t* body = bytes.data() + at + 8;
      if (at == 12) {
        if (type != 0x4E4F534Au) bad_glb("the first chunk is not JSON");
        text = std::string_view(reinterpret_cast<const char*>(body), len);
      } else if (type == 0x004E4942u && !bin) {
        bin.emplace(body, body + len);
      }
      at += 8 + len;
    }
    if (text.empty()) bad_glb("no JSON chunk");
  } else {
    text = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  const std::string kind = binary ? "binary (.glb)" : "JSON";
  try {
    d.root = json::parse(text);
  } catch (const json::exception& e) {
    std::string why = e.what();
    const std::size_t bracket = why.find("] ");
    if (why.rfind("[json.", 0) == 0 && bracket != std::string::npos) why = why.substr(bracket + 2);
    d.fail("not a valid glTF 2.0 " + kind + " file: the JSON does not parse (" + why + ")");
  }
  if (!d.root.is_object()) d.fail("not a valid glTF 2.0 " + kind + " file: the JSON is not an object");
  const json* asset = field(d, d.root, "", "asset", Kind::Object);
  if (!asset) d.fail("not a valid glTF 2.0 " + kind + " file: no \"asset\" object");
  const json* version = field(d, *asset, "asset", "version", Kind::String, true);
  if (version->get<std::string>().rfind("2.", 0) != 0)
    d.fail("asset.version is \"" + version->get<std::string>() + "\"; only glTF 2.x is supported");
  check_required_extensions(d, options);
  load_buffers(d, bin ? &*bin : nullptr);
  d.decoded_views.resize(d.array("bufferViews").size());
  return d;
}

}  // namespace vkbtf::gltf
