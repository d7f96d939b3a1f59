// DFMF writing: a lossless full-rank factorisation (identity on the smaller side) in a pre-sized,
// memory-mapped AtomicOutput temporary; views are written at computed offsets in any order.
#include <cmath>
#include <cstring>

#include "btf/dfmf.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "io/image_common.hpp"
#include "io/mapped_file.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kChannels = 3;

void put(std::vector<std::uint8_t>& b, const void* p, std::size_t n) {
  const auto* c = static_cast<const std::uint8_t*>(p);
  b.insert(b.end(), c, c + n);
}
void put_u32(std::vector<std::uint8_t>& b, std::uint32_t v) { put(b, &v, 4); }
void put_f32(std::vector<std::uint8_t>& b, float v) { put(b, &v, 4); }
void put_text(std::vector<std::uint8_t>& b, const std::string& s, std::size_t fixed) {
  std::vector<std::uint8_t> field(fixed, 0);
  std::memcpy(field.data(), s.data(), std::min(s.size(), fixed - 1));
  put(b, field.data(), fixed);
}
float radians(double deg) { return static_cast<float>(deg * kPi / 180.0); }

}  // namespace

struct DfmfWriter::Impl {
  fs::path path;
  BtfInfo info;
  std::size_t rows = 0, cols = 0, k = 0;
  bool u_identity = false;  // rows <= cols: U = identity, values live in SxV
  std::size_t header_bytes = 0, channel_bytes = 0;
  std::unique_ptr<AtomicOutput> out;
  std::unique_ptr<MappedOutputFile> file;
  std::vector<bool> written;
  bool finished = false;

  // Byte offsets of channel c's U and SxV blocks.
  [[nodiscard]] std::size_t u_offset(std::size_t c) const { return header_bytes + c * channel_bytes + 13 + 4 * k; }
  [[nodiscard]] std::size_t sxv_offset(std::size_t c) const { return u_offset(c) + 4 * rows * k; }
  void put_float(std::size_t offset, float v) { std::memcpy(file->data() + offset, &v, 4); }
};

DfmfWriter::DfmfWriter(fs::path path, BtfInfo info) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = std::move(path);
  m.info = std::move(info);
  VKBTF_CHECK(m.info.views.size() > 0 && m.info.lights.size() > 0, m.path.string() << ": the BTF has no directions");
  check_image_dimensions(m.path, m.info.width, m.info.height);
  m.rows = m.info.views.size() * m.info.lights.size();
  m.cols = m.info.texels();
  VKBTF_CHECK(m.rows <= 0xffffffffu, m.path.string() << ": too many images for a DFMF file");
  m.u_identity = m.rows <= m.cols;
  m.k = std::min(m.rows, m.cols);

  std::vector<std::uint8_t> h;
  const std::string sig = "!DFMF08FC";
  put(h, sig.data(), sig.size());
  // Meta block, version 4.
  std::vector<std::uint8_t> meta;
  put_u32(meta, 4);
  put_text(meta, "vkbtf lossless DFMF", 80);
  put_text(meta, m.info.source, 80);
  put_text(meta, "", 80);
  put_f32(meta, 0.0f);
  for (int i = 0; i < 3; ++i) put_f32(meta, 1.0f);
  put_u32(meta, 0);  // cosine_flag: the cosine is inside the values
  put_u32(meta, 0);  // no XML
  put_u32(meta, kChannels);
  for (const char* n : {"R", "G", "B"}) {
    put_u32(meta, 1);
    put(meta, n, 1);
  }
  put_u32(h, static_cast<std::uint32_t>(meta.size() + 4));
  h.insert(h.end(), meta.begin(), meta.end());
  put_u32(h, static_cast<std::uint32_t>(m.info.views.size()));
  for (const auto& v : m.info.views) {
    put_f32(h, radians(v.theta_deg));
    put_f32(h, radians(v.phi_deg));
    put_u32(h, static_cast<std::uint32_t>(m.info.lights.size()));
    for (const auto& l : m.info.lights) {
      put_f32(h, radians(l.theta_deg));
      put_f32(h, radians(l.phi_deg));
    }
  }
  put_u32(h, static_cast<std::uint32_t>(m.info.width));
  put_u32(h, static_cast<std::uint32_t>(m.info.height));
  put_u32(h, static_cast<std::uint32_t>(m.k));  // nComponents
  put_u32(h, 0);                                // colour model 0: R, G, B
  for (int i = 0; i < 3; ++i) put_f32(h, 0.0f);
  for (int i = 0; i < 9; ++i) put_f32(h, i % 4 == 0 ? 1.0f : 0.0f);
  m.header_bytes = h.size();
  m.channel_bytes = 13 + 4 * m.k * (1 + m.rows + m.cols);

  m.out = std::make_unique<AtomicOutput>(m.path, AtomicOutput::Kind::File);
  m.file = std::make_unique<MappedOutputFile>(m.out->temp_path(), m.header_bytes + kChannels * m.channel_bytes);
  std::memcpy(m.file->data(), h.data(), h.size());
  for (std::size_t c = 0; c < kChannels; ++c) {
    std::uint8_t* p = m.file->data() + m.header_bytes + c * m.channel_bytes;
    p[0] = 4;
    const std::uint32_t dims[3] = {static_cast<std::uint32_t>(m.k), static_cast<std::uint32_t>(m.rows),
                                   static_cast<std::uint32_t>(m.cols)};
    std::memcpy(p + 1, dims, 12);
    for (std::size_t j = 0; j < m.k; ++j) m.put_float(m.header_bytes + c * m.channel_bytes + 13 + 4 * j, 1.0f);  // S
    // The identity factor (the rest of the file is already zero).
    for (std::size_t j = 0; j < m.k; ++j)
      m.put_float((m.u_identity ? m.u_offset(c) : m.sxv_offset(c)) + 4 * (j * m.k + j), 1.0f);
  }
  m.written.assign(m.info.views.size(), false);
}

DfmfWriter::~DfmfWriter() = default;

void DfmfWriter::write_view(std::size_t view, const std::vector<Image>& images) {
  Impl& m = *impl_;
  VKBTF_CHECK(!m.finished, m.path.string() << ": write_view after finish");
  VKBTF_CHECK(view < m.info.views.size(), m.path.string() << ": view " << view << " is out of range");
  VKBTF_CHECK(images.size() == m.info.lights.size(), m.path.string() << ": view " << view << " has " << images.size()
                                                                     << " images, expected " << m.info.lights.size());
  const int w = m.info.width, h = m.info.height;
  for (std::size_t l = 0; l < images.size(); ++l) {
    const Image& img = images[l];
    VKBTF_CHECK(img.width == w && img.height == h, m.path.string()
                                                       << ": image " << l << " of view " << view << " is " << img.width
                                                       << "x" << img.height << ", expected " << w << "x" << h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          VKBTF_CHECK(std::isfinite(img.at(x, y)[c]), m.path.string() << ": view " << view << " light " << l
                                                                      << " has NaN/Inf at (" << x << "," << y << ")");
  }
  for (std::size_t c = 0; c < kChannels; ++c)
    for (std::size_t l = 0; l < images.size(); ++l) {
      const std::size_t row = view * m.info.lights.size() + l;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t col = static_cast<std::size_t>(h - 1 - y) * w + x;  // rows stored bottom-up
          const float v = images[l].at(x, y)[c];
          m.put_float(m.u_identity ? m.sxv_offset(c) + 4 * (col * m.k + row) : m.u_offset(c) + 4 * (row * m.k + col),
                      v);
        }
    }
  m.written[view] = true;
}

void DfmfWriter::finish() {
  Impl& m = *impl_;
  VKBTF_CHECK(!m.finished, m.path.string() << ": finish called twice");
  for (std::size_t v = 0; v < m.written.size(); ++v)
    VKBTF_CHECK(m.written[v], m.path.string() << ": view " << v << " (θ " << m.info.views[v].theta_deg << ", φ "
                                              << m.info.views[v].phi_deg << ") was never written");
  m.file->close();
  m.out->commit();
  m.finished = true;
}

}  // namespace vkbtf
