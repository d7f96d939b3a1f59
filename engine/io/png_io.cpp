// libpng reading and writing. libpng reports errors by longjmp: each libpng call sequence runs in
// a function holding only plain C data, and the error text is turned into a vkbtf::Error outside it.
#include "io/png_io.hpp"

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>

#include <png.h>

#include "core/error.hpp"
#include "io/image_common.hpp"
#include "io/srgb.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

namespace {

struct PngState {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char error[256] = {0};
};

extern "C" void on_png_error(png_structp png, png_const_charp msg) {
  auto* s = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(s->error, sizeof s->error, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}
extern "C" void on_png_warning(png_structp, png_const_charp) {}

extern "C" void on_png_read(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<PngState*>(png_get_io_ptr(png));
  if (n > s->size - s->pos) png_error(png, "file is truncated");
  std::memcpy(out, s->data + s->pos, n);
  s->pos += n;
}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0;
  bool linear = false;
  std::size_t rowbytes = 0;
};

bool read_png_header(png_structp png, png_infop info, PngState* s, PngHeader* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, s, on_png_read);
  png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
  png_read_info(png, info);
  int color_type = 0, interlace = 0;
  png_get_IHDR(png, info, &h->width, &h->height, &h->bit_depth, &color_type, &interlace, nullptr, nullptr);
  if (h->width > static_cast<png_uint_32>(kMaxImageSide) || h->height > static_cast<png_uint_32>(kMaxImageSide) ||
      static_cast<long long>(h->width) * h->height > kMaxImageTexels) {
    h->rowbytes = 0;
    return true;  // the caller reports the absurd size before anything is allocated
  }
  png_set_expand(png);
  if (h->bit_depth == 16) png_set_swap(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  if (interlace != PNG_INTERLACE_NONE) png_set_interlace_handling(png);
  png_fixed_point gamma = 0;
  const bool has_srgb = png_get_valid(png, info, PNG_INFO_sRGB) != 0 || png_get_valid(png, info, PNG_INFO_iCCP) != 0;
  if (!has_srgb && png_get_gAMA_fixed(png, info, &gamma) != 0) h->linear = gamma >= 99000 && gamma <= 101000;
  png_read_update_info(png, info);
  h->bit_depth = png_get_bit_depth(png, info);
  h->rowbytes = png_get_rowbytes(png, info);
  return true;
}

bool read_png_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

struct PngWriteJob {
  FILE* file = nullptr;
  png_uint_32 width = 0, height = 0;
  int bits = 8;
  int zlib_level = 1;
  png_bytepp rows = nullptr;
  bool alpha = false;
};

bool write_png_rows(png_structp png, png_infop info, const PngWriteJob* job) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, job->file);
  png_set_compression_level(png, job->zlib_level);
  // Fast levels skip the adaptive filter search (it costs more than the compression at level 1).
  const int filters = job->zlib_level <= 1 ? PNG_FILTER_NONE : job->zlib_level <= 3 ? PNG_FILTER_SUB : PNG_ALL_FILTERS;
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filters);
  png_set_IHDR(png, info, job->width, job->height, job->bits, job->alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  if (job->bits == 16) png_set_swap(png);
  png_write_image(png, job->rows);
  png_write_end(png, info);
  return true;
}

}  // namespace

Image decode_png(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  PngState state;
  state.data = bytes.data();
  state.size = bytes.size();
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  if (!png) throw file_error(path, "libpng cannot start");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw file_error(path, "libpng cannot start");
  }
  PngHeader h;
  if (!read_png_header(png, info, &state, &h)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw file_error(path, std::string("corrupt PNG (") + state.error + ")");
  }
  if (h.rowbytes == 0 || h.width == 0 || h.height == 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    check_image_dimensions(path, h.width, h.height);
    throw file_error(path, "corrupt PNG (no row data)");
  }
  // Deflate expands at most ~1032:1; 2048 leaves room for filters and the 16-bit case.
  try {
    check_plausible_size(path, "a PNG", h.width, h.height, bytes.size(), 2048);
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  std::vector<std::uint8_t> pixels(h.rowbytes * h.height);
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = pixels.data() + h.rowbytes * y;
  const bool ok = read_png_rows(png, info, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw file_error(path, std::string("corrupt PNG (") + state.error + ")");
  if (h.rowbytes != static_cast<std::size_t>(h.width) * 3 * (h.bit_depth / 8))
    throw file_error(path, "PNG decodes to an unexpected row size");

  Image img(static_cast<int>(h.width), static_cast<int>(h.height));
  const std::size_t n = img.texels() * 3;
  if (h.bit_depth == 8) {
    for (std::size_t i = 0; i < n; ++i) img.rgb[i] = h.linear ? pixels[i] / 255.0f : srgb8_to_linear(pixels[i]);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      std::uint16_t v;
      std::memcpy(&v, pixels.data() + 2 * i, 2);
      img.rgb[i] = h.linear ? static_cast<float>(v / 65535.0) : srgb16_to_linear(v);
    }
  }
  return img;
}

void write_png_file(const fs::path& path, const Image& image, int bits, int zlib_level) {
  VKBTF_CHECK(bits == 8 || bits == 16, path.string() << ": PNG bit depth must be 8 or 16, not " << bits);
  VKBTF_CHECK(zlib_level >= 0 && zlib_level <= 9, path.string() << ": zlib level must be 0..9, not " << zlib_level);
  check_image_dimensions(path, image.width, image.height);
  VKBTF_CHECK(image.rgb.size() == image.texels() * 3, path.string() << ": image buffer does not match its size");
  VKBTF_CHECK(image.alpha.empty() || image.alpha.size() == image.texels(),
              path.string() << ": alpha channel does not match the image size");
  // RGB sRGB-encoded; alpha (when present) stored linearly, as PNG defines it.
  const int channels = image.alpha.empty() ? 3 : 4;
  const std::size_t rowbytes = static_cast<std::size_t>(image.width) * channels * (bits / 8);
  std::vector<std::uint8_t> pixels(rowbytes * image.height);
  for (std::size_t t = 0; t < image.texels(); ++t)
    for (int c = 0; c < channels; ++c) {
      const std::size_t o = t * channels + c;
      const float v = c < 3 ? image.rgb[t * 3 + c] : std::clamp(image.alpha[t], 0.0f, 1.0f);
      if (bits == 8) {
        pixels[o] = c < 3 ? linear_to_srgb8(v) : static_cast<std::uint8_t>(std::lround(v * 255.0f));
      } else {
        const auto w = c < 3 ? linear_to_srgb16(v) : static_cast<std::uint16_t>(std::lround(v * 65535.0f));
        std::memcpy(pixels.data() + 2 * o, &w, 2);
      }
    }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = pixels.data() + rowbytes * y;

  PngState state;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
  if (!png) throw file_error(path, "libpng cannot start");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw file_error(path, "libpng cannot start");
  }
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    png_destroy_write_struct(&png, &info);
    throw file_error(path, std::string("cannot create the file (") + std::strerror(errno) + ")");
  }
  PngWriteJob job{f,
                  static_cast<png_uint_32>(image.width),
                  static_cast<png_uint_32>(image.height),
                  bits,
                  zlib_level,
                  rows.data(),
                  channels == 4};
  const bool ok = write_png_rows(png, info, &job);
  png_destroy_write_struct(&png, &info);
  const bool io_ok = std::ferror(f) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok) throw file_error(path, std::string("cannot write PNG (") + state.error + ")");
  if (!io_ok || !closed) throw file_error(path, "cannot write PNG (write error, disk full?)");
}

}  // namespace vkbtf
