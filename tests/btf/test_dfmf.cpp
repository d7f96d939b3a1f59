// DfmfWriter -> DfmfSource round trips are bit-exact (test13 and ubo151 directions, both layouts of
// the lossless factorisation), and an unfinished writer leaves nothing behind.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>

#include "btf/dfmf.hpp"
#include "btf/open_btf.hpp"
#include "core/error.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;

namespace {

// Distinct, irregular floats, some negative (linear HDR values are not clamped).
float value(std::size_t v, std::size_t l, int x, int y, int c) {
  std::uint32_t h =
      static_cast<std::uint32_t>(v * 73856093u ^ l * 19349663u ^ static_cast<std::uint32_t>(x) * 83492791u ^
                                 static_cast<std::uint32_t>(y) * 2654435761u ^ static_cast<std::uint32_t>(c) * 97u);
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h % 100000) / 16384.0f - 1.0f + 1.0f / 3.0f;
}

std::vector<Image> view_images(const BtfInfo& info, std::size_t v) {
  std::vector<Image> imgs;
  for (std::size_t l = 0; l < info.lights.size(); ++l) {
    Image img(info.width, info.height);
    for (int y = 0; y < info.height; ++y)
      for (int x = 0; x < info.width; ++x)
        for (int c = 0; c < 3; ++c) img.at(x, y)[c] = value(v, l, x, y, c);
    imgs.push_back(std::move(img));
  }
  return imgs;
}

void round_trip(const fs::path& p, int w, int h, const DirectionSet& views, const DirectionSet& lights) {
  BtfInfo info;
  info.width = w;
  info.height = h;
  info.views = views;
  info.lights = lights;
  {
    DfmfWriter writer(p, info);
    for (std::size_t v = views.size(); v-- > 0;) writer.write_view(v, view_images(info, v));
    writer.finish();
  }
  DfmfSource src(p);
  CHECK(src.concurrent_reads());  // a file: may be read ahead on another thread
  CHECK(src.info().width == w);
  CHECK(src.info().height == h);
  CHECK(src.info().views == views);
  CHECK(src.info().lights == lights);
  CHECK(src.info().views.name() == views.name());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const auto got = src.read_view(v);
    const auto want = view_images(info, v);
    REQUIRE(got.size() == want.size());
    std::size_t differing = 0;
    for (std::size_t l = 0; l < want.size(); ++l)
      differing += std::memcmp(got[l].rgb.data(), want[l].rgb.data(), want[l].rgb.size() * sizeof(float)) != 0;
    CHECK(differing == 0);
  }
  const std::size_t v = views.size() / 2, l = lights.size() - 1;
  const Image one = src.read_image(v, l);
  CHECK(std::memcmp(one.rgb.data(), view_images(info, v)[l].rgb.data(), one.rgb.size() * sizeof(float)) == 0);
}

}  // namespace

TEST_CASE("dfmf: writer -> reader is bit-exact for test13 (U-identity and SxV-identity layouts)", "[btf][dfmf]") {
  test::ScratchDir dir("dfmfrt");
  round_trip(dir / "wide.btf", 16, 16, test13(), test13());   // 169 rows <= 256 texels: U = I
  round_trip(dir / "small.btf", 5, 3, test13(), test13());    // 15 texels < 169 rows: SxV = I
  round_trip(dir / "mixed.btf", 13, 13, test13(), test13());  // equal sides
}

TEST_CASE("dfmf: writer -> reader is bit-exact for ubo151 directions at 4x4 texels", "[btf][dfmf]") {
  test::ScratchDir dir("dfmfubo");
  round_trip(dir / "ubo.btf", 4, 4, ubo151(), ubo151());
  const auto src = open_btf(dir / "ubo.btf");
  CHECK(src->info().views.name() == "ubo151");
  CHECK(src->info().image_count() == 151u * 151u);
}

TEST_CASE("dfmf writer: incomplete or bad input leaves no file", "[btf][dfmf]") {
  test::ScratchDir dir("dfmfwbad");
  BtfInfo info;
  info.width = 3;
  info.height = 2;
  info.views = test13();
  info.lights = test13();
  auto error_of = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  {
    DfmfWriter w(dir / "a.btf", info);
    w.write_view(0, view_images(info, 0));
    CHECK(error_of([&] { w.finish(); }).find("view 1 (θ 30, φ 0) was never written") != std::string::npos);
    auto bad = view_images(info, 1);
    bad[4].at(2, 1)[0] = NAN;
    CHECK(error_of([&] { w.write_view(1, bad); }) ==
          (dir / "a.btf").string() + ": view 1 light 4 has NaN/Inf at (2,1)");
    CHECK(error_of([&] { w.write_view(1, std::vector<Image>(13, Image(2, 2))); }).find("is 2x2, expected 3x2") !=
          std::string::npos);
  }
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 0);
}
