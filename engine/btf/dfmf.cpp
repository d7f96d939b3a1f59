// DFMF reading: the Bonn signature table, header parsing with every size checked against the file
// length, and per-view decoding of the factorised channels (U rows on demand, SxV kept in memory).
#include "btf/dfmf.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <Eigen/Core>
#include <Imath/half.h>

#include "core/error.hpp"
#include "io/image_common.hpp"
#include "io/mapped_file.hpp"
#include "core/parallel_for.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

static_assert(std::endian::native == std::endian::little, "the DFMF reader assumes a little-endian host");

std::optional<BonnSignature> match_bonn_signature(const std::uint8_t* data, std::size_t size) {
  static const BonnSignature known[] = {{"!DFMF08FCR", "DFMF", "a DFMF file"},
                                        {"!DFMF08FC", "DFMF", "a DFMF file"},
                                        {"!FMF12FCER", "FMF", "an FMF file"},
                                        {"!FMF12FCE", "FMF", "an FMF file"},
                                        {"!FMF06FCR", "FMF", "an FMF file"},
                                        {"!FMF06FC", "FMF", "an FMF file"},
                                        {"!PVF06FCR", "PVF", "a PVF file"},
                                        {"!PVF06FC", "PVF", "a PVF file"},
                                        {"!BDIF06R2!", "BDIF", "an uncompressed BDI file"}};
  const BonnSignature* best = nullptr;
  for (const auto& s : known)
    if (size >= s.text.size() && std::memcmp(data, s.text.data(), s.text.size()) == 0 &&
        (!best || s.text.size() > best->text.size()))
      best = &s;
  if (best) return *best;
  if (size >= 4) {
    std::uint32_t magic = 0;
    std::memcpy(&magic, data, 4);
    if (magic == 301074) return BonnSignature{"301074", "PVF", "a legacy PVF file"};
  }
  return std::nullopt;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Bounds-checked little-endian reads from the mapped file.
class Cursor {
 public:
  Cursor(const fs::path& path, const MappedFile& file) : path_(path), data_(file.data()), size_(file.size()) {}
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] std::size_t remaining() const { return size_ - pos_; }
  void need(std::size_t n, const char* what) const {
    if (n > size_ - pos_)
      throw file_error(path_, "truncated: " + std::string(what) + " at byte " + std::to_string(pos_) + " needs " +
                                  std::to_string(n) + " bytes, the file has " + std::to_string(size_));
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  float get_finite(const char* what) {
    const float v = get<float>(what);
    if (!std::isfinite(v))
      throw file_error(path_, std::string(what) + " at byte " + std::to_string(pos_ - 4) + " is NaN/Inf");
    return v;
  }
  std::string text(std::size_t n, const char* what) {
    need(n, what);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    pos_ += n;
  }
  void seek(std::size_t p) { pos_ = p; }

 private:
  const fs::path& path_;
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

double read_scalar(const std::uint8_t* p, int size) {
  if (size == 4) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  if (size == 8) {
    double d;
    std::memcpy(&d, p, 8);
    return d;
  }
  std::uint16_t bits;
  std::memcpy(&bits, p, 2);
  Imath::half h;
  h.setBits(bits);
  return static_cast<float>(h);
}

struct Channel {
  int scalar = 4;
  std::size_t k = 0;
  std::size_t u_offset = 0;   // byte offset of U[rows × k]
  bool sxv_identity = false;  // SxV is the cols × cols identity: c = U[row][col]
  std::vector<float> sxv;     // cols × k, unless identity
};

// Radians as stored -> degrees snapped to 1/1000° (float radians carry ~3e-5° of rounding).
double degrees(float rad) { return std::round(static_cast<double>(rad) * 180.0 / kPi * 1000.0) / 1000.0; }

// The leading printable characters (at most 10): what the file has where a signature belongs.
std::string printable(const std::uint8_t* d, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < std::min<std::size_t>(n, 10) && d[i] >= 32 && d[i] < 127; ++i)
    s += static_cast<char>(d[i]);
  return s;
}

}  // namespace

struct DfmfSource::Impl {
  fs::path path;
  MappedFile file;
  BtfInfo info;
  DfmfHeader header;
  std::vector<Channel> channels;
  std::size_t rows = 0, cols = 0;

  explicit Impl(const fs::path& p) : path(p), file(p) {}
  void parse();
  void load_sxv(Channel& ch, std::size_t sxv_offset, std::size_t index);
  void decode_channel(std::size_t ci, std::size_t first_row, std::size_t count, std::vector<float>& plane) const;
  // Lights first .. first + count − 1 of a view, fully decoded into out[0 .. count − 1].
  void decode_lights(std::size_t view, std::size_t first, std::size_t count, Image* out) const;
};

void DfmfSource::Impl::parse() {
  if (file.size() == 0) throw file_error(path, "is empty (not a DFMF file)");
  const auto sig = match_bonn_signature(file.data(), file.size());
  if (!sig)
    throw file_error(path,
                     "unknown signature '" + printable(file.data(), file.size()) + "' (not a Bonn DFMF .btf file)");
  if (sig->family != "DFMF") throw file_error(path, "is " + sig->what + " (" + sig->text + "), not DFMF");
  header.signature = sig->text;
  const bool rotations = sig->text.back() == 'R';
  Cursor c(path, file);
  c.seek(sig->text.size());

  // Meta block.
  const std::size_t meta_start = c.pos();
  const auto meta_size = c.get<std::uint32_t>("meta block size");
  header.version = c.get<std::uint32_t>("meta version");
  c.skip(3 * 80, "setup/sensor/light descriptions");
  header.ppmm = c.get<float>("ppmm");
  for (auto& s : header.rgb_scale) s = c.get_finite("rgb_scale");
  if (header.version > 1) header.cosine_flag = c.get<std::uint32_t>("cosine_flag") != 0;
  if (header.version > 2) {
    const auto len = c.get<std::uint32_t>("XML length");
    c.skip(len, "XML block");
  }
  if (header.version > 3) {
    const auto n = c.get<std::uint32_t>("channel count");
    if (n == 0 || n > 64) throw file_error(path, "channel count " + std::to_string(n) + " is absurd");
    for (std::uint32_t i = 0; i < n; ++i) {
      const auto len = c.get<std::uint32_t>("channel name length");
      if (len > 1024) throw file_error(path, "channel name length " + std::to_string(len) + " is absurd");
      header.channel_names.push_back(c.text(len, "channel name"));
    }
  } else {
    header.channel_names = {"R", "G", "B"};
  }
  const std::size_t meta_used = c.pos() - meta_start;
  if (meta_size < meta_used)
    throw file_error(path, "meta block declares " + std::to_string(meta_size) + " bytes but its fields take " +
                               std::to_string(meta_used));
  c.seek(meta_start);
  c.skip(meta_size, "meta block");

  // Directions: per view (θ, φ) and the light list, which must be the same for every view.
  const auto n_views = c.get<std::uint32_t>("view count");
  if (n_views == 0 || n_views > 1000000 || std::size_t{n_views} * 12 > c.remaining())
    throw file_error(path, "view count " + std::to_string(n_views) + " is absurd for a file of " +
                               std::to_string(file.size()) + " bytes");
  std::vector<Direction> views, lights;
  std::vector<float> first_lights;
  for (std::uint32_t v = 0; v < n_views; ++v) {
    const float t = c.get_finite("view θ"), p = c.get_finite("view φ");
    views.push_back({degrees(t), degrees(p)});
    const auto n_lights = c.get<std::uint32_t>("light count");
    if (n_lights == 0 || n_lights > 1000000 || std::size_t{n_lights} * 8 > c.remaining())
      throw file_error(path,
                       "light count " + std::to_string(n_lights) + " of view " + std::to_string(v) + " is absurd");
    std::vector<float> list(2 * std::size_t{n_lights});
    for (auto& a : list) a = c.get_finite("light direction");
    if (v == 0) {
      first_lights = list;
      for (std::size_t l = 0; l < n_lights; ++l) lights.push_back({degrees(list[2 * l]), degrees(list[2 * l + 1])});
    } else if (list != first_lights) {
      throw file_error(path, "view " + std::to_string(v) + " has a different light list than view 0 (not supported)");
    }
  }
  for (const auto* set : {&views, &lights})
    for (const auto& d : *set)
      if (d.theta_deg < 0 || d.theta_deg > 90)
        throw file_error(path, "direction θ = " + std::to_string(d.theta_deg) + "° is outside [0, 90]");
  try {
    info.views = DirectionSet("dfmf views", views);
    info.lights = DirectionSet("dfmf lights", lights);
  } catch (const Error& e) {
    throw file_error(path, e.what());
  }
  for (const auto& builtin : {ubo151(), bonn81(), test13()}) {
    if (builtin == info.views) info.views = DirectionSet(builtin.name(), info.views.all());
    if (builtin == info.lights) info.lights = DirectionSet(builtin.name(), info.lights.all());
  }

  const auto width = c.get<std::uint32_t>("width");
  const auto height = c.get<std::uint32_t>("height");
  check_image_dimensions(path, width, height);
  info.width = static_cast<int>(width);
  info.height = static_cast<int>(height);
  info.source = path.string();
  if (std::isfinite(header.ppmm) && header.ppmm > 0) info.texel_size_mm = 1.0 / double(header.ppmm);
  if (rotations) {
    const auto n_rot = c.get<std::uint32_t>("rotation count");
    if (std::size_t{n_rot} * 36 > c.remaining())
      throw file_error(path, "truncated: " + std::to_string(n_rot) + " rotation matrices do not fit in the file");
    c.skip(std::size_t{n_rot} * 36, "rotation matrices");
  }

  header.components = c.get<std::uint32_t>("component count");
  header.color_model = c.get<std::int32_t>("colour model");
  for (int i = 0; i < 3 + 9; ++i) (void)c.get_finite("colour mean/transform");
  if (header.color_model != 0 && header.color_model != 11)
    throw file_error(path, "colour model " + std::to_string(header.color_model) +
                               " is not supported (known: 0 = RGB, 11 = Ylog, U/Y, V/Y)");
  if (header.channel_names.size() != 3)
    throw file_error(path, "has " + std::to_string(header.channel_names.size()) + " channels; colour model " +
                               std::to_string(header.color_model) + " needs 3");

  rows = std::size_t{n_views} * lights.size();
  cols = std::size_t{width} * height;
  for (std::size_t i = 0; i < header.channel_names.size(); ++i) {
    Channel ch;
    const auto scalar = c.get<std::uint8_t>("scalar size");
    if (scalar != 2 && scalar != 4 && scalar != 8)
      throw file_error(
          path, "channel " + std::to_string(i) + ": scalar size " + std::to_string(scalar) + " is not 2, 4 or 8");
    ch.scalar = scalar;
    const auto k = c.get<std::uint32_t>("component count of a channel");
    const auto r = c.get<std::uint32_t>("row count");
    const auto cl = c.get<std::uint32_t>("column count");
    if (r == cols && cl == rows && rows != cols)
      throw file_error(path,
                       "channel " + std::to_string(i) + " stores its factors transposed (older layout, not supported)");
    if (r != rows || cl != cols)
      throw file_error(
          path, "channel " + std::to_string(i) + " declares " + std::to_string(r) + " x " + std::to_string(cl) +
                    ", expected lights·views x width·height = " + std::to_string(rows) + " x " + std::to_string(cols));
    if (k == 0) throw file_error(path, "channel " + std::to_string(i) + " has no components");
    ch.k = k;
    // In long double: k · (1 + rows + cols) · scalar cannot overflow there.
    const long double bytes = static_cast<long double>(k) * (1.0L + rows + cols) * scalar;
    if (bytes > static_cast<long double>(c.remaining()))
      throw file_error(path, "truncated: channel " + std::to_string(i) + " declares " +
                                 std::to_string(static_cast<unsigned long long>(bytes)) + " bytes of factors, only " +
                                 std::to_string(c.remaining()) + " remain");
    const std::size_t s_offset = c.pos();
    for (std::size_t j = 0; j < k; ++j)
      if (!std::isfinite(read_scalar(file.data() + s_offset + j * scalar, scalar)))
        throw file_error(path, "channel " + std::to_string(i) + ": S contains NaN/Inf");
    ch.u_offset = s_offset + k * scalar;
    const std::size_t sxv_offset = ch.u_offset + rows * k * scalar;
    c.seek(sxv_offset);
    c.skip(cols * k * scalar, "SxV");
    load_sxv(ch, sxv_offset, i);
    header.channel_k.push_back(k);
    header.channel_scalar_size.push_back(scalar);
    channels.push_back(std::move(ch));
  }
  if (c.remaining() != 0)
    throw file_error(path, std::to_string(c.remaining()) + " unexpected bytes after the last channel");
}

void DfmfSource::Impl::load_sxv(Channel& ch, std::size_t sxv_offset, std::size_t index) {
  const std::uint8_t* base = file.data() + sxv_offset;
  const std::size_t n = cols * ch.k;
  bool identity = ch.k == cols;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = read_scalar(base + i * ch.scalar, ch.scalar);
    if (!std::isfinite(v)) {
      const std::size_t col = i / ch.k, y = info.height - 1 - col / info.width, x = col % info.width;
      throw file_error(path, "channel " + std::to_string(index) + ": SxV contains NaN/Inf at texel (" +
                                 std::to_string(x) + "," + std::to_string(y) + ")");
    }
    if (identity && v != ((i / ch.k == i % ch.k) ? 1.0 : 0.0)) identity = false;
  }
  ch.sxv_identity = identity;
  if (identity) return;
  ch.sxv.resize(n);
  for (std::size_t i = 0; i < n; ++i) ch.sxv[i] = static_cast<float>(read_scalar(base + i * ch.scalar, ch.scalar));
}

DfmfSource::DfmfSource(const fs::path& file) : impl_(std::make_unique<Impl>(file)) { impl_->parse(); }
DfmfSource::~DfmfSource() = default;
const BtfInfo& DfmfSource::info() const { return impl_->info; }
const DfmfHeader& DfmfSource::header() const { return impl_->header; }

// Channel values of `count` lights starting at `first` (rows view·nL + first ...) into
// plane[i · cols + col]. Sparse U rows (the writer's identity factor) are summed over their nonzero
// entries in double; dense ones go through one float matrix product with SxV.
void DfmfSource::Impl::decode_channel(std::size_t ci, std::size_t first_row, std::size_t count,
                                      std::vector<float>& plane) const {
  const Channel& ch = channels[ci];
  plane.resize(count * cols);
  const auto bad_u = [&](std::size_t row) {
    return file_error(path, "channel " + std::to_string(ci) + ": U contains NaN/Inf in row " + std::to_string(row));
  };
  if (ch.sxv_identity) {
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint8_t* u = file.data() + ch.u_offset + (first_row + i) * ch.k * ch.scalar;
      for (std::size_t col = 0; col < cols; ++col) {
        const double v = read_scalar(u + col * ch.scalar, ch.scalar);
        if (!std::isfinite(v)) throw bad_u(first_row + i);
        plane[i * cols + col] = static_cast<float>(v);
      }
    }
    return;
  }
  RowMatrix u_rows(static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(ch.k));
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* u = file.data() + ch.u_offset + (first_row + i) * ch.k * ch.scalar;
    for (std::size_t k = 0; k < ch.k; ++k) {
      const double v = read_scalar(u + k * ch.scalar, ch.scalar);
      if (!std::isfinite(v)) throw bad_u(first_row + i);
      u_rows(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = static_cast<float>(v);
      nonzero += v != 0.0;
    }
  }
  if (4 * nonzero >= count * ch.k) {
    const Eigen::Map<const RowMatrix> sxv(ch.sxv.data(), static_cast<Eigen::Index>(cols),
                                          static_cast<Eigen::Index>(ch.k));
    Eigen::Map<RowMatrix> out(plane.data(), static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(cols));
    out.noalias() = u_rows * sxv.transpose();
    return;
  }
  std::vector<std::pair<std::size_t, double>> nz;
  for (std::size_t i = 0; i < count; ++i) {
    nz.clear();
    for (std::size_t k = 0; k < ch.k; ++k)
      if (const float v = u_rows(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)); v != 0.0f)
        nz.emplace_back(k, v);
    for (std::size_t col = 0; col < cols; ++col) {
      const float* sx = ch.sxv.data() + col * ch.k;
      double sum = 0.0;
      for (const auto& [k, v] : nz) sum += v * sx[k];
      plane[i * cols + col] = static_cast<float>(sum);
    }
  }
}

void DfmfSource::Impl::decode_lights(std::size_t view, std::size_t first, std::size_t count, Image* out) const {
  const std::size_t n_lights = info.lights.size(), w = static_cast<std::size_t>(info.width);
  const std::size_t h = static_cast<std::size_t>(info.height);
  std::vector<float> plane[3];
  for (std::size_t ci = 0; ci < 3; ++ci) decode_channel(ci, view * n_lights + first, count, plane[ci]);
  const bool ylog = header.color_model == 11;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t l = first + i;
    const double cosine = header.cosine_flag ? std::cos(info.lights[l].theta_deg * kPi / 180.0) : 1.0;
    Image img(info.width, info.height);
    for (std::size_t col = 0; col < cols; ++col) {
      const std::size_t at = i * cols + col;
      double rgb[3] = {plane[0][at], plane[1][at], plane[2][at]};
      if (ylog) {
        const double y = std::exp(rgb[0]) - 1e-5, uu = rgb[1] * (y + 1e-5), vv = rgb[2] * (y + 1e-5);
        rgb[0] = y + 1.13983 * vv;
        rgb[1] = y - 0.39465 * uu - 0.5806 * vv;
        rgb[2] = y + 2.03211 * uu;
      }
      const std::size_t x = col % w, y = h - 1 - col / w;  // file rows are stored bottom-up
      float* o = img.at(static_cast<int>(x), static_cast<int>(y));
      for (int c = 0; c < 3; ++c) {
        o[c] = static_cast<float>(rgb[c] * header.rgb_scale[c] * cosine);
        if (!std::isfinite(o[c]))
          throw file_error(path, "decodes to NaN/Inf at view " + std::to_string(view) + " light " + std::to_string(l) +
                                     " texel (" + std::to_string(x) + "," + std::to_string(y) + ")");
      }
    }
    out[i] = std::move(img);
  }
}

std::vector<Image> DfmfSource::read_view(std::size_t view) {
  const Impl& m = *impl_;
  VKBTF_CHECK(view < m.info.views.size(), m.path.string() << ": view " << view << " is out of range");
  const std::size_t n_lights = m.info.lights.size();
  constexpr std::size_t kChunk = 8;  // lights decoded together (one matrix product per channel)
  std::vector<Image> images(n_lights);
  parallel_for((n_lights + kChunk - 1) / kChunk, 2, [&](std::size_t chunk) {
    const std::size_t first = chunk * kChunk;
    m.decode_lights(view, first, std::min(kChunk, n_lights - first), images.data() + first);
  });
  return images;
}

Image DfmfSource::read_image(std::size_t view, std::size_t light) {
  const Impl& m = *impl_;
  VKBTF_CHECK(view < m.info.views.size() && light < m.info.lights.size(),
              m.path.string() << ": image (view " << view << ", light " << light << ") is out of range");
  Image img;
  m.decode_lights(view, light, 1, &img);
  return img;
}

}  // namespace vkbtf
