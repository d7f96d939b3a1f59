// DFMF reader against a hand-made file (built byte by byte here, not by DfmfWriter): colour model
// 11 with 2 components, half/float/double scalars, values computed by hand, row orientation pinned;
// then every kind of broken file.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "btf/dfmf.hpp"
#include "btf/open_btf.hpp"
#include "core/error.hpp"
#include "dfmf_builder.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

constexpr float kPi = 3.14159265358979f;

// One view (θ 0); lights (θ 0) and (θ 60°, φ −90°, stored negative). 2 × 2 texels. Per channel
// k = 2; file texel column col = y_file · 2 + x.
test::DfmfSpec hand_spec() {
  test::DfmfSpec d;
  d.views = {0.0f, 0.0f};
  d.lights = {0.0f, 0.0f, 60.0f * kPi / 180.0f, -90.0f * kPi / 180.0f};
  d.rgb_scale[0] = 2.0f, d.rgb_scale[1] = 1.0f, d.rgb_scale[2] = 0.5f;
  test::DfmfChannelSpec y, u, v;
  y.scalar = 4, u.scalar = 2, v.scalar = 8;
  y.s = u.s = v.s = {7.0, 3.0};  // S is informational: it is already inside SxV
  y.u = {1, 0, /**/ 0.5, 0.25};
  y.sxv = {0, 0, /**/ 1, 0, /**/ 0, 1, /**/ 2, 1};
  u.u = {1, 0, /**/ 0, 1};
  u.sxv = {0, 0, /**/ 0.5, 0, /**/ 0, 0.25, /**/ 0.125, 0.5};
  v.u = {0, 1, /**/ 1, 1};
  v.sxv = {0, 0, /**/ 0, -0.25, /**/ 0.5, 0, /**/ 0.25, 0.25};
  d.channels = {y, u, v};
  return d;
}

// The channel values c = Σ_k U[l][k] · SxV[col][k], worked out by hand from hand_spec(), by image
// texel: file column 0 (x 0, file row 0) is the image's bottom-left texel (0, 1).
struct C {
  double c0, c1, c2;
};
// [light][image y][image x]
const C kHand[2][2][2] = {
    {{{0, 0, 0}, {2, 0.125, 0.25}}, {{0, 0, 0}, {1, 0.5, -0.25}}},
    {{{0.25, 0.25, 0.5}, {1.25, 0.5, 0.5}}, {{0, 0, 0}, {0.5, 0, -0.25}}},
};

// Colour model 11 (docs/input-formats.md), then rgb_scale (2, 1, 0.5).
void expected_rgb(const C& c, double out[3]) {
  const double y = std::exp(c.c0) - 1e-5, u = c.c1 * (y + 1e-5), v = c.c2 * (y + 1e-5);
  out[0] = 2.0 * (y + 1.13983 * v);
  out[1] = 1.0 * (y - 0.39465 * u - 0.5806 * v);
  out[2] = 0.5 * (y + 2.03211 * u);
}

}  // namespace

TEST_CASE("dfmf: hand-made colour model 11 file decodes to the hand-computed values, rows bottom-up", "[btf][dfmf]") {
  test::ScratchDir dir("dfmfhand");
  const fs::path p = dir / "hand.btf";
  test::write_bytes(p, test::build_dfmf(hand_spec()));
  DfmfSource src(p);
  const BtfInfo& info = src.info();
  CHECK(info.width == 2);
  CHECK(info.height == 2);
  REQUIRE(info.views.size() == 1);
  REQUIRE(info.lights.size() == 2);
  CHECK(info.lights[1].theta_deg == Approx(60.0));
  CHECK(info.lights[1].phi_deg == Approx(270.0));  // −90° normalised
  CHECK(src.header().signature == "!DFMF08FCR");
  CHECK(src.header().color_model == 11);
  CHECK(src.header().channel_scalar_size == std::vector<int>{4, 2, 8});
  const auto imgs = src.read_view(0);
  REQUIRE(imgs.size() == 2);
  for (int l = 0; l < 2; ++l)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        double want[3];
        expected_rgb(kHand[l][y][x], want);
        for (int c = 0; c < 3; ++c)
          CHECK(imgs[static_cast<std::size_t>(l)].at(x, y)[c] == Approx(want[c]).epsilon(1e-6));
      }
  // Two texels worked through by hand: light 0, image (1,1) = file column 1, c = (1, 0.5, −0.25):
  // Y = e − 1e-5, U = e/2, V = −e/4 -> scaled RGB (3.887354, 2.576445, 2.740098); light 1, image
  // (0,0) = file column 2, c = (0.25, 0.25, 0.5) -> (4.031602, 0.784578, 0.968168).
  CHECK(imgs[0].at(1, 1)[0] == Approx(3.887354).epsilon(1e-6));
  CHECK(imgs[0].at(1, 1)[1] == Approx(2.576445).epsilon(1e-6));
  CHECK(imgs[0].at(1, 1)[2] == Approx(2.740098).epsilon(1e-6));
  CHECK(imgs[1].at(0, 0)[0] == Approx(4.031602).epsilon(1e-6));
  CHECK(imgs[1].at(0, 0)[1] == Approx(0.784578).epsilon(1e-6));
  CHECK(imgs[1].at(0, 0)[2] == Approx(0.968168).epsilon(1e-6));
  // Orientation, spelled out: the file's first texel (all channels 0) is the bottom-left texel:
  // Y = 1 − 1e-5, U = V = 0, so R = 2Y, G = Y, B = Y/2. The top-left one is different.
  CHECK(imgs[1].at(0, 1)[1] == Approx(1.0 - 1e-5).epsilon(1e-7));
  CHECK(imgs[1].at(0, 0)[1] != Approx(1.0 - 1e-5).epsilon(1e-3));

  // cosine_flag: values exclude cos θ_light; the reader multiplies it back (cos 60° = 1/2).
  auto spec = hand_spec();
  spec.cosine_flag = 1;
  test::write_bytes(dir / "cos.btf", test::build_dfmf(spec));
  DfmfSource cos_src(dir / "cos.btf");
  const auto cos_imgs = cos_src.read_view(0);
  for (std::size_t i = 0; i < imgs[0].rgb.size(); ++i) {
    CHECK(cos_imgs[0].rgb[i] == imgs[0].rgb[i]);
    CHECK(cos_imgs[1].rgb[i] == Approx(0.5 * imgs[1].rgb[i]).epsilon(1e-6));
  }

  // Colour model 0: the channels are R, G, B directly (times rgb_scale); version 1, no rotations.
  spec = hand_spec();
  spec.color_model = 0;
  spec.version = 1;
  spec.signature = "!DFMF08FC";
  test::write_bytes(dir / "rgb.btf", test::build_dfmf(spec));
  const auto rgb = DfmfSource(dir / "rgb.btf").read_view(0);
  for (int l = 0; l < 2; ++l)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        const C& c = kHand[l][y][x];
        const float* px = rgb[static_cast<std::size_t>(l)].at(x, y);
        CHECK(px[0] == static_cast<float>(2 * c.c0));
        CHECK(px[1] == static_cast<float>(c.c1));
        CHECK(px[2] == static_cast<float>(0.5 * c.c2));
      }
}

TEST_CASE("dfmf: a file cut at any offset is a clear error naming it", "[btf][dfmf]") {
  test::ScratchDir dir("dfmfcut");
  const auto bytes = test::build_dfmf(hand_spec());
  const fs::path p = dir / "cut.btf";
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    test::write_bytes(p, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n)});
    const std::string e = error_of([&] {
      DfmfSource s(p);
      (void)s.read_view(0);
    });
    INFO("cut at " << n << ": " << e);
    CHECK(e.rfind(p.string() + ": ", 0) == 0);
  }
  auto longer = bytes;
  longer.push_back(0);
  test::write_bytes(p, longer);
  CHECK(error_of([&] { DfmfSource s(p); }) == p.string() + ": 1 unexpected bytes after the last channel");
}

TEST_CASE("dfmf: signatures, absurd sizes, wrong counts, NaN: each a clear error", "[btf][dfmf]") {
  test::ScratchDir dir("dfmfbad");
  auto error_for = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
    const fs::path p = dir / name;
    test::write_bytes(p, bytes);
    std::string e = error_of([&] {
      DfmfSource s(p);
      (void)s.read_view(0);
    });
    INFO(e);
    CHECK(e.rfind(p.string() + ": ", 0) == 0);
    return e.substr(std::min(e.size(), p.string().size() + 2));
  };
  auto spec = hand_spec();
  spec.signature = "!XYZ12345";
  CHECK(error_for("sig.btf", test::build_dfmf(spec)) == "unknown signature '!XYZ12345' (not a Bonn DFMF .btf file)");
  spec.signature = "!PVF06FC";
  CHECK(error_for("pvf.btf", test::build_dfmf(spec)) == "is a PVF file (!PVF06FC), not DFMF");
  spec.signature = "!PVF06FCR";
  CHECK(error_for("pvfr.btf", test::build_dfmf(spec)) == "is a PVF file (!PVF06FCR), not DFMF");
  spec.signature = "!BDIF06R2!";
  CHECK(error_for("bdi.btf", test::build_dfmf(spec)) == "is an uncompressed BDI file (!BDIF06R2!), not DFMF");

  spec = hand_spec();
  spec.width = spec.height = 31623;  // 10^9 texels: refused from the header, nothing allocated
  CHECK(error_for("huge.btf", test::build_dfmf(spec)) == "image size 31623x31623 is absurd (more than 2^28 texels)");
  spec.width = spec.height = 8192;  // within the limits, but the factors cannot fit in the file
  for (auto& c : spec.channels) c.cols = 8192 * 8192;
  CHECK(error_for("big.btf", test::build_dfmf(spec)).rfind("truncated: channel 0 declares", 0) == 0);

  spec = hand_spec();
  spec.channels[1].rows = 5;
  CHECK(error_for("rows.btf", test::build_dfmf(spec)).find("channel 1 declares 5 x 4, expected") == 0);
  spec = hand_spec();
  spec.channels[0].rows = 4, spec.channels[0].cols = 2;
  spec.width = 1;  // cols = 2 = rows: not transposed; mismatch
  spec.height = 2;
  CHECK(error_for("trans.btf", test::build_dfmf(spec)).find("channel 0 declares 4 x 2") == 0);
  spec = hand_spec();
  spec.width = 4, spec.height = 1;
  spec.channels[0].rows = 4, spec.channels[0].cols = 2;
  CHECK(error_for("trans2.btf", test::build_dfmf(spec)) ==
        "channel 0 stores its factors transposed (older layout, not supported)");
  spec = hand_spec();
  spec.color_model = 5;
  CHECK(error_for("model.btf", test::build_dfmf(spec)).find("colour model 5 is not supported") == 0);
  spec = hand_spec();
  spec.channels[2].scalar = 3;
  CHECK(error_for("scalar.btf", test::build_dfmf(spec)) == "channel 2: scalar size 3 is not 2, 4 or 8");
  spec = hand_spec();
  spec.channels[1].sxv[5] = NAN;
  CHECK(error_for("nan_sxv.btf", test::build_dfmf(spec)) == "channel 1: SxV contains NaN/Inf at texel (0,0)");
  spec = hand_spec();
  spec.channels[0].u[3] = INFINITY;
  CHECK(error_for("inf_u.btf", test::build_dfmf(spec)) == "channel 0: U contains NaN/Inf in row 1");
  spec = hand_spec();
  spec.channels[0].sxv[0] = 200;  // exp(200) overflows float
  CHECK(error_for("overflow.btf", test::build_dfmf(spec)) == "decodes to NaN/Inf at view 0 light 0 texel (0,1)");
  spec = hand_spec();
  spec.lights[0] = 2.0f;  // θ = 114.6°
  CHECK(error_for("theta.btf", test::build_dfmf(spec)).find("is outside [0, 90]") != std::string::npos);
  CHECK(error_of([&] { DfmfSource s(dir / "none.btf"); }) == (dir / "none.btf").string() + ": no such file");
}

TEST_CASE("open_btf: folders, DFMF files, other Bonn formats, unknown and missing paths", "[btf][dfmf]") {
  test::ScratchDir dir("openbtf");
  test::write_bytes(dir / "hand.btf", test::build_dfmf(hand_spec()));
  const auto src = open_btf(dir / "hand.btf");
  CHECK(src->info().lights.size() == 2);
  CHECK(dynamic_cast<DfmfSource*>(src.get()) != nullptr);
  auto spec = hand_spec();
  spec.signature = "!PVF06FC";
  test::write_bytes(dir / "a.pvf", test::build_dfmf(spec));
  CHECK(error_of([&] { (void)open_btf(dir / "a.pvf"); }) ==
        (dir / "a.pvf").string() + ": is a PVF file (!PVF06FC); reading it is not supported yet");
  test::write_bytes(dir / "legacy.pvf", {0x12, 0x98, 0x04, 0x00, 1, 2, 3});  // 301074 little-endian
  CHECK(error_of([&] { (void)open_btf(dir / "legacy.pvf"); }) ==
        (dir / "legacy.pvf").string() + ": is a legacy PVF file (301074); reading it is not supported yet");
  test::write_bytes(dir / "x.btf", {'h', 'e', 'l', 'l', 'o'});
  CHECK(error_of([&] {
          (void)open_btf(dir / "x.btf");
        }).find((dir / "x.btf").string() + ": unknown signature 'hello'") == 0);
  CHECK(error_of([&] { (void)open_btf(dir / "gone"); }) == (dir / "gone").string() + ": no such file or folder");
  fs::create_directories(dir / "folder");
  CHECK(error_of([&] { (void)open_btf(dir / "folder"); }).find((dir / "folder").string() + ": no images named") == 0);
}
