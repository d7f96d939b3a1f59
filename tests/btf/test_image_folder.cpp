// Image-folder BTFs: writer -> reader round trips (EXR exact, PNG within 8-bit quantisation), both
// name spellings, and every kind of broken folder giving an error that names the file.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

#include "btf/image_folder.hpp"
#include "core/error.hpp"
#include "io/image_io.hpp"
#include "io/srgb.hpp"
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

// A small BTF whose every value differs: depends on view, light, texel and channel.
float value(std::size_t v, std::size_t l, int x, int y, int c) {
  return 0.01f + 0.9f * static_cast<float>(std::fmod(0.137 * v + 0.291 * l + 0.053 * x + 0.071 * y + 0.31 * c, 1.0));
}

BtfInfo small_info(int w, int h, DirectionSet views, DirectionSet lights) {
  BtfInfo info;
  info.width = w;
  info.height = h;
  info.views = std::move(views);
  info.lights = std::move(lights);
  return info;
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

void write_folder(const fs::path& dir, const BtfInfo& info, ImageFolderFormat f) {
  ImageFolderWriter w(dir, info, f);
  for (std::size_t v = info.views.size(); v-- > 0;) w.write_view(v, view_images(info, v));  // any order
  std::ofstream(w.staging_folder() / "generator.json") << "{}";  // a sidecar: ignored by the reader
  CHECK(w.staging_folder() != dir);
  w.finish();
  CHECK(fs::is_regular_file(dir / "generator.json"));
}

}  // namespace

TEST_CASE("image folder: EXR writer -> reader is exact, with the names of docs/input-formats.md", "[btf][folder]") {
  test::ScratchDir dir("folderexr");
  const BtfInfo info = small_info(5, 4, test13(), test13());
  write_folder(dir / "btf", info, ImageFolderFormat::Exr32);
  CHECK(fs::is_regular_file(dir / "btf" / "tv030_pv060" / "tl000_pl000_tv030_pv060.exr"));
  CHECK(fs::is_regular_file(dir / "btf" / "tv000_pv000" / "tl060_pl300_tv000_pv000.exr"));
  ImageFolderSource src(dir / "btf");
  CHECK(src.concurrent_reads());  // files: may be read ahead on another thread
  REQUIRE(src.info().width == 5);
  REQUIRE(src.info().height == 4);
  CHECK(src.info().views == test13());
  CHECK(src.info().lights == test13());
  CHECK(src.info().views.name() == "test13");
  for (std::size_t v = 0; v < 13; ++v) {
    const auto got = src.read_view(v);
    const auto want = view_images(info, v);
    REQUIRE(got.size() == 13);
    for (std::size_t l = 0; l < 13; ++l)
      CHECK(std::memcmp(got[l].rgb.data(), want[l].rgb.data(), want[l].rgb.size() * sizeof(float)) == 0);
  }
  const Image one = src.read_image(7, 3);
  CHECK(std::memcmp(one.rgb.data(), view_images(info, 7)[3].rgb.data(), one.rgb.size() * sizeof(float)) == 0);
}

TEST_CASE("image folder: PNG 8/16-bit round trips within quantisation, a rewrite replaces the folder",
          "[btf][folder]") {
  test::ScratchDir dir("folderpng");
  const BtfInfo info = small_info(4, 3, test13(), test13());
  for (auto [format, step] :
       {std::pair{ImageFolderFormat::Png8, 255.0f}, std::pair{ImageFolderFormat::Png16, 65535.0f}}) {
    fs::create_directories(dir / "btf" / "stale");
    write_folder(dir / "btf", info, format);
    CHECK(!fs::exists(dir / "btf" / "stale"));
    ImageFolderSource src(dir / "btf");
    for (std::size_t v = 0; v < 13; v += 4) {
      const auto got = src.read_view(v);
      const auto want = view_images(info, v);
      for (std::size_t l = 0; l < 13; ++l)
        for (std::size_t i = 0; i < want[l].rgb.size(); ++i)
          CHECK(std::fabs(linear_to_srgb(got[l].rgb[i]) - linear_to_srgb(want[l].rgb[i])) <= 0.5f / step + 1e-6f);
    }
  }
}

TEST_CASE("image folder: flat underscore+prefix spelling and per-view space spelling both read", "[btf][folder]") {
  test::ScratchDir dir("folderspell");
  // Views and lights: θ 0 and (θ 15, φ 0), (θ 15, φ 120).
  const DirectionSet dirs("three", {{0, 0}, {15, 0}, {15, 120}});
  const BtfInfo info = small_info(2, 2, dirs, dirs);
  fs::create_directories(dir / "flat");
  fs::create_directories(dir / "perview");
  int index = 0;
  for (std::size_t v = 0; v < 3; ++v) {
    const auto imgs = view_images(info, v);
    const std::string vf = ImageFolderWriter::view_folder_name(dirs[v]);
    fs::create_directories(dir / "perview" / vf);
    for (std::size_t l = 0; l < 3; ++l) {
      char flat[128], spaced[128];
      const auto t = [](double d) { return static_cast<int>(d); };
      std::snprintf(flat, sizeof flat, "WoolPKNT256_%05d_tl%03d_pl%03d_tv%03d_pv%03d.exr", index, t(dirs[l].theta_deg),
                    t(dirs[l].phi_deg), t(dirs[v].theta_deg), t(dirs[v].phi_deg));
      std::snprintf(spaced, sizeof spaced, "%05d tl%03d pl%03d tv%03d pv%03d.exr", index, t(dirs[l].theta_deg),
                    t(dirs[l].phi_deg), t(dirs[v].theta_deg), t(dirs[v].phi_deg));
      write_exr(dir / "flat" / flat, imgs[l]);
      write_exr(dir / "perview" / vf / spaced, imgs[l]);
      ++index;
    }
  }
  std::ofstream(dir / "flat" / "generator.json") << "{}";
  write_png(dir / "flat" / "contact_sheet.png", Image(3, 3, 0.5f), 8, 1);
  write_png(dir / "perview" / "contact_sheet.png", Image(3, 3, 0.5f), 8, 1);
  for (const char* name : {"flat", "perview"}) {
    ImageFolderSource src(dir / name);
    CHECK(src.info().views == dirs);
    CHECK(src.info().lights == dirs);
    for (std::size_t v = 0; v < 3; ++v) {
      const auto got = src.read_view(v);
      const auto want = view_images(info, v);
      for (std::size_t l = 0; l < 3; ++l) CHECK(got[l].rgb == want[l].rgb);
    }
  }
}

TEST_CASE("image folder: missing, duplicate, wrong-size, corrupt and NaN images are clear errors", "[btf][folder]") {
  test::ScratchDir dir("folderbad");
  const BtfInfo info = small_info(4, 4, test13(), test13());
  const fs::path good = dir / "good";
  write_folder(good, info, ImageFolderFormat::Png8);

  auto fresh = [&](const std::string& name) {
    const fs::path p = dir / name;
    fs::copy(good, p, fs::copy_options::recursive);
    return p;
  };
  auto read_all = [](const fs::path& p) {
    ImageFolderSource src(p);
    for (std::size_t v = 0; v < src.info().views.size(); ++v) (void)src.read_view(v);
  };

  const fs::path missing = fresh("missing");
  fs::remove(missing / "tv030_pv060" / "tl000_pl000_tv030_pv060.png");
  CHECK(error_of([&] { read_all(missing); }) ==
        missing.string() + ": missing image for view (θ 30, φ 60) light (θ 0, φ 0)");

  const fs::path dup = fresh("dup");
  fs::copy_file(dup / "tv030_pv060" / "tl000_pl000_tv030_pv060.png",
                dup / "tv030_pv060" / "copy tl000 pl000 tv030 pv060.png");
  CHECK(error_of([&] { read_all(dup); }).find(dup.string() + ": two images for view (θ 30, φ 60) light (θ 0, φ 0)") ==
        0);

  const fs::path size = fresh("size");
  const fs::path odd = size / "tv060_pv120" / "tl030_pl000_tv060_pv120.png";
  write_png(odd, Image(3, 4, 0.2f), 8, 1);
  CHECK(error_of([&] { read_all(size); }) == odd.string() + ": is 3x4, expected 4x4");

  const fs::path corrupt = fresh("corrupt");
  const fs::path cut = corrupt / "tv060_pv000" / "tl060_pl060_tv060_pv000.png";
  const auto bytes = test::read_bytes(cut);
  test::write_bytes(cut, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2)});
  CHECK(error_of([&] { read_all(corrupt); }).find(cut.string() + ": corrupt PNG") == 0);

  const fs::path nan = dir / "nan";
  write_folder(nan, info, ImageFolderFormat::Exr32);
  Image bad(4, 4, 0.3f);
  bad.at(1, 2)[0] = std::nanf("");
  const fs::path nan_file = nan / "tv030_pv000" / "tl030_pl120_tv030_pv000.exr";
  write_exr(nan_file, bad);
  CHECK(error_of([&] { read_all(nan); }) == nan_file.string() + ": contains NaN/Inf at (1,2)");

  fs::create_directories(dir / "empty");
  std::ofstream(dir / "empty" / "notes.txt") << "x";
  CHECK(error_of([&] { ImageFolderSource s(dir / "empty"); }).find((dir / "empty").string() + ": no images named") ==
        0);
  CHECK(error_of([&] { ImageFolderSource s(dir / "nothere"); }) == (dir / "nothere").string() + ": no such folder");
}

TEST_CASE("image folder writer: refuses non-integer angles, incomplete BTFs leave nothing behind", "[btf][folder]") {
  test::ScratchDir dir("folderwriter");
  CHECK(error_of([&] {
          ImageFolderWriter w(dir / "u", small_info(2, 2, ubo151(), test13()), ImageFolderFormat::Png8);
        }).find("non-integer angles") != std::string::npos);
  const BtfInfo info = small_info(2, 2, test13(), test13());
  {
    ImageFolderWriter w(dir / "part", info, ImageFolderFormat::Png8);
    w.write_view(0, view_images(info, 0));
    CHECK(error_of([&] { w.finish(); }).find("view 1 (θ 30, φ 0) was never written") != std::string::npos);
    CHECK(error_of([&] { w.write_view(2, std::vector<Image>(13, Image(3, 2))); }).find("is 3x2, expected 2x2") !=
          std::string::npos);
    auto bad = view_images(info, 3);
    bad[5].at(1, 1)[2] = INFINITY;
    CHECK(error_of([&] { w.write_view(3, bad); }) == (dir / "part").string() + ": view 3 light 5 has NaN/Inf at (1,1)");
  }
  CHECK(!fs::exists(dir / "part"));
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 0);
}
