// The compressed file: round trip of every array and attribute, decompression as a dataset,
// the report's figures against brute force, corrupt and truncated files, failed writes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "compress/report.hpp"
#include "core/error.hpp"
#include "support.hpp"
#include "synthetic_btf.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::ScratchDir;
using vkbtf::test::SyntheticBtf;
using vkbtf::test::SyntheticOptions;

namespace {

CompressOptions cpu_options(int c, Storage s) {
  CompressOptions o;
  o.components = c;
  o.storage = s;
  o.backend = gpu::ComputeBackend::Cpu;
  return o;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Opens the file and reads everything in it; a vkbtf::Error must name the file.
void open_and_read_all(const fs::path& p) {
  CompressedBtf f(p);
  for (std::size_t v = 0; v < f.info().views.size(); ++v) (void)f.reconstruct(v, 0);
}

std::size_t find_bytes(const std::vector<unsigned char>& hay, const std::string& needle) {
  const auto it = std::search(hay.begin(), hay.end(), needle.begin(), needle.end());
  REQUIRE(it != hay.end());
  return static_cast<std::size_t>(it - hay.begin());
}

}  // namespace

TEST_CASE("compressed file: write then read gives identical arrays and attributes", "[compress]") {
  ScratchDir dir("cfile");
  SyntheticOptions so;
  so.lights = make_ring_set("ring25", {{0, 1}, {20, 8}, {47.5, 8, 7.5}, {71.25, 8, 3.3}});
  so.width = 10;
  so.height = 7;
  SyntheticBtf btf(so);
  for (Storage storage : {Storage::Half, Storage::Float}) {
    INFO("storage " << to_string(storage));
    CompressOptions o = cpu_options(4, storage);
    o.verify = true;  // the report's errors are then measured from what is stored, as checked below
    const fs::path out = dir / ("rt-" + to_string(storage) + ".exr");
    const CompressReport report = compress_btf_to_file(btf, o, out);
    CHECK(report.file_bytes == fs::file_size(out));

    CompressedBtf f(out);
    CHECK(f.format_version() == kCompressedFormatVersion);
    CHECK(f.components() == 4);
    CHECK(f.storage() == storage);
    CHECK(f.info().width == 10);
    CHECK(f.info().height == 7);
    CHECK(f.info().source == btf.info().source);
    CHECK(f.info().views == btf.info().views);
    for (std::size_t i = 0; i < btf.info().lights.size(); ++i) {  // exact: angles written with 17 digits
      CHECK(f.info().lights[i].theta_deg == btf.info().lights[i].theta_deg);
      CHECK(f.info().lights[i].phi_deg == btf.info().lights[i].phi_deg);
    }
    CHECK(f.header().settings.find("\"components\":4") != std::string::npos);
    CHECK(f.relative_error() == Approx(report.relative_error).epsilon(1e-5));

    CompressedBtfSource decompressed(out);
    CHECK(decompressed.concurrent_reads());
    double sum_rmse = 0, max_rmse = 0;
    for (std::size_t v = 0; v < btf.info().views.size(); ++v) {
      const std::vector<Image> images = btf.read_view(v);
      const ViewPca direct = pca_view(images, o, "synthetic");
      const ViewPca stored = f.read_view_pca(v);
      CHECK(stored.mean == direct.mean);
      CHECK(stored.eigen == direct.eigen);
      CHECK(stored.weights == direct.weights);
      CHECK(stored.dropped == direct.dropped);
      for (std::size_t j = 0; j < direct.eigenvalues.size(); ++j)
        CHECK(stored.eigenvalues[j] == static_cast<float>(direct.eigenvalues[j]));
      CHECK(f.weight(v, 3, 2) == direct.weights[3 * 4 + 2]);
      const std::vector<Image> rec = decompressed.read_view(v);
      REQUIRE(rec.size() == images.size());
      for (std::size_t l = 0; l < images.size(); ++l) {
        CHECK(rec[l].rgb == direct.reconstruct(static_cast<int>(l)).rgb);
        double sq = 0;
        for (std::size_t i = 0; i < images[l].rgb.size(); ++i)
          sq += std::pow(double(images[l].rgb[i]) - rec[l].rgb[i], 2);
        const double rmse = std::sqrt(sq / static_cast<double>(images[l].rgb.size()));
        sum_rmse += rmse;
        max_rmse = std::max(max_rmse, rmse);
      }
      CHECK(decompressed.read_image(v, 5).rgb == rec[5].rgb);
    }
    // The report's per-image figures equal brute force over the decompressed file.
    const double images = static_cast<double>(btf.info().image_count());
    CHECK(report.rmse_linear_mean == Approx(sum_rmse / images).epsilon(1e-9));
    CHECK(report.rmse_linear_max == Approx(max_rmse).epsilon(1e-9));
    CHECK_THROWS_AS(f.read_view(btf.info().views.size()), Error);
    CHECK(is_compressed_file(out));
    const std::string summary = f.summary_text();
    CHECK(summary.find("10 x 7 texels, 3 views") != std::string::npos);
    CHECK(summary.find("components  4, storage " + to_string(storage)) != std::string::npos);
    CHECK(f.summary_json().find("\"relative_error\": ") != std::string::npos);
  }
}

TEST_CASE("compressed file: truncated and corrupt files give a clear error naming the file", "[compress]") {
  ScratchDir dir("cfile-bad");
  SyntheticBtf btf;
  const fs::path good = dir / "good.exr";
  (void)compress_btf_to_file(btf, cpu_options(3, Storage::Half), good);
  const std::vector<unsigned char> bytes = vkbtf::test::read_bytes(good);
  REQUIRE_NOTHROW(open_and_read_all(good));
  const fs::path bad = dir / "bad.exr";

  auto expect_error = [&](const std::vector<unsigned char>& b, const std::string& what,
                          const std::string& phrase = "") {
    vkbtf::test::write_bytes(bad, b);
    INFO(what);
    try {
      open_and_read_all(bad);
      FAIL("no error");
    } catch (const Error& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(msg.rfind(bad.string() + ": ", 0) == 0);
      if (!phrase.empty()) CHECK(msg.find(phrase) != std::string::npos);
    }
  };

  // Truncation anywhere: inside the magic, the headers, the offset tables, a view, the weights.
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, std::size_t{40}, bytes.size() / 8, bytes.size() / 3,
                          bytes.size() / 2, bytes.size() - 200, bytes.size() - 1}) {
    expect_error(std::vector<unsigned char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)),
                 "truncated at " + std::to_string(cut));
  }
  {
    auto b = bytes;
    b[0] ^= 0xFF;
    expect_error(b, "bad magic", "not an OpenEXR file");
  }
  {
    auto b = bytes;
    const std::size_t at = find_bytes(b, "compressed");
    b[at] = 'X';
    expect_error(b, "wrong kind", "vkbtf.kind");
  }
  {
    auto b = bytes;  // attribute: name\0 type\0 size(4) value(4)
    const std::size_t at = find_bytes(b, std::string("vkbtf.version") + '\0' + "int" + '\0') + 14 + 4 + 4;
    b[at] = 99;
    expect_error(b, "newer version", "version 99");
  }
  {
    auto b = bytes;
    const std::size_t at = find_bytes(b, "view.001");
    b[at + 7] = '7';
    expect_error(b, "wrong part name");
  }
  {
    auto b = bytes;
    const std::size_t at = find_bytes(b, "e02.G");
    b[at + 2] = '9';
    expect_error(b, "wrong channel set");
  }
  // Byte flips across the headers never crash: each opens and reads, or fails with a clear error.
  const std::size_t header_end = find_bytes(bytes, "weights") + 200;
  int errors = 0;
  for (std::size_t at = 4; at < header_end && at < bytes.size(); at += 13) {
    auto b = bytes;
    b[at] ^= 0x5A;
    vkbtf::test::write_bytes(bad, b);
    try {
      open_and_read_all(bad);
    } catch (const Error& e) {
      ++errors;
      REQUIRE(std::string(e.what()).rfind(bad.string() + ": ", 0) == 0);
    }
  }
  CHECK(errors > 0);
  CHECK_THROWS_WITH(CompressedBtf(dir / "missing.exr"), Catch::Contains("missing.exr: does not exist"));
  {  // a wrong kind is not a compressed file
    auto b = bytes;
    b[find_bytes(b, "compressed")] = 'X';
    vkbtf::test::write_bytes(bad, b);
    CHECK_FALSE(is_compressed_file(bad));
  }
}

TEST_CASE("compressed file: failed writes leave no file and an existing output untouched", "[compress]") {
  ScratchDir dir("cfile-write");
  SyntheticBtf btf;
  SECTION("unwritable output path") {
    const fs::path out = dir / "no-such-folder" / "out.exr";
    CHECK_THROWS_WITH(compress_btf_to_file(btf, cpu_options(3, Storage::Half), out), Catch::Contains("does not exist"));
    CHECK(!fs::exists(out));
    CHECK(!fs::exists(out.parent_path()));
  }
  SECTION("a source failing part-way") {
    const fs::path out = dir / "out.exr";
    std::ofstream(out) << "old contents";
    btf.fail_at_view(1);
    CHECK_THROWS_WITH(compress_btf_to_file(btf, cpu_options(3, Storage::Half), out),
                      Catch::Contains("simulated read failure"));
    CHECK(read_text(out) == "old contents");
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
  }
  SECTION("an image of the wrong size") {
    struct WrongSize : SyntheticBtf {
      std::vector<Image> read_view(std::size_t v) override {
        auto images = SyntheticBtf::read_view(v);
        if (v == 2) images[4] = Image(3, 3);
        return images;
      }
    } wrong;
    const fs::path out = dir / "out.exr";
    std::ofstream(out) << "old contents";
    CHECK_THROWS_WITH(compress_btf_to_file(wrong, cpu_options(3, Storage::Float), out), Catch::Contains("3x3"));
    CHECK(read_text(out) == "old contents");
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
  }
}

TEST_CASE("compressed file: the JSON summary and report of a file whose name is not UTF-8 do not throw", "[compress]") {
  ScratchDir dir("cfile-utf8");
  SyntheticBtf btf;
  // Latin-1 "café" and a lone 0xff: valid file-name bytes on Linux, invalid UTF-8.
  const fs::path out = dir.path() / std::string("caf\xe9-\xff.exr");
  const CompressReport report = compress_btf_to_file(btf, cpu_options(2, Storage::Half), out);
  const CompressedBtf f(out);
  std::string text;
  REQUIRE_NOTHROW(text = f.summary_json());
  const nlohmann::json j = nlohmann::json::parse(text);  // valid UTF-8 JSON
  const std::string replacement = "\xef\xbf\xbd";        // U+FFFD for each invalid byte
  CHECK(j["path"].get<std::string>() == (dir.path() / ("caf" + replacement + "-" + replacement + ".exr")).string());
  CHECK(j["components"] == 2);
  // The compression report of a source named with invalid bytes, too.
  CompressReport named = report;
  named.source = std::string("scan-\xff.btf");
  std::string report_json;
  REQUIRE_NOTHROW(report_json = named.to_json());
  CHECK(nlohmann::json::parse(report_json)["source"] == "scan-" + replacement + ".btf");
}
