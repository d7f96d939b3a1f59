// Bonn PVF: lossless vkbtf → PVF → vkbtf, the byte layout of what is written, a hand-made file
// with known values (half and double scalars, rgb_scale, views with different k), bad files.
#include <catch2/catch.hpp>

#include <Imath/half.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "compress/compressed_file.hpp"
#include "compress/pvf.hpp"
#include "core/error.hpp"
#include "support.hpp"
#include "synthetic_btf.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::ScratchDir;
using vkbtf::test::SyntheticBtf;

namespace {

CompressOptions cpu_options(int c, Storage s) {
  CompressOptions o;
  o.components = c;
  o.storage = s;
  o.backend = gpu::ComputeBackend::Cpu;
  return o;
}

// Little-endian byte builder for hand-made files.
struct Bytes {
  std::vector<unsigned char> b;
  template <class T>
  Bytes& put(T v) {
    return raw(&v, sizeof v);
  }
  Bytes& text(const char* s, std::size_t n) { return raw(s, n); }
  Bytes& raw(const void* p, std::size_t n) {
    const std::size_t at = b.size();
    b.resize(at + n);
    std::memcpy(b.data() + at, p, n);
    return *this;
  }
};

}  // namespace

TEST_CASE("pvf: vkbtf -> PVF -> vkbtf is lossless", "[compress]") {
  ScratchDir dir("pvf");
  SyntheticBtf btf;
  for (Storage storage : {Storage::Half, Storage::Float}) {
    INFO("storage " << to_string(storage));
    const fs::path a = dir / "a.exr", pvf = dir / "a.btf", b = dir / "b.exr";
    (void)compress_btf_to_file(btf, cpu_options(4, storage), a);
    convert_compressed_to_pvf(a, pvf);
    CHECK(is_pvf_file(pvf));
    CHECK_FALSE(is_pvf_file(a));
    convert_pvf_to_compressed(pvf, b);
    const CompressedBtf fa(a), fb(b);
    CHECK(fb.storage() == storage);
    CHECK(fb.components() == 4);
    REQUIRE(fb.info().views.size() == fa.info().views.size());
    REQUIRE(fb.info().lights.size() == fa.info().lights.size());
    for (std::size_t i = 0; i < fa.info().lights.size(); ++i) {  // exact after snapping to 0.001°
      CHECK(fb.info().lights[i].theta_deg == fa.info().lights[i].theta_deg);
      CHECK(fb.info().lights[i].phi_deg == fa.info().lights[i].phi_deg);
    }
    CHECK(fb.weights() == fa.weights());
    for (std::size_t v = 0; v < fa.info().views.size(); ++v) {
      const ViewPca pa = fa.read_view_pca(v), pb = fb.read_view_pca(v);
      CHECK(pb.mean == pa.mean);
      CHECK(pb.eigen == pa.eigen);
      CHECK(pb.dropped == pa.dropped);
      for (int k = 0; k < 4; ++k) CHECK(pb.eigenvalues[k] == pa.eigenvalues[k]);
      CHECK(fb.reconstruct(v, 7).rgb == fa.reconstruct(v, 7).rgb);
    }
  }
}

TEST_CASE("pvf: the written file has the documented byte layout", "[compress]") {
  ScratchDir dir("pvf-layout");
  SyntheticBtf btf;
  const fs::path a = dir / "a.exr", pvf = dir / "a.btf";
  (void)compress_btf_to_file(btf, cpu_options(2, Storage::Float), a);
  convert_compressed_to_pvf(a, pvf);
  const auto bytes = vkbtf::test::read_bytes(pvf);
  REQUIRE(std::memcmp(bytes.data(), "!PVF06FC", 8) == 0);
  std::uint32_t meta = 0, version = 0;
  std::memcpy(&meta, bytes.data() + 8, 4);
  std::memcpy(&version, bytes.data() + 12, 4);
  CHECK(meta == 4 + 4 + 240 + 4 + 12 + 4 + 4 + 4 + 3 * 5);
  CHECK(version == 4);
  const std::size_t v = 3, l = 13, dim = 16 * 12 * 3, k = 2;
  const std::size_t directions = 4 + v * (8 + 4 + l * 8);
  const std::size_t record = 1 + 12 + 4 * (k + dim + dim * k + l * k);
  CHECK(bytes.size() == 8 + meta + directions + 8 + 8 + v * record);
  std::uint32_t width = 0;
  std::memcpy(&width, bytes.data() + 8 + meta + directions, 4);
  CHECK(width == 16);
}

TEST_CASE("pvf: a hand-made file decodes to its known values", "[compress]") {
  ScratchDir dir("pvf-hand");
  // 2 × 1 texels, 3 lights, 2 views; view 0 in half with k = 2, view 1 in double with k = 1.
  // rgb_scale (1, 2, 1) doubles the green channel of the mean and eigen-textures.
  const float pi = std::numbers::pi_v<float>;
  Bytes f;
  f.text("!PVF06FC", 8);
  f.put(std::uint32_t{4 + 4 + 240 + 4 + 12 + 4}).put(std::uint32_t{2});
  std::vector<char> texts(240, 0);
  f.text(texts.data(), texts.size()).put(0.0f).put(1.0f).put(2.0f).put(1.0f).put(std::uint32_t{0});
  f.put(std::uint32_t{2});
  for (float view_theta : {0.0f, pi / 6}) {
    f.put(view_theta).put(0.0f).put(std::uint32_t{3});
    f.put(0.0f).put(0.0f).put(pi / 4).put(0.0f).put(pi / 4).put(pi);  // lights (0,0), (45,0), (45,180)
  }
  f.put(std::uint32_t{2}).put(std::uint32_t{1});  // width, height
  f.put(std::uint32_t{2}).put(std::uint32_t{2});  // components in file, view slots
  const float mean[6] = {1, 2, 3, 4, 5, 6};
  const float basis0[6][2] = {{1, 0}, {0, 1}, {0.5f, 0}, {0, 0.5f}, {0.25f, 0.25f}, {0, 0}};
  const float weights0[3][2] = {{1, -1}, {0.5f, 2}, {-1.5f, -1}};
  f.put(std::uint8_t{2}).put(std::uint32_t{2}).put(std::uint32_t{3}).put(std::uint32_t{6});
  for (float x : {4.0f, 5.0f}) f.put(Imath::half(x).bits());  // eigenvalues (recomputed: Σ W² = 3.5, 6)
  for (float x : mean) f.put(Imath::half(x).bits());
  for (auto& row : basis0)
    for (float x : row) f.put(Imath::half(x).bits());
  for (auto& row : weights0)
    for (float x : row) f.put(Imath::half(x).bits());
  f.put(std::uint8_t{8}).put(std::uint32_t{1}).put(std::uint32_t{3}).put(std::uint32_t{6});
  f.put(3.0);  // Σ W² = 0.25 + 0.25 + 4 = 4.5: the file's 3 disagrees, so 4.5 is used
  for (float x : mean) f.put(double(x) * 10);
  for (int d = 0; d < 6; ++d) f.put(d == 1 ? 1.0 : 0.0);
  for (double w : {0.5, -0.5, 2.0}) f.put(w);
  const fs::path path = dir / "hand.btf";
  vkbtf::test::write_bytes(path, f.b);

  const PvfReader pvf(path);
  CHECK(pvf.info().width == 2);
  CHECK(pvf.info().height == 1);
  CHECK(pvf.info().lights[1].theta_deg == 45.0);
  CHECK(pvf.info().lights[2].phi_deg == 180.0);
  CHECK(pvf.info().views[1].theta_deg == 30.0);
  CHECK(pvf.components(0) == 2);
  CHECK(pvf.components(1) == 1);
  CHECK(pvf.scalar_size(1) == 8);
  const ViewPca v0 = pvf.read_view(0, 2), v1 = pvf.read_view(1, 2);
  CHECK(v0.eigenvalues[0] == 3.5);  // 4 disagrees with Σ W² = 1 + 0.25 + 2.25
  CHECK(v0.eigenvalues[1] == 6.0);
  CHECK(v1.eigenvalues[0] == 4.5);
  CHECK(v1.dropped == 1);
  // Image under light l: mean + Σ_k W(l,k) C(:,k), green scaled by 2.
  for (int l = 0; l < 3; ++l) {
    const Image im = v0.reconstruct(l);
    for (int d = 0; d < 6; ++d) {
      const float scale = d % 3 == 1 ? 2.0f : 1.0f;
      CHECK(im.rgb[d] == Approx(scale * (mean[d] + weights0[l][0] * basis0[d][0] + weights0[l][1] * basis0[d][1])));
    }
  }
  CHECK(v1.reconstruct(2).rgb[1] == Approx(2.0f * (20.0f + 2.0f * 1.0f)));
  // Converted to a vkbtf file it decompresses to the same images.
  convert_pvf_to_compressed(path, dir / "hand.exr");
  const CompressedBtf c(dir / "hand.exr");
  CHECK(c.components() == 2);
  CHECK(c.reconstruct(0, 1).rgb == v0.reconstruct(1).rgb);
  CHECK(c.reconstruct(1, 2).rgb == v1.reconstruct(2).rgb);
  CHECK(c.dropped(1) == 1);

  // Bad files: each a clear error naming the file.
  const fs::path bad = dir / "bad.btf";
  auto expect = [&](std::vector<unsigned char> b, const std::string& phrase) {
    vkbtf::test::write_bytes(bad, b);
    INFO(phrase);
    CHECK_THROWS_WITH(PvfReader(bad), Catch::StartsWith(bad.string() + ": ") && Catch::Contains(phrase));
  };
  for (std::size_t cut : {std::size_t{5}, std::size_t{100}, f.b.size() / 2, f.b.size() - 1})
    expect(std::vector<unsigned char>(f.b.begin(), f.b.begin() + static_cast<std::ptrdiff_t>(cut)), "truncated");
  auto b = f.b;
  b[1] = 'X';
  expect(b, "not a PVF file");
  Bytes legacy;
  legacy.put(std::uint32_t{301074}).put(std::uint32_t{0});
  expect(legacy.b, "legacy PVF");
  b = f.b;
  b.push_back(0);
  expect(b, "unexpected bytes");
}
