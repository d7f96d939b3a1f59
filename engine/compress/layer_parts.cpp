// The shared multi-part OpenEXR pieces (layer_parts.hpp): attributes, direction lists, and the
// layer parts' headers, validation and writing.
#include "compress/layer_parts.hpp"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <Imath/half.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <set>
#include <sstream>
#include <system_error>

#include "core/error.hpp"
#include "io/exr_io.hpp"
#include "io/image_common.hpp"

namespace fs = std::filesystem;

namespace vkbtf {
namespace {

constexpr int kMaxDirections = 100000;

template <class A>
const A& attribute(const fs::path& path, const Imf::Header& h, const char* name, const char* type_name) {
  const A* a = h.findTypedAttribute<A>(name);
  if (!a) throw file_error(path, std::string("missing or mistyped attribute ") + name + " (" + type_name + ")");
  return *a;
}

// The length of the RFC 3629 UTF-8 sequence at s[i] (no overlong forms, no surrogates, nothing
// past U+10FFFF), 0 where none starts.
std::size_t utf8_sequence_at(const std::string& s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;              // continuation bytes
  std::uint32_t cp = b, min = 0;  // code point, smallest one allowed for that length
  if (b >= 0x80) {
    if ((b & 0xE0) == 0xC0) {
      n = 1, cp = b & 0x1Fu, min = 0x80;
    } else if ((b & 0xF0) == 0xE0) {
      n = 2, cp = b & 0x0Fu, min = 0x800;
    } else if ((b & 0xF8) == 0xF0) {
      n = 3, cp = b & 0x07u, min = 0x10000;
    } else {
      return 0;
    }
  }
  if (n > s.size() - i - 1) return 0;
  for (std::size_t k = 1; k <= n; ++k) {
    const auto c = static_cast<unsigned char>(s[i + k]);
    if ((c & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (c & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n + 1;
}

bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence_at(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

}  // namespace

std::string layer_name(int k) {
  if (k == 0) return "mean";
  char b[16];
  std::snprintf(b, sizeof b, "e%02d", k);
  return b;
}

std::string directions_text(const DirectionSet& set) {
  std::string s;
  char b[64];
  for (const Direction& d : set) {
    std::snprintf(b, sizeof b, "%s%.17g %.17g", s.empty() ? "" : " ", d.theta_deg, d.phi_deg);
    s += b;
  }
  return s;
}

DirectionSet parse_directions(const fs::path& path, const std::string& text, int count, const std::string& name,
                              const char* what) {
  std::istringstream in(text);
  std::vector<Direction> dirs;
  double theta = 0, phi = 0;
  while (in >> theta >> phi) {
    if (!std::isfinite(theta) || !std::isfinite(phi) || theta < 0 || theta > 90 || phi < -360 || phi > 360)
      throw file_error(path, std::string(what) + " direction " + std::to_string(dirs.size()) + " is out of range");
    dirs.push_back({theta, phi});
  }
  if (!in.eof() || static_cast<int>(dirs.size()) != count)
    throw file_error(path, std::string(what) + " list does not hold " + std::to_string(count) + " directions");
  return DirectionSet(name, std::move(dirs));
}

std::string valid_utf8_text(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_at(text, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD for the byte that starts no sequence
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

int int_attribute(const fs::path& path, const Imf::Header& h, const char* name) {
  return attribute<Imf::IntAttribute>(path, h, name, "int").value();
}
double double_attribute(const fs::path& path, const Imf::Header& h, const char* name) {
  return attribute<Imf::DoubleAttribute>(path, h, name, "double").value();
}
std::string string_attribute(const fs::path& path, const Imf::Header& h, const char* name) {
  const std::string& value = attribute<Imf::StringAttribute>(path, h, name, "string").value();
  // The texts go into JSON summaries and reports, which hold UTF-8 only.
  if (!valid_utf8(value)) throw file_error(path, std::string("attribute ") + name + " is not UTF-8 text");
  return value;
}

void insert_layer_attributes(Imf::Header& header, const DirectionSet& views, const DirectionSet& lights, int components,
                             Storage storage) {
  header.insert(kAttrViewCount, Imf::IntAttribute(static_cast<int>(views.size())));
  header.insert(kAttrLightCount, Imf::IntAttribute(static_cast<int>(lights.size())));
  header.insert(kAttrViews, Imf::StringAttribute(directions_text(views)));
  header.insert(kAttrLights, Imf::StringAttribute(directions_text(lights)));
  header.insert(kAttrViewSet, Imf::StringAttribute(views.name()));
  header.insert(kAttrLightSet, Imf::StringAttribute(lights.name()));
  header.insert(kAttrComponents, Imf::IntAttribute(components));
  header.insert(kAttrStorage, Imf::StringAttribute(to_string(storage)));
}

LayerAttributes read_layer_attributes(const fs::path& path, const Imf::Header& h) {
  LayerAttributes a;
  const int views = int_attribute(path, h, kAttrViewCount);
  const int lights = int_attribute(path, h, kAttrLightCount);
  if (views < 1 || views > kMaxDirections || lights < 2 || lights > kMaxDirections)
    throw file_error(path, "view or light count out of range (" + std::to_string(views) + " views, " +
                               std::to_string(lights) + " lights)");
  a.views = parse_directions(path, string_attribute(path, h, kAttrViews), views,
                             string_attribute(path, h, kAttrViewSet), "view");
  a.lights = parse_directions(path, string_attribute(path, h, kAttrLights), lights,
                              string_attribute(path, h, kAttrLightSet), "light");
  a.components = int_attribute(path, h, kAttrComponents);
  if (a.components < 1 || a.components > lights - 1)
    throw file_error(path, "component count " + std::to_string(a.components) +
                               " is not in 1..L-1 (L = " + std::to_string(lights) + ")");
  const std::string storage = string_attribute(path, h, kAttrStorage);
  if (storage != "half" && storage != "float")
    throw file_error(path, "storage '" + storage + "' is neither half nor float");
  a.storage = storage_from_string(storage);
  return a;
}

std::unique_ptr<Imf::MultiPartInputFile> open_multipart_input(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw file_error(path, "does not exist or is not a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw file_error(path, "cannot read its size");
  check_exr_attribute_sizes(path, size);  // before the library allocates what the header declares
  try {
    // The library's header check refuses data windows past vkbtf's limits before it allocates the
    // parts' line-offset tables for them.
    Imf::Header::setMaxImageSize(static_cast<int>(kMaxImageSide), static_cast<int>(kMaxImageSide));
    Imf::Header::setMaxTileSize(static_cast<int>(kMaxImageSide), static_cast<int>(kMaxImageSide));
    return std::make_unique<Imf::MultiPartInputFile>(path.c_str());
  } catch (const std::exception& e) {
    throw file_error(path, std::string("not a readable OpenEXR file: ") + e.what());
  }
}

std::unique_ptr<Imf::MultiPartOutputFile> open_multipart_output(const fs::path& target, const fs::path& temp,
                                                                const std::vector<Imf::Header>& headers) {
  try {
    return std::make_unique<Imf::MultiPartOutputFile>(temp.c_str(), headers.data(), static_cast<int>(headers.size()));
  } catch (const std::exception& e) {
    throw file_error(target, std::string("cannot open for writing: ") + e.what());
  }
}

Imf::Header scanline_part_header(int width, int height, const std::string& name) {
  Imf::Header header(width, height);
  header.setName(name);
  header.setType(Imf::SCANLINEIMAGE);
  header.compression() = Imf::NO_COMPRESSION;
  header.lineOrder() = Imf::INCREASING_Y;
  return header;
}

Imf::Header layer_part_header(int width, int height, const std::string& name, std::size_t view, int components,
                              Storage storage) {
  Imf::Header header = scanline_part_header(width, height, name);
  const Imf::PixelType type = storage == Storage::Half ? Imf::HALF : Imf::FLOAT;
  for (int k = 0; k <= components; ++k)
    for (const char* suffix : kChannelSuffix) header.channels().insert(layer_name(k) + suffix, Imf::Channel(type));
  header.insert(kAttrView, Imf::IntAttribute(static_cast<int>(view)));
  return header;
}

void check_layer_part(Imf::MultiPartInputFile& file, int part, const fs::path& path, const std::string& name, int width,
                      int height, const std::string& window, int components, Storage storage) {
  const Imf::Header& h = file.header(part);
  const Imf::PixelType type = storage == Storage::Half ? Imf::HALF : Imf::FLOAT;
  if (!h.hasName() || h.name() != name)
    throw file_error(path, "part " + std::to_string(part) + " is not named " + name);
  if (!h.hasType() || h.type() != Imf::SCANLINEIMAGE) throw file_error(path, name + ": not a scan-line part");
  const Imath::Box2i dw = h.dataWindow();
  if (dw.min.x != 0 || dw.min.y != 0 || dw.max.x != width - 1 || dw.max.y != height - 1)
    throw file_error(path, name + ": data window is not " + window);
  std::set<std::string> expected;
  for (int k = 0; k <= components; ++k)
    for (const char* s : kChannelSuffix) expected.insert(layer_name(k) + s);
  std::set<std::string> found;
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
    if (it.channel().type != type || it.channel().xSampling != 1 || it.channel().ySampling != 1)
      throw file_error(path, name + ": channel " + it.name() + " is not " + to_string(storage) + " at full resolution");
    found.insert(it.name());
  }
  if (found != expected)
    throw file_error(path,
                     name + ": channels are not mean.R/G/B and e01..e" + layer_name(components).substr(1) + ".R/G/B");
  if (!file.partComplete(part)) throw file_error(path, name + ": part is incomplete (truncated file?)");
  // Reading the last scan line catches truncation: chunks are written in order, so a cut file
  // loses the end of the part it cuts into and every part after it.
  try {
    Imf::InputPart in(file, part);
    std::vector<float> line(static_cast<std::size_t>(width));
    Imf::FrameBuffer fb;
    // y stride 0: every row lands in the one line buffer.
    fb.insert(expected.begin()->c_str(),
              Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(line.data()), sizeof(float), 0));
    in.setFrameBuffer(fb);
    in.readPixels(height - 1);
  } catch (const std::exception& e) {
    throw file_error(path, name + ": cannot read (truncated or corrupt file?): " + e.what());
  }
}

// Float to half, fast for values already rounded to half (the layers are): the bits are moved, not
// rounded, for normal values whose low 13 mantissa bits are 0 (the exponent rebiased by
// 127 − 15) and for half subnormals (m · 2⁻²⁴, m < 1024, exact as an integer times 2²⁴); any other
// value (not representable, Inf or NaN) goes through Imath's rounding conversion, so the result
// equals Imath::half(v) for every v.
void floats_to_half(std::span<const float> from, Imath::half* to) {
  for (std::size_t i = 0; i < from.size(); ++i) {
    const float v = from[i];
    std::uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    const std::uint32_t a = b & 0x7fffffffu;
    const auto sign = static_cast<std::uint16_t>((b >> 16) & 0x8000u);
    if (a >= 0x38800000u && a < 0x47800000u && (a & 0x1fffu) == 0) {
      to[i].setBits(static_cast<std::uint16_t>(sign | ((a - 0x38000000u) >> 13)));
    } else if (a < 0x38800000u) {
      const float m = std::fabs(v) * 16777216.0f;  // 2^24: exact
      const auto mi = static_cast<std::uint16_t>(m);
      if (static_cast<float>(mi) == m) to[i].setBits(static_cast<std::uint16_t>(sign | mi));
      else to[i] = Imath::half(v);
    } else {
      to[i] = Imath::half(v);
    }
  }
}

void write_layer_part(Imf::MultiPartOutputFile& file, int part, int width, int height, int components, Storage storage,
                      const std::vector<float>& mean, const std::vector<float>& eigen) {
  const std::size_t p = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
  VKBTF_CHECK(
      mean.size() == p && eigen.size() == p * static_cast<std::size_t>(components),
      "layer part " << part << ": layers do not hold " << components + 1 << " images of " << width << "x" << height);
  const bool half = storage == Storage::Half;
  // OpenEXR converts on read but not on write: half channels get half slices. The values are
  // already rounded to half, so this conversion is exact.
  std::vector<Imath::half> halves;
  if (half) {
    halves.resize((static_cast<std::size_t>(components) + 1) * p);
    floats_to_half(mean, halves.data());
    floats_to_half(eigen, halves.data() + p);
  }
  Imf::OutputPart out(file, part);
  Imf::FrameBuffer fb;
  const std::size_t scalar = half ? sizeof(Imath::half) : sizeof(float);
  const std::size_t xs = 3 * scalar, ys = xs * static_cast<std::size_t>(width);
  for (int k = 0; k <= components; ++k) {
    const std::size_t offset = static_cast<std::size_t>(k) * p;  // mean, then the eigen-textures
    char* base = half ? reinterpret_cast<char*>(halves.data() + offset)
                      : reinterpret_cast<char*>(const_cast<float*>(k == 0 ? mean.data() : eigen.data() + offset - p));
    for (int c = 0; c < 3; ++c)
      fb.insert(layer_name(k) + kChannelSuffix[c],
                Imf::Slice(half ? Imf::HALF : Imf::FLOAT, base + static_cast<std::size_t>(c) * scalar, xs, ys));
  }
  out.setFrameBuffer(fb);
  out.writePixels(height);
}

}  // namespace vkbtf
