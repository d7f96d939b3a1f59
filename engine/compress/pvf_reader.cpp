// Reading Bonn PVF files: the common header (signature, meta block, directions, size, rotations),
// the per-view records indexed at open with every size checked against the file length.
#include <Imath/half.h>

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "compress/pvf.hpp"
#include "compress/pvf_layout.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vkbtf {
namespace {

using pvf_layout::kMaxCount;

class FileReader {
 public:
  explicit FileReader(const fs::path& path) : path_(path) {
    f_ = std::fopen(path.c_str(), "rb");
    if (!f_) throw file_error(path, std::string("cannot open: ") + std::strerror(errno));
    std::error_code ec;
    size_ = static_cast<std::uint64_t>(fs::file_size(path, ec));
    if (ec) throw file_error(path, "cannot read its size");
  }
  ~FileReader() {
    if (f_) std::fclose(f_);
  }
  FileReader(const FileReader&) = delete;
  FileReader& operator=(const FileReader&) = delete;

  void read(void* out, std::uint64_t n, const char* what) {
    if (n > size_ - std::min(offset_, size_) || std::fread(out, 1, n, f_) != n)
      throw file_error(path_, std::string("truncated: ") + what + " at byte " + std::to_string(offset_) +
                                  " runs past the end (" + std::to_string(size_) + " bytes)");
    offset_ += n;
  }
  template <class T>
  T value(const char* what) {
    T v;
    read(&v, sizeof v, what);
    return v;  // little-endian host (x86-64, AArch64), as the format
  }
  void seek(std::uint64_t offset) {
    if (offset > size_ || std::fseek(f_, static_cast<long>(offset), SEEK_SET) != 0)
      throw file_error(path_, "cannot seek to byte " + std::to_string(offset));
    offset_ = offset;
  }
  void skip(std::uint64_t n, const char* what) {
    if (n > size_ - std::min(offset_, size_))
      throw file_error(
          path_, std::string("truncated: ") + what + " at byte " + std::to_string(offset_) + " runs past the end");
    seek(offset_ + n);
  }
  [[nodiscard]] std::uint64_t offset() const { return offset_; }
  [[nodiscard]] std::uint64_t size() const { return size_; }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  std::FILE* f_ = nullptr;
  std::uint64_t size_ = 0, offset_ = 0;
};

double snap_degrees(double deg) {
  const double snapped = std::round(deg * 1000.0) / 1000.0;
  return std::abs(snapped - deg) <= 1e-4 ? snapped : deg;
}

Direction read_direction(FileReader& in, const char* what) {
  const auto theta = in.value<float>(what), phi = in.value<float>(what);
  if (!std::isfinite(theta) || !std::isfinite(phi) || theta < -1e-4f || theta > std::numbers::pi_v<float> / 2 + 1e-4f)
    throw file_error(in.path(), std::string(what) + " has an invalid angle (θ = " + std::to_string(theta) + " rad)");
  return Direction::normalised(snap_degrees(theta * 180.0 / std::numbers::pi),
                               snap_degrees(phi * 180.0 / std::numbers::pi));
}

std::vector<float> read_scalars(FileReader& in, int scalar_size, std::uint64_t n, const char* what) {
  std::vector<float> out(n);
  std::vector<unsigned char> raw(n * static_cast<std::uint64_t>(scalar_size));
  in.read(raw.data(), raw.size(), what);
  for (std::uint64_t i = 0; i < n; ++i) {
    const unsigned char* b = raw.data() + i * static_cast<std::uint64_t>(scalar_size);
    if (scalar_size == 2) {
      std::uint16_t bits;
      std::memcpy(&bits, b, 2);
      Imath::half h;
      h.setBits(bits);
      out[i] = static_cast<float>(h);
    } else if (scalar_size == 4) {
      std::memcpy(&out[i], b, 4);
    } else {
      double d;
      std::memcpy(&d, b, 8);
      out[i] = static_cast<float>(d);
    }
    if (!std::isfinite(out[i])) throw file_error(in.path(), std::string(what) + " holds a non-finite value");
  }
  return out;
}

}  // namespace

bool is_pvf_file(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char b[8] = {};
  const bool ok = std::fread(b, 1, 8, f) == 8 && std::memcmp(b, pvf_layout::kSignature, 8) == 0;
  std::fclose(f);
  return ok;
}

struct PvfReader::State {
  fs::path path;
  BtfInfo info;
  std::array<float, 3> rgb_scale{1, 1, 1};
  struct Record {
    std::uint64_t data_offset = 0;  // eigenvalues start here
    int scalar_size = 4;
    int k = 0;
  };
  std::vector<Record> records;
  int max_k = 0;
};

PvfReader::PvfReader(const fs::path& path) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw file_error(path, "does not exist or is not a file");
  FileReader in(path);
  char sig[9] = {};
  in.read(sig, 4, "signature");
  std::uint32_t magic;
  std::memcpy(&magic, sig, 4);
  if (magic == pvf_layout::kLegacyMagic)
    throw file_error(path, "legacy PVF variant (magic number 301074) is not supported");
  in.read(sig + 4, 4, "signature");
  if (std::memcmp(sig, pvf_layout::kSignature, 8) != 0)
    throw file_error(path, "not a PVF file (no !PVF06FC signature)");
  bool rotations = false;
  if (in.size() > 8) {
    const char next = in.value<char>("signature");
    if (next == 'R') rotations = true;
    else in.seek(8);
  }
  // Meta block.
  const std::uint64_t meta_start = in.offset();
  const auto meta_size = in.value<std::uint32_t>("meta block size");
  const auto version = in.value<std::uint32_t>("meta block version");
  if (version < 1 || version > 16)
    throw file_error(path, "meta block version " + std::to_string(version) + " is not supported");
  in.skip(3 * 80, "meta block texts");
  (void)in.value<float>("ppmm");
  for (float& v : s.rgb_scale) {
    v = in.value<float>("rgb_scale");
    if (!std::isfinite(v) || v <= 0) throw file_error(path, "rgb_scale must be positive and finite");
  }
  if (version > 1 && in.value<std::uint32_t>("cosine_flag") != 0)
    throw file_error(path, "cosine_flag is set: PVF data divided by the light cosine is not supported");
  if (version > 2) in.skip(in.value<std::uint32_t>("XML length"), "XML");
  if (version > 3) {
    const auto channels = in.value<std::uint32_t>("channel count");
    if (channels != 3)
      throw file_error(path, "has " + std::to_string(channels) + " colour channels; only RGB is supported");
    for (std::uint32_t c = 0; c < channels; ++c)
      in.skip(in.value<std::uint32_t>("channel name length"), "channel name");
  }
  const std::uint64_t consumed = in.offset() - meta_start;
  if (consumed > meta_size)
    throw file_error(path, "meta block is longer than its declared size " + std::to_string(meta_size));
  in.seek(meta_start + meta_size);
  // Directions: per view its direction and the (repeated) light list.
  const auto views = in.value<std::uint32_t>("view count");
  if (views < 1 || views > kMaxCount)
    throw file_error(path, "view count " + std::to_string(views) + " is out of range");
  std::vector<Direction> view_dirs, light_dirs;
  for (std::uint32_t v = 0; v < views; ++v) {
    view_dirs.push_back(read_direction(in, "view direction"));
    const auto lights = in.value<std::uint32_t>("light count");
    if (lights < 2 || lights > kMaxCount || (v > 0 && lights != light_dirs.size()))
      throw file_error(path, "light count " + std::to_string(lights) + " of view " + std::to_string(v) + " is invalid");
    for (std::uint32_t l = 0; l < lights; ++l) {
      const Direction d = read_direction(in, "light direction");
      if (v == 0) light_dirs.push_back(d);
      else if (d.theta_deg != light_dirs[l].theta_deg || d.phi_deg != light_dirs[l].phi_deg)
        throw file_error(path, "light directions differ between views");
    }
  }
  s.info.views = DirectionSet("pvf", std::move(view_dirs));
  s.info.lights = DirectionSet("pvf", std::move(light_dirs));
  s.info.width = static_cast<int>(in.value<std::uint32_t>("width"));
  s.info.height = static_cast<int>(in.value<std::uint32_t>("height"));
  if (s.info.width < 1 || s.info.height < 1 || s.info.width > 65536 || s.info.height > 65536)
    throw file_error(
        path, "image size " + std::to_string(s.info.width) + "x" + std::to_string(s.info.height) + " is out of range");
  if (rotations) in.skip(std::uint64_t{in.value<std::uint32_t>("rotation count")} * 36, "rotation matrices");
  s.info.source = path.string();
  // View records.
  const auto in_file = in.value<std::uint32_t>("component count");
  const auto slots = in.value<std::uint32_t>("view slot count");
  if (slots != views)
    throw file_error(path, std::to_string(slots) + " view records for " + std::to_string(views) + " views");
  const std::uint64_t lights = s.info.lights.size(), dim = s.info.texels() * 3;
  for (std::uint32_t v = 0; v < views; ++v) {
    State::Record r;
    r.scalar_size = in.value<std::uint8_t>("scalar size");
    const auto k = in.value<std::uint32_t>("view component count");
    const auto weights = in.value<std::uint32_t>("weight count");
    const auto d = in.value<std::uint32_t>("dimension");
    const std::string where = "view " + std::to_string(v) + ": ";
    if (r.scalar_size != 2 && r.scalar_size != 4 && r.scalar_size != 8)
      throw file_error(path, where + "scalar size " + std::to_string(r.scalar_size) + " is not 2, 4 or 8");
    if (d == 3 * lights && weights == s.info.texels() && d != dim)
      throw file_error(path,
                       where + "per-texel light-field layout (dim = 3 · lights) is not supported, only eigen-textures");
    if (d != dim || weights != lights)
      throw file_error(path, where + "dim " + std::to_string(d) + " and weight count " + std::to_string(weights) +
                                 " do not match 3·W·H = " + std::to_string(dim) + " and " + std::to_string(lights) +
                                 " lights");
    if (k > in_file || k > lights)
      throw file_error(path, where + "component count " + std::to_string(k) + " is out of range");
    r.k = static_cast<int>(k);
    r.data_offset = in.offset();
    in.skip(static_cast<std::uint64_t>(r.scalar_size) * (k + dim + dim * k + lights * k), "view record");
    s.max_k = std::max(s.max_k, r.k);
    s.records.push_back(r);
  }
  if (in.offset() != in.size())
    throw file_error(path, std::to_string(in.size() - in.offset()) + " unexpected bytes after the last view record");
}

PvfReader::~PvfReader() = default;
const fs::path& PvfReader::path() const { return state_->path; }
const BtfInfo& PvfReader::info() const { return state_->info; }
int PvfReader::components(std::size_t view) const { return state_->records.at(view).k; }
int PvfReader::max_components() const { return state_->max_k; }
int PvfReader::scalar_size(std::size_t view) const { return state_->records.at(view).scalar_size; }

ViewPca PvfReader::read_view(std::size_t view, int components) const {
  const State& s = *state_;
  VKBTF_CHECK(view < s.records.size(), s.path.string() << ": view " << view << " is out of range");
  const State::Record& r = s.records[view];
  VKBTF_CHECK(components >= r.k, s.path.string()
                                     << ": view " << view << " has " << r.k << " components, more than " << components);
  FileReader in(s.path);
  in.seek(r.data_offset);
  const std::size_t lights = s.info.lights.size(), dim = s.info.texels() * 3, k = static_cast<std::size_t>(r.k);
  const std::vector<float> lambda = read_scalars(in, r.scalar_size, k, "eigenvalues");
  std::vector<float> mean = read_scalars(in, r.scalar_size, dim, "mean");
  const std::vector<float> basis = read_scalars(in, r.scalar_size, dim * k, "eigen-textures");
  const std::vector<float> w = read_scalars(in, r.scalar_size, lights * k, "weights");

  ViewPca pca;
  pca.width = s.info.width;
  pca.height = s.info.height;
  pca.lights = static_cast<int>(lights);
  pca.components = components;
  const bool scaled = s.rgb_scale != std::array<float, 3>{1, 1, 1};
  if (scaled)
    for (std::size_t i = 0; i < dim; ++i) mean[i] *= s.rgb_scale[i % 3];
  pca.mean = std::move(mean);
  const auto c = static_cast<std::size_t>(components);
  pca.eigen.assign(dim * c, 0.0f);
  pca.weights.assign(lights * c, 0.0f);
  pca.eigenvalues.assign(lights, 0.0);
  for (std::size_t j = 0; j < k; ++j) {
    bool zero = true;
    for (std::size_t d = 0; d < dim; ++d) {
      float e = basis[d * k + j];
      if (scaled) e *= s.rgb_scale[d % 3];
      pca.eigen[j * dim + d] = e;
      zero = zero && e == 0.0f;
    }
    double sum_sq = 0;
    for (std::size_t l = 0; l < lights; ++l) {
      const float b = w[l * k + j];
      pca.weights[l * c + j] = b;
      sum_sq += double(b) * b;
      zero = zero && b == 0.0f;
    }
    if (lambda[j] >= 0 && std::abs(lambda[j] - sum_sq) <= 1e-3 * std::max(sum_sq, 1e-30))
      pca.eigenvalues[j] = lambda[j];
    else pca.eigenvalues[j] = sum_sq;
    if (zero) ++pca.dropped;
  }
  pca.dropped += components - r.k;
  return pca;
}

}  // namespace vkbtf
