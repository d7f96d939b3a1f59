// Test helper: builds DFMF files byte by byte (independently of DfmfWriter), with every header
// field settable, for hand-computed fixtures and broken files.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <Imath/half.h>

namespace vkbtf::test {

struct DfmfChannelSpec {
  int scalar = 4;  // 2, 4 or 8
  std::uint32_t k = 2;
  std::vector<double> s, u, sxv;      // S[k], U[rows × k], SxV[cols × k], component fastest
  std::int64_t rows = -1, cols = -1;  // declared sizes; -1: the true ones
};

struct DfmfSpec {
  std::string signature = "!DFMF08FCR";
  std::uint32_t version = 2;
  std::uint32_t cosine_flag = 0;
  float rgb_scale[3] = {1, 1, 1};
  float ppmm = 0;             // pixels per mm (0: unknown)
  std::vector<float> views;   // θ, φ pairs in radians
  std::vector<float> lights;  // θ, φ pairs in radians
  std::uint32_t width = 2, height = 2;
  std::uint32_t rotations = 1;
  std::int32_t color_model = 11;
  std::vector<DfmfChannelSpec> channels;
};

class ByteWriter {
 public:
  std::vector<std::uint8_t> bytes;
  template <class T>
  void put(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void scalar(double v, int size) {
    if (size == 2) put(Imath::half(static_cast<float>(v)).bits());
    else if (size == 4) put(static_cast<float>(v));
    else put(v);
  }
};

inline std::vector<std::uint8_t> build_dfmf(const DfmfSpec& d) {
  ByteWriter w;
  w.bytes.assign(d.signature.begin(), d.signature.end());
  const std::uint32_t meta_size = 4 + 4 + 240 + 4 + 12 + (d.version > 1 ? 4 : 0);
  w.put(meta_size);
  w.put(d.version);
  for (int i = 0; i < 240; ++i) w.put(std::uint8_t{0});
  w.put(d.ppmm);
  for (float s : d.rgb_scale) w.put(s);
  if (d.version > 1) w.put(d.cosine_flag);
  w.put(static_cast<std::uint32_t>(d.views.size() / 2));
  for (std::size_t v = 0; v < d.views.size(); v += 2) {
    w.put(d.views[v]);
    w.put(d.views[v + 1]);
    w.put(static_cast<std::uint32_t>(d.lights.size() / 2));
    for (float a : d.lights) w.put(a);
  }
  w.put(d.width);
  w.put(d.height);
  if (d.signature.back() == 'R') {
    w.put(d.rotations);
    for (std::uint32_t r = 0; r < d.rotations; ++r)
      for (int i = 0; i < 9; ++i) w.put(i % 4 == 0 ? 1.0f : 0.0f);
  }
  w.put(static_cast<std::uint32_t>(2));  // nComponents
  w.put(d.color_model);
  for (int i = 0; i < 12; ++i) w.put(0.0f);  // colorMean, colorTransform
  const std::uint32_t rows = static_cast<std::uint32_t>(d.views.size() / 2 * d.lights.size() / 2);
  const std::uint32_t cols = d.width * d.height;
  for (const auto& c : d.channels) {
    w.put(static_cast<std::uint8_t>(c.scalar));
    w.put(c.k);
    w.put(c.rows < 0 ? rows : static_cast<std::uint32_t>(c.rows));
    w.put(c.cols < 0 ? cols : static_cast<std::uint32_t>(c.cols));
    for (double v : c.s) w.scalar(v, c.scalar);
    for (double v : c.u) w.scalar(v, c.scalar);
    for (double v : c.sxv) w.scalar(v, c.scalar);
  }
  return w.bytes;
}

}  // namespace vkbtf::test
