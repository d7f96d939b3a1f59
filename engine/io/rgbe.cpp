// Radiance RGBE reader and writer. Orientation follows Radiance: the first axis of the resolution
// line is the slow one, `-Y` runs top to bottom, `+X` left to right (docs/formats-notes.md).
#include "io/rgbe.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/image_common.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

namespace {

struct Axis {
  char name = 0;  // 'X' or 'Y'
  bool plus = false;
  long count = 0;
};

class ByteCursor {
 public:
  ByteCursor(const fs::path& path, const std::vector<std::uint8_t>& b) : path_(path), b_(b) {}
  [[nodiscard]] bool at_end() const { return pos_ >= b_.size(); }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  std::uint8_t next(const char* what) {
    if (pos_ >= b_.size()) throw file_error(path_, std::string("truncated (ends inside ") + what + ")");
    return b_[pos_++];
  }
  std::string line(const char* what) {
    std::string s;
    for (;;) {
      if (pos_ >= b_.size()) throw file_error(path_, std::string("truncated (ends inside ") + what + ")");
      const char c = static_cast<char>(b_[pos_++]);
      if (c == '\n') return s;
      if (s.size() > 4096) throw file_error(path_, std::string("line too long in ") + what);
      s.push_back(c);
    }
  }

 private:
  const fs::path& path_;
  const std::vector<std::uint8_t>& b_;
  std::size_t pos_ = 0;
};

bool parse_axis(std::istringstream& in, Axis& a) {
  std::string sign_axis;
  if (!(in >> sign_axis >> a.count)) return false;
  if (sign_axis.size() != 2 || (sign_axis[0] != '+' && sign_axis[0] != '-')) return false;
  if (sign_axis[1] != 'X' && sign_axis[1] != 'Y') return false;
  a.plus = sign_axis[0] == '+';
  a.name = sign_axis[1];
  return true;
}

// One scanline of `n` RGBE pixels into out (4 bytes per pixel).
void read_scanline(ByteCursor& cur, const fs::path& path, long n, std::vector<std::uint8_t>& out) {
  out.assign(static_cast<std::size_t>(n) * 4, 0);
  const char* what = "scanline data";
  std::array<std::uint8_t, 4> first{};
  for (auto& v : first) v = cur.next(what);
  const bool rle = n >= 8 && n <= 0x7fff && first[0] == 2 && first[1] == 2 && (first[2] & 0x80) == 0 &&
                   ((first[2] << 8) | first[3]) == n;
  if (!rle) {
    std::copy(first.begin(), first.end(), out.begin());
    for (std::size_t i = 4; i < out.size(); ++i) out[i] = cur.next(what);
    return;
  }
  for (int ch = 0; ch < 4; ++ch) {
    long x = 0;
    while (x < n) {
      const std::uint8_t c = cur.next(what);
      if (c > 128) {
        const long run = c - 128;
        if (x + run > n) throw file_error(path, "corrupt run-length scanline (run overflows the line)");
        const std::uint8_t v = cur.next(what);
        for (long i = 0; i < run; ++i) out[static_cast<std::size_t>(x++) * 4 + ch] = v;
      } else {
        if (c == 0) throw file_error(path, "corrupt run-length scanline (zero-length literal run)");
        if (x + c > n) throw file_error(path, "corrupt run-length scanline (literal run overflows the line)");
        for (int i = 0; i < c; ++i) out[static_cast<std::size_t>(x++) * 4 + ch] = cur.next(what);
      }
    }
  }
}

}  // namespace

Image decode_rgbe(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  ByteCursor cur(path, bytes);
  const std::string magic = cur.line("the header");
  if (magic.rfind("#?", 0) != 0) throw file_error(path, "not a Radiance HDR file (no #? header)");
  bool xyz = false;
  double exposure = 1.0;
  for (;;) {
    const std::string l = cur.line("the header");
    if (l.empty()) break;
    if (l.rfind("FORMAT=", 0) == 0) {
      const std::string f = l.substr(7);
      if (f == "32-bit_rle_xyze") xyz = true;
      else if (f != "32-bit_rle_rgbe") throw file_error(path, "unsupported Radiance format '" + f + "'");
    } else if (l.rfind("EXPOSURE=", 0) == 0) {
      const double e = std::strtod(l.c_str() + 9, nullptr);
      if (!(e > 0) || !std::isfinite(e)) throw file_error(path, "invalid EXPOSURE '" + l.substr(9) + "'");
      exposure *= e;
    }
  }
  const std::string res = cur.line("the resolution line");
  std::istringstream in(res);
  Axis slow, fast;
  std::string rest;
  if (!parse_axis(in, slow) || !parse_axis(in, fast) || (in >> rest) || slow.name == fast.name)
    throw file_error(path, "bad resolution line '" + res + "'");
  const long w = slow.name == 'X' ? slow.count : fast.count;
  const long h = slow.name == 'Y' ? slow.count : fast.count;
  check_image_dimensions(path, w, h);
  // The smallest possible scanline: 4 bytes of run-length marker plus a 2-byte run per 127 pixels
  // and channel (RLE widths), or 4 bytes per pixel (flat).
  const long n = fast.count;
  const long long min_line = (n >= 8 && n <= 0x7fff) ? 4 + 8LL * ((n + 126) / 127) : 4LL * n;
  if (static_cast<long double>(min_line) * slow.count > static_cast<long double>(bytes.size() - cur.pos()))
    throw file_error(path, "truncated (" + std::to_string(bytes.size() - cur.pos()) + " bytes of pixels cannot hold " +
                               std::to_string(w) + "x" + std::to_string(h) + " texels)");

  Image img(static_cast<int>(w), static_cast<int>(h));
  std::vector<std::uint8_t> line;
  for (long s = 0; s < slow.count; ++s) {
    read_scanline(cur, path, fast.count, line);
    for (long f = 0; f < fast.count; ++f) {
      const long xi = slow.name == 'X' ? s : f;
      const long yi = slow.name == 'Y' ? s : f;
      const Axis& ax = slow.name == 'X' ? slow : fast;
      const Axis& ay = slow.name == 'Y' ? slow : fast;
      const long x = ax.plus ? xi : w - 1 - xi;
      const long y = ay.plus ? h - 1 - yi : yi;  // Radiance +Y points up: `+Y` scans bottom to top
      const std::uint8_t* p = &line[static_cast<std::size_t>(f) * 4];
      float* o = img.at(static_cast<int>(x), static_cast<int>(y));
      if (p[3] == 0) {
        o[0] = o[1] = o[2] = 0.0f;
        continue;
      }
      const double scale = std::ldexp(1.0, p[3] - (128 + 8)) / exposure;
      double c[3] = {(p[0] + 0.5) * scale, (p[1] + 0.5) * scale, (p[2] + 0.5) * scale};
      if (xyz) xyz_d65_to_linear_srgb(c);
      for (int k = 0; k < 3; ++k) {
        o[k] = static_cast<float>(c[k]);
        if (!std::isfinite(o[k]))
          throw file_error(path, "contains NaN/Inf at (" + std::to_string(x) + "," + std::to_string(y) + ")");
      }
    }
  }
  return img;
}

Image read_rgbe(const fs::path& path) { return decode_rgbe(path, read_whole_file(path)); }

std::vector<std::uint8_t> encode_rgbe(const Image& image) {
  std::string head = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(image.height) + " +X " +
                     std::to_string(image.width) + "\n";
  std::vector<std::uint8_t> out(head.begin(), head.end());
  const int w = image.width;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * 4);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < w; ++x) {
      const float* c = image.at(x, y);
      float v[3];
      for (int k = 0; k < 3; ++k) v[k] = c[k] > 0.0f ? c[k] : 0.0f;  // NaN -> 0
      const float m = std::max({v[0], v[1], v[2]});
      std::uint8_t* p = &px[static_cast<std::size_t>(x) * 4];
      if (m < 1e-32f) {
        p[0] = p[1] = p[2] = p[3] = 0;
        continue;
      }
      int e = 0;
      const double mant = std::frexp(static_cast<double>(m), &e);
      const double scale = mant * 256.0 / m;
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::min(255.0, std::floor(v[k] * scale)));
      p[3] = static_cast<std::uint8_t>(std::clamp(e + 128, 0, 255));
    }
    if (w < 8 || w > 0x7fff) {
      out.insert(out.end(), px.begin(), px.end());
      continue;
    }
    out.insert(out.end(), {2, 2, static_cast<std::uint8_t>(w >> 8), static_cast<std::uint8_t>(w & 0xff)});
    for (int ch = 0; ch < 4; ++ch) {
      int x = 0;
      while (x < w) {
        // A run of at least 3 equal bytes is stored as a run; otherwise a literal stretch up to the next run.
        int run = 1;
        while (x + run < w && run < 127 && px[(x + run) * 4 + ch] == px[x * 4 + ch]) ++run;
        if (run >= 3) {
          out.push_back(static_cast<std::uint8_t>(128 + run));
          out.push_back(px[x * 4 + ch]);
          x += run;
          continue;
        }
        int lit = 0;
        while (x + lit < w && lit < 128) {
          if (x + lit + 2 < w && px[(x + lit) * 4 + ch] == px[(x + lit + 1) * 4 + ch] &&
              px[(x + lit) * 4 + ch] == px[(x + lit + 2) * 4 + ch])
            break;
          ++lit;
        }
        out.push_back(static_cast<std::uint8_t>(lit));
        for (int i = 0; i < lit; ++i) out.push_back(px[(x + i) * 4 + ch]);
        x += lit;
      }
    }
  }
  return out;
}

void write_rgbe(const fs::path& path, const Image& image) {
  const auto bytes = encode_rgbe(image);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw file_error(path, "cannot write the file");
}

}  // namespace vkbtf
