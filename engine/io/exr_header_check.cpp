// The walk over OpenEXR headers that runs before the library opens a file (exr_io.hpp).
//
// OpenEXR 3.1 allocates what a header declares before it reads the bytes: an attribute of an
// unknown type (or a string) gets its declared size, a string vector each entry's length, a
// preview image 4·w·h. And it reads a value of a known type by the type's own layout (a fixed
// number of bytes, a channel list up to its empty name), not by the declared size, so a size
// that disagrees with the value moves the library to another position than a plain size-based
// walk and lets it read sizes out of the middle of a value. This walk reads like the library and
// refuses, before any allocation: a missing signature or another version than 2, a size past the
// end of the file, and a known-type value whose length differs from its declared size (which no
// writer produces). Layout per attribute: name NUL, type NUL, i32 size, value; a header ends with
// an empty name; a multi-part file's headers end with an empty header.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>

#include "core/error.hpp"
#include "io/exr_io.hpp"

namespace fs = std::filesystem;

namespace vkbtf {
namespace {

// Bytes of the known fixed-layout attribute types as OpenEXR 3.1 reads them.
const std::map<std::string, std::uint64_t>& fixed_sizes() {
  static const std::map<std::string, std::uint64_t> sizes = {{"box2i", 16},
                                                             {"box2f", 16},
                                                             {"chromaticities", 32},
                                                             {"compression", 1},
                                                             {"deepImageState", 1},
                                                             {"double", 8},
                                                             {"envmap", 1},
                                                             {"float", 4},
                                                             {"int", 4},
                                                             {"keycode", 28},
                                                             {"lineOrder", 1},
                                                             {"m33d", 72},
                                                             {"m33f", 36},
                                                             {"m44d", 128},
                                                             {"m44f", 64},
                                                             {"rational", 8},
                                                             {"tiledesc", 9},
                                                             {"timecode", 8},
                                                             {"v2d", 16},
                                                             {"v2f", 8},
                                                             {"v2i", 8},
                                                             {"v3d", 24},
                                                             {"v3f", 12},
                                                             {"v3i", 12}};
  return sizes;
}

class HeaderWalk {
 public:
  HeaderWalk(const fs::path& path, std::uintmax_t file_size)
      : path_(path), size_(file_size), f_(path, std::ios::binary) {}

  void run() {
    char head[8];
    if (size_ < 8) throw file_error(path_, "not an OpenEXR file (shorter than its 8-byte signature and version)");
    read(head, 8);
    std::uint32_t magic = 0, flags = 0;
    std::memcpy(&magic, head, 4);
    std::memcpy(&flags, head + 4, 4);
    if (magic != 20000630u) throw file_error(path_, "not an OpenEXR file (no OpenEXR signature)");
    if ((flags & 0xffu) != 2u)
      throw file_error(path_, "unsupported OpenEXR version " + std::to_string(flags & 0xffu) + " (2 expected)");
    const bool multipart = (flags & 0x1000u) != 0;
    bool header_has_attributes = false;
    for (;;) {
      const std::string name = text();
      if (name.empty()) {
        if (!multipart || !header_has_attributes) return;
        header_has_attributes = false;
        continue;
      }
      header_has_attributes = true;
      const std::string type = text();
      const std::uint32_t size = u32();
      if (size > remaining())
        fail("attribute '" + name + "' declares " + std::to_string(size) + " bytes, past the end of the file");
      const std::uint64_t value_start = offset_;
      value(type, size, name);
      const std::uint64_t length = offset_ - value_start;
      if (length != size)
        fail("attribute '" + name + "' declares " + std::to_string(size) + " bytes, but its " + type + " value takes " +
             std::to_string(length));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw file_error(path_, "corrupt OpenEXR header (" + problem + ")");
  }
  [[nodiscard]] std::uint64_t remaining() const { return size_ - std::min<std::uint64_t>(offset_, size_); }

  void read(void* out, std::uint64_t n) {
    if (n > remaining() || !f_.read(static_cast<char*>(out), static_cast<std::streamsize>(n)))
      throw file_error(path_, "truncated OpenEXR header");
    offset_ += n;
  }
  void skip(std::uint64_t n, const std::string& name) {
    if (n > remaining()) fail("attribute '" + name + "' runs past the end of the file");
    f_.seekg(static_cast<std::streamoff>(n), std::ios::cur);
    offset_ += n;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    read(&v, 4);
    return v;
  }
  // A NUL-terminated name of at most 255 characters.
  std::string text() {
    std::string s;
    for (;;) {
      char c = 0;
      read(&c, 1);
      if (c == 0) return s;
      if (s.size() == 255) fail("a name is longer than 255 characters");
      s.push_back(c);
    }
  }

  // Moves past one value the way the library reads it (by the type's layout where it has one).
  void value(const std::string& type, std::uint32_t size, const std::string& name) {
    if (const auto it = fixed_sizes().find(type); it != fixed_sizes().end()) {
      skip(it->second, name);
    } else if (type == "chlist") {  // entries of name NUL + 16 bytes, up to an empty name
      while (!text().empty()) skip(16, name);
    } else if (type == "preview") {  // u32 width, u32 height, 4 bytes per pixel
      const std::uint64_t w = u32(), h = u32();
      skip(4 * w * h, name);
    } else if (type == "stringvector") {  // i32 length + characters, while within the declared size
      const std::uint64_t end = offset_ + size;
      while (offset_ < end) skip(u32(), name);
    } else {  // string, floatvector, idmanifest and unknown types: exactly the declared size
      skip(size, name);
    }
  }

  fs::path path_;
  std::uint64_t size_ = 0, offset_ = 0;
  std::ifstream f_;
};

}  // namespace

void check_exr_attribute_sizes(const fs::path& path, std::uintmax_t file_size) {
  HeaderWalk walk(path, file_size);
  walk.run();
}

}  // namespace vkbtf
