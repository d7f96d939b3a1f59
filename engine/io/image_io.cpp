// Format sniffing and dispatch for image files; JPEG decoding through stb_image.
#include "io/image_io.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <string>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

#include "core/error.hpp"
#include "io/exr_io.hpp"
#include "io/image_common.hpp"
#include "io/png_io.hpp"
#include "io/rgbe.hpp"
#include "io/srgb.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

namespace {

bool starts_with(const std::vector<std::uint8_t>& b, const char* magic, std::size_t n) {
  return b.size() >= n && std::memcmp(b.data(), magic, n) == 0;
}

// stb_image (Debian 12's version) writes past its Huffman tables when a DHT table declares more
// than 256 codes. Walk the marker segments the way a decoder meets them (between segments and in
// entropy-coded data, FF 00, FF FF fill and RSTn are not markers) up to EOI and refuse such tables.
void check_jpeg_huffman_tables(const fs::path& path, const std::vector<std::uint8_t>& b) {
  std::size_t i = 2;  // after SOI
  while (i + 1 < b.size()) {
    if (b[i] != 0xff) {
      ++i;
      continue;
    }
    const std::uint8_t m = b[i + 1];
    if (m == 0xff || m == 0x00 || m == 0x01 || m == 0xd8 || (m >= 0xd0 && m <= 0xd7)) {
      i += m == 0xff ? 1 : 2;
      continue;
    }
    if (m == 0xd9) return;  // EOI: decoding stops here
    if (i + 3 >= b.size()) return;
    const std::size_t length = static_cast<std::size_t>(b[i + 2]) << 8 | b[i + 3];
    const std::size_t end = std::min(b.size(), i + 2 + length);
    if (m == 0xc4) {
      // Tables are read while the declared length lasts, even past it (as the decoder does).
      long left = static_cast<long>(length) - 2;
      for (std::size_t t = i + 4; left > 0 && t + 1 < b.size();) {
        std::size_t codes = 0;
        for (std::size_t k = 1; k <= 16 && t + k < b.size(); ++k) codes += b[t + k];
        if (codes > 256)
          throw file_error(path, "corrupt JPEG (a Huffman table declares " + std::to_string(codes) + " codes)");
        t += 17 + codes;
        left -= static_cast<long>(17 + codes);
      }
    }
    i = std::max(end, i + 2);
  }
}

Image decode_jpeg(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() > 0x7fffffff) throw file_error(path, "JPEG file is too large");
  check_jpeg_huffman_tables(path, bytes);
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int len = static_cast<int>(bytes.size());
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &n))
    throw file_error(path, std::string("corrupt JPEG (") + stbi_failure_reason() + ")");
  check_image_dimensions(path, w, h);
  // Baseline and progressive JPEG spend at least one bit per 8x8 block and component: < 1536:1.
  check_plausible_size(path, "a JPEG", w, h, bytes.size(), 4096);
  stbi_uc* px = stbi_load_from_memory(data, len, &w, &h, &n, 3);
  if (!px) throw file_error(path, std::string("corrupt JPEG (") + stbi_failure_reason() + ")");
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = srgb8_to_linear(px[i]);
  stbi_image_free(px);
  return img;
}

}  // namespace

Image read_image_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw file_error(path, "no such file");
  {
    std::ifstream f(path, std::ios::binary);
    char magic[4] = {0, 0, 0, 0};
    f.read(magic, 4);
    if (f && std::memcmp(magic, "\x76\x2f\x31\x01", 4) == 0) return read_exr_file(path);
  }
  const auto bytes = read_whole_file(path);
  if (starts_with(bytes, "\x89PNG\r\n\x1a\n", 8)) return decode_png(path, bytes);
  if (starts_with(bytes, "\xff\xd8\xff", 3)) return decode_jpeg(path, bytes);
  if (starts_with(bytes, "#?", 2)) return decode_rgbe(path, bytes);
  if (bytes.empty()) throw file_error(path, "is empty");
  throw file_error(path, "unknown image format (expected PNG, JPEG, OpenEXR or Radiance HDR)");
}

void write_png(const fs::path& path, const Image& image, int bits, int zlib_level) {
  write_png_file(path, image, bits, zlib_level);
}

void write_exr(const fs::path& path, const Image& image, bool half) { write_exr_file(path, image, half); }

}  // namespace vkbtf
