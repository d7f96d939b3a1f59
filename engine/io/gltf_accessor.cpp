// glTF 2.0 data access: buffer views (bounds, stride, meshopt-decoded ones), accessors (type,
// component type, count, byte ranges), sparse substitution and the integer-to-float conversions
// of normalised and quantised attributes.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "io/gltf_document.hpp"

namespace vkbtf::gltf {

namespace {

// Accessors without a buffer view (zeros, perhaps with sparse values) take no room in the file:
// their size is capped so a count alone cannot ask for unbounded memory.
constexpr std::size_t kMaxZeroFilledBytes = std::size_t{1} << 30;

template <typename T>
void convert(const uint8_t* src, std::size_t count, std::size_t stride, int comps, bool normalized, float* dst) {
  const std::size_t n = static_cast<std::size_t>(comps);
  if constexpr (std::is_same_v<T, float>) {
    if (stride == n * 4) {
      std::memcpy(dst, src, count * n * 4);
      return;
    }
  }
  const double scale =
      normalized && std::is_integral_v<T> ? 1.0 / static_cast<double>(std::numeric_limits<T>::max()) : 1.0;
  for (std::size_t i = 0; i < count; ++i) {
    const uint8_t* p = src + i * stride;
    for (std::size_t c = 0; c < n; ++c) {
      T v;
      std::memcpy(&v, p + c * sizeof(T), sizeof(T));
      double x = static_cast<double>(v) * scale;
      if (std::is_signed_v<T> && std::is_integral_v<T> && normalized) x = std::max(x, -1.0);
      dst[i * n + c] = static_cast<float>(x);
    }
  }
}

int components_of(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

const char* type_name(int component_type) {
  switch (component_type) {
    case kByte: return "byte";
    case kUnsignedByte: return "unsigned byte";
    case kShort: return "short";
    case kUnsignedShort: return "unsigned short";
    case kUnsignedInt: return "unsigned int";
    case kFloat: return "float";
    default: return "int";
  }
}

// Elements [0, count) of `elem` bytes each, `stride` apart from `offset` in the view, must fit.
const uint8_t* checked_range(Document& d, int view, std::size_t offset, std::size_t count, std::size_t elem,
                             const std::string& where, std::size_t* stride_out) {
  const ViewBytes v = view_bytes(d, view, where);
  const std::size_t stride = v.stride ? v.stride : elem;
  if (stride < elem)
    d.fail(where + ": bufferViews[" + std::to_string(view) + "].byteStride " + std::to_string(stride) +
           " is smaller than an element (" + std::to_string(elem) + " bytes)");
  const std::size_t avail = v.bytes.size();
  const bool fits = offset <= avail && elem <= avail - offset && (count - 1) <= (avail - offset - elem) / stride;
  if (!fits)
    d.fail(where + ": " + std::to_string(count) + " elements at byte " + std::to_string(offset) +
           " run past the end of bufferViews[" + std::to_string(view) + "] (" + std::to_string(avail) + " bytes)");
  *stride_out = stride;
  return v.bytes.data() + offset;
}

// The accessor's elements packed tightly (count × element size bytes), sparse values substituted.
std::vector<uint8_t> packed_elements(Document& d, const AccessorInfo& a) {
  const json& acc = d.element("accessors", static_cast<std::size_t>(a.index));
  const std::size_t elem = component_size(a.component_type) * static_cast<std::size_t>(a.components);
  const int view = index_field(d, acc, a.where, "bufferView", "bufferViews");
  if (view < 0 && a.count * elem > kMaxZeroFilledBytes)
    d.fail(a.where + ": " + std::to_string(a.count) + " elements without a buffer view exceed the " +
           std::to_string(kMaxZeroFilledBytes >> 20) + " MiB limit");
  const uint8_t* src = nullptr;
  std::size_t stride = 0;
  if (view >= 0) {
    const auto offset = static_cast<std::size_t>(int_field(d, acc, a.where, "byteOffset", 0, 0, int64_t{1} << 40));
    src = checked_range(d, view, offset, a.count, elem, a.where, &stride);
  }
  std::vector<uint8_t> out(a.count * elem, 0);
  if (src) {
    if (stride == elem) std::memcpy(out.data(), src, out.size());
    else
      for (std::size_t i = 0; i < a.count; ++i) std::memcpy(out.data() + i * elem, src + i * stride, elem);
  }
  const json* sparse = field(d, acc, a.where, "sparse", Kind::Object);
  if (!sparse) return out;
  const std::string sw = a.where + ".sparse";
  const auto n =
      static_cast<std::size_t>(int_field(d, *sparse, sw, "count", 0, 1, static_cast<int64_t>(a.count), true));
  const json* idx = field(d, *sparse, sw, "indices", Kind::Object, true);
  const json* val = field(d, *sparse, sw, "values", Kind::Object, true);
  const std::string iw = sw + ".indices", vw = sw + ".values";
  const int itype = static_cast<int>(int_field(d, *idx, iw, "componentType", 0, 0, 1 << 16, true));
  if (itype != kUnsignedByte && itype != kUnsignedShort && itype != kUnsignedInt)
    d.fail(iw + ".componentType: " + std::to_string(itype) + " is not an unsigned integer type");
  std::size_t istride = 0, vstride = 0;
  const uint8_t* ip =
      checked_range(d, index_field(d, *idx, iw, "bufferView", "bufferViews", true),
                    static_cast<std::size_t>(int_field(d, *idx, iw, "byteOffset", 0, 0, int64_t{1} << 40)), n,
                    component_size(itype), iw, &istride);
  istride = component_size(itype);  // sparse index and value data are tightly packed
  const uint8_t* vp = checked_range(
      d, index_field(d, *val, vw, "bufferView", "bufferViews", true),
      static_cast<std::size_t>(int_field(d, *val, vw, "byteOffset", 0, 0, int64_t{1} << 40)), n, elem, vw, &vstride);
  for (std::size_t k = 0; k < n; ++k) {
    uint32_t i = 0;
    if (itype == kUnsignedByte) i = ip[k];
    else if (itype == kUnsignedShort) {
      uint16_t s;
      std::memcpy(&s, ip + 2 * k, 2);
      i = s;
    } else std::memcpy(&i, ip + 4 * k, 4);
    if (i >= a.count)
      d.fail(iw + ": sparse index " + std::to_string(i) + " at position " + std::to_string(k) + " is out of range (" +
             std::to_string(a.count) + " elements)");
    std::memcpy(out.data() + std::size_t{i} * elem, vp + k * elem, elem);
  }
  return out;
}

}  // namespace

std::size_t component_size(int type) {
  switch (type) {
    case kByte:
    case kUnsignedByte: return 1;
    case kShort:
    case kUnsignedShort: return 2;
    case kUnsignedInt:
    case kFloat: return 4;
    default: return 0;
  }
}

void convert_components(const uint8_t* src, std::size_t count, std::size_t stride, int type, int comps, bool normalized,
                        float* dst) {
  switch (type) {
    case kByte: return convert<int8_t>(src, count, stride, comps, normalized, dst);
    case kUnsignedByte: return convert<uint8_t>(src, count, stride, comps, normalized, dst);
    case kShort: return convert<int16_t>(src, count, stride, comps, normalized, dst);
    case kUnsignedShort: return convert<uint16_t>(src, count, stride, comps, normalized, dst);
    case kUnsignedInt: return convert<uint32_t>(src, count, stride, comps, normalized, dst);
    default: return convert<float>(src, count, stride, comps, normalized, dst);
  }
}

ViewBytes view_bytes(Document& d, int view, const std::string& where) {
  const std::string vw = "bufferViews[" + std::to_string(view) + "]";
  const json& bv = d.element("bufferViews", static_cast<std::size_t>(view));
  ViewBytes out;
  out.stride = static_cast<std::size_t>(int_field(d, bv, vw, "byteStride", 0, 4, 252));
  const auto& decoded = d.decoded_views[static_cast<std::size_t>(view)];
  if (!decoded) {
    const json* ext = field(d, bv, vw, "extensions", Kind::Object);
    const auto it = ext ? ext->find("EXT_meshopt_compression") : json::const_iterator{};
    if (ext && it != ext->end()) decode_meshopt_view(d, view, *it, vw);
  }
  if (decoded) {
    out.bytes = *decoded;
    return out;
  }
  const int buffer = index_field(d, bv, vw, "buffer", "buffers", true);
  const auto offset = static_cast<std::size_t>(int_field(d, bv, vw, "byteOffset", 0, 0, int64_t{1} << 40));
  const auto length = static_cast<std::size_t>(int_field(d, bv, vw, "byteLength", 0, 1, int64_t{1} << 40, true));
  const std::vector<uint8_t>& data = d.buffers[static_cast<std::size_t>(buffer)];
  if (data.empty())
    d.fail(where + ": " + vw + " reads buffers[" + std::to_string(buffer) +
           "], a meshopt fallback buffer that holds no data");
  if (offset > data.size() || length > data.size() - offset)
    d.fail(where + ": " + vw + " (" + std::to_string(length) + " bytes at " + std::to_string(offset) +
           ") runs past the end of buffers[" + std::to_string(buffer) + "] (" + std::to_string(data.size()) +
           " bytes)");
  out.bytes = std::span<const uint8_t>(data.data() + offset, length);
  return out;
}

AccessorInfo accessor_info(const Document& d, int accessor) {
  AccessorInfo a;
  a.index = accessor;
  a.where = "accessors[" + std::to_string(accessor) + "]";
  const json& acc = d.element("accessors", static_cast<std::size_t>(accessor));
  a.component_type = static_cast<int>(int_field(d, acc, a.where, "componentType", 0, 0, 1 << 16, true));
  if (component_size(a.component_type) == 0)
    d.fail(a.where + ".componentType: " + std::to_string(a.component_type) + " is not a glTF component type");
  a.count = static_cast<std::size_t>(int_field(d, acc, a.where, "count", 0, 1, 1u << 31, true));
  const std::string type = field(d, acc, a.where, "type", Kind::String, true)->get<std::string>();
  a.components = components_of(type);
  if (a.components == 0) d.fail(a.where + ".type: \"" + type + "\" is not a glTF accessor type");
  a.normalized = bool_field(d, acc, a.where, "normalized", false);
  return a;
}

void check_format(const Document& d, const AccessorInfo& a, const std::string& what, int components,
                  std::initializer_list<Format> formats) {
  if (a.components != components)
    d.fail(what + " (" + a.where + ") has " + std::to_string(a.components) + " components, expected " +
           std::to_string(components));
  for (const Format& f : formats)
    if (f.component_type == a.component_type && (f.normalized < 0 || (f.normalized != 0) == a.normalized)) return;
  d.fail(what + " (" + a.where + ") is stored as " + (a.normalized ? "normalised " : "") + type_name(a.component_type) +
         ", which glTF (with KHR_mesh_quantization) does not allow for it");
}

std::vector<float> read_floats(Document& d, const AccessorInfo& a, const std::string& what) {
  const std::vector<uint8_t> packed = packed_elements(d, a);
  std::vector<float> out(a.count * static_cast<std::size_t>(a.components));
  const std::size_t elem = component_size(a.component_type) * static_cast<std::size_t>(a.components);
  convert_components(packed.data(), a.count, elem, a.component_type, a.components, a.normalized, out.data());
  if (a.component_type == kFloat)
    for (std::size_t i = 0; i < out.size(); ++i)
      if (!std::isfinite(out[i]))
        d.fail(what + " (" + a.where + "): element " + std::to_string(i / static_cast<std::size_t>(a.components)) +
               " is NaN or infinite");
  return out;
}

std::vector<uint32_t> read_uints(Document& d, const AccessorInfo& a, const std::string& what) {
  if (a.components != 1 ||
      (a.component_type != kUnsignedByte && a.component_type != kUnsignedShort && a.component_type != kUnsignedInt))
    d.fail(what + " (" + a.where + ") is not a scalar of unsigned integers");
  const std::vector<uint8_t> packed = packed_elements(d, a);
  std::vector<uint32_t> out(a.count);
  if (a.component_type == kUnsignedInt) std::memcpy(out.data(), packed.data(), packed.size());
  else if (a.component_type == kUnsignedShort)
    for (std::size_t i = 0; i < a.count; ++i) {
      uint16_t s;
      std::memcpy(&s, packed.data() + 2 * i, 2);
      out[i] = s;
    }
  else
    for (std::size_t i = 0; i < a.count; ++i) out[i] = packed[i];
  return out;
}

}  // namespace vkbtf::gltf
