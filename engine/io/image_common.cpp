// Shared reader pieces: dimension limits, file slurping, the XYZ -> sRGB matrix.
#include "io/image_common.hpp"

#include <fstream>
#include <string>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

void check_image_dimensions(const fs::path& path, long long width, long long height) {
  const std::string dims = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) throw file_error(path, "image has an empty size " + dims);
  if (width > kMaxImageSide || height > kMaxImageSide)
    throw file_error(path, "image size " + dims + " is absurd (more than 65536 per side)");
  if (width * height > kMaxImageTexels)
    throw file_error(path, "image size " + dims + " is absurd (more than 2^28 texels)");
}

void check_plausible_size(const fs::path& path, const char* format, long long width, long long height,
                          std::size_t file_bytes, long long max_ratio) {
  const long double raw = static_cast<long double>(width) * height * 3;
  if (raw > static_cast<long double>(file_bytes) * max_ratio + 65536.0L)
    throw file_error(path, std::string("truncated or corrupt (") + format + " of " + std::to_string(file_bytes) +
                               " bytes cannot hold " + std::to_string(width) + "x" + std::to_string(height) +
                               " texels)");
}

std::vector<std::uint8_t> read_whole_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw file_error(path, "no such file");
  if (!fs::is_regular_file(path, ec)) throw file_error(path, "is not a regular file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw file_error(path, "cannot open the file for reading");
  f.seekg(0, std::ios::end);
  const auto size = static_cast<std::streamoff>(f.tellg());
  if (size < 0) throw file_error(path, "cannot read the file size");
  f.seekg(0, std::ios::beg);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  f.read(reinterpret_cast<char*>(bytes.data()), size);
  if (!f) throw file_error(path, "cannot read the file");
  return bytes;
}

void xyz_d65_to_linear_srgb(double c[3]) {
  const double x = c[0], y = c[1], z = c[2];
  c[0] = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
  c[1] = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
  c[2] = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
}

}  // namespace vkbtf
