// Writing Bonn PVF files (eigen-texture layout, meta block version 4, RGB) and the conversions
// between PVF and the vkbtf compressed file, one view at a time.
#include <Imath/half.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "compress/compressed_file.hpp"
#include "compress/pvf.hpp"
#include "compress/pvf_layout.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

struct PvfWriter::State {
  AtomicOutput out;
  std::FILE* f = nullptr;
  BtfInfo info;
  int components = 0;
  int scalar_size = 4;
  std::size_t next_view = 0;
  std::vector<unsigned char> buffer;

  explicit State(const fs::path& target) : out(target) {}
  ~State() {
    if (f) std::fclose(f);
  }
  template <class T>
  void put(T v) {
    const auto* b = reinterpret_cast<const unsigned char*>(&v);
    buffer.insert(buffer.end(), b, b + sizeof v);
  }
  void put_scalar(double v) {
    if (scalar_size == 2) put(Imath::half(static_cast<float>(v)).bits());
    else put(static_cast<float>(v));
  }
  void flush() {
    if (std::fwrite(buffer.data(), 1, buffer.size(), f) != buffer.size())
      throw file_error(out.target(), "write failed (disk full?)");
    buffer.clear();
  }
};

PvfWriter::PvfWriter(const fs::path& target, const BtfInfo& info, int components, int scalar_size) {
  VKBTF_CHECK(scalar_size == 2 || scalar_size == 4, target.string() << ": PVF scalar size must be 2 or 4");
  VKBTF_CHECK(info.width > 0 && info.height > 0 && info.views.size() > 0 && info.lights.size() >= 2,
              target.string() << ": cannot write an empty BTF");
  VKBTF_CHECK(components >= 1 && static_cast<std::size_t>(components) <= info.lights.size(),
              target.string() << ": component count " << components << " is out of range");
  state_ = std::make_unique<State>(target);
  State& s = *state_;
  s.info = info;
  s.components = components;
  s.scalar_size = scalar_size;
  s.f = std::fopen(s.out.temp_path().c_str(), "wb");
  if (!s.f) throw file_error(target, std::string("cannot open for writing: ") + std::strerror(errno));
  // Signature and meta block (version 4: cosine flag, empty XML, channel names R, G, B).
  s.buffer.insert(s.buffer.end(), pvf_layout::kSignature, pvf_layout::kSignature + 8);
  const std::uint32_t meta_size = 4 + 4 + 3 * 80 + 4 + 12 + 4 + 4 + 4 + 3 * (4 + 1);
  s.put(meta_size);
  s.put(pvf_layout::kMetaVersion);
  char text[3][80] = {};
  std::snprintf(text[0], 80, "vkbtf %s", kVersion);
  std::snprintf(text[1], 80, "%s", "per-view PCA");
  std::snprintf(text[2], 80, "%s", "");
  for (auto& t : text) s.buffer.insert(s.buffer.end(), t, t + 80);
  s.put(0.0f);                              // ppmm unknown
  for (int c = 0; c < 3; ++c) s.put(1.0f);  // rgb_scale
  s.put(std::uint32_t{0});                  // cosine_flag: the cosine is inside the data
  s.put(std::uint32_t{0});                  // no XML
  s.put(std::uint32_t{3});
  for (char name : {'R', 'G', 'B'}) {
    s.put(std::uint32_t{1});
    s.put(name);
  }
  constexpr double to_rad = std::numbers::pi / 180.0;
  s.put(static_cast<std::uint32_t>(info.views.size()));
  for (const Direction& v : info.views) {
    s.put(static_cast<float>(v.theta_deg * to_rad));
    s.put(static_cast<float>(v.phi_deg * to_rad));
    s.put(static_cast<std::uint32_t>(info.lights.size()));
    for (const Direction& l : info.lights) {
      s.put(static_cast<float>(l.theta_deg * to_rad));
      s.put(static_cast<float>(l.phi_deg * to_rad));
    }
  }
  s.put(static_cast<std::uint32_t>(info.width));
  s.put(static_cast<std::uint32_t>(info.height));
  s.put(static_cast<std::uint32_t>(components));
  s.put(static_cast<std::uint32_t>(info.views.size()));
  s.flush();
}

PvfWriter::~PvfWriter() = default;

void PvfWriter::write_view(const ViewPca& pca) {
  State& s = *state_;
  VKBTF_CHECK(s.f, s.out.target().string() << ": the writer is closed");
  VKBTF_CHECK(s.next_view < s.info.views.size(), s.out.target().string() << ": more views than the header declares");
  const std::size_t lights = s.info.lights.size(), dim = s.info.texels() * 3;
  const auto k = static_cast<std::size_t>(pca.components);
  VKBTF_CHECK(pca.components == s.components && pca.mean.size() == dim && pca.eigen.size() == dim * k &&
                  pca.weights.size() == lights * k && pca.eigenvalues.size() >= k,
              s.out.target().string() << ": view " << s.next_view << " does not match the file's sizes");
  s.put(static_cast<std::uint8_t>(s.scalar_size));
  s.put(static_cast<std::uint32_t>(k));
  s.put(static_cast<std::uint32_t>(lights));
  s.put(static_cast<std::uint32_t>(dim));
  for (std::size_t j = 0; j < k; ++j) s.put_scalar(pca.eigenvalues[j]);
  for (float m : pca.mean) s.put_scalar(m);
  for (std::size_t d = 0; d < dim; ++d)
    for (std::size_t j = 0; j < k; ++j) s.put_scalar(pca.eigen[j * dim + d]);  // component index fastest
  for (float w : pca.weights) s.put_scalar(w);                                 // [light][k]: component index fastest
  s.flush();
  ++s.next_view;
}

void PvfWriter::commit() {
  State& s = *state_;
  VKBTF_CHECK(s.f, s.out.target().string() << ": the writer is closed");
  VKBTF_CHECK(s.next_view == s.info.views.size(), s.out.target().string()
                                                      << ": only " << s.next_view << " of " << s.info.views.size()
                                                      << " views were written");
  const bool closed = std::fclose(s.f) == 0;
  s.f = nullptr;
  if (!closed) throw file_error(s.out.target(), "write failed (disk full?)");
  s.out.commit();
}

void convert_compressed_to_pvf(const fs::path& in, const fs::path& out) {
  const CompressedBtf file(in);
  PvfWriter writer(out, file.info(), file.components(), 4);
  for (std::size_t v = 0; v < file.info().views.size(); ++v) writer.write_view(file.read_view_pca(v));
  writer.commit();
}

void convert_pvf_to_compressed(const fs::path& in, const fs::path& out) {
  const PvfReader pvf(in);
  const int c = pvf.max_components();
  const std::size_t views = pvf.info().views.size();
  VKBTF_CHECK(c >= 1, in.string() << ": holds no components");
  VKBTF_CHECK(static_cast<std::size_t>(c) < pvf.info().lights.size(),
              in.string() << ": has " << c
                          << " components; a vkbtf file holds at most L - 1 = " << pvf.info().lights.size() - 1);
  // Half storage only when it loses nothing (a first pass over the views).
  bool half_exact = true;
  for (std::size_t v = 0; v < views && half_exact; ++v) {
    const ViewPca pca = pvf.read_view(v, c);
    for (const auto* values : {&pca.mean, &pca.eigen})
      for (float x : *values)
        if (static_cast<float>(Imath::half(x)) != x) {
          half_exact = false;
          break;
        }
  }
  CompressedHeader header;
  header.info = pvf.info();
  header.components = c;
  header.storage = half_exact ? Storage::Half : Storage::Float;
  header.settings = std::string("{\"converted_from\":\"pvf\",\"library_version\":\"") + kVersion + "\"}";
  CompressedWriter writer(out, header);
  for (std::size_t v = 0; v < views; ++v) writer.write_view(v, pvf.read_view(v, c));
  (void)writer.commit();
}

}  // namespace vkbtf
