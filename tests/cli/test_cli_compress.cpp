// `vkbtf compress | decompress | convert` end to end: exact reconstruction at C = L − 1, the
// error prediction for every generated material, DFMF (151 × 151) and PVF inputs, and bad inputs
// (each a clear exit-1/2 error, no output left, an existing output untouched).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "btf/dfmf.hpp"
#include "btf/generator/generator.hpp"
#include "btf/image_folder.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "io/image_io.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

namespace {

void require_ok(const test::CliResult& r) {
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  REQUIRE(r.exit_code == 0);
}

double max_abs_diff(const Image& a, const Image& b) {
  REQUIRE(a.rgb.size() == b.rgb.size());
  double m = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) m = std::max(m, std::fabs(double(a.rgb[i]) - double(b.rgb[i])));
  return m;
}

// A small generated BTF as an EXR folder (exact values), via the CLI.
fs::path generated_folder(const test::ScratchDir& dir, const std::string& material, int size) {
  const fs::path out = dir / material;
  require_ok(run_cli({"-q", "generate", "--material", material, "--size", std::to_string(size), "--sampling", "test13",
                      "--format", "exr", "--backend", "cpu", "--out", out.string()}));
  return out;
}

}  // namespace

TEST_CASE("cli compress: C = L-1 in float storage reconstructs every image exactly, decompress --all writes them",
          "[cli][compress]") {
  test::ScratchDir dir("cc-exact");
  const fs::path in = generated_folder(dir, "leather", 12);
  const fs::path file = dir / "leather.exr", report = dir / "report.json";
  require_ok(run_cli({"-q", "compress", in.string(), "--components", "12", "--storage", "float", "--backend", "cpu",
                      "--out", file.string(), "--report", report.string()}));
  std::ifstream rf(report);
  const auto j = nlohmann::json::parse(rf);
  for (const char* key : {"components", "views", "lights", "width", "height", "storage", "relative_error",
                          "predicted_relative_error", "rmse_linear_mean", "rmse_linear_max", "psnr_srgb_mean",
                          "psnr_srgb_min", "stored_bytes", "raw_bytes", "ratio", "dropped_components", "seconds"})
    CHECK(j.contains(key));
  CHECK(j["relative_error"].get<double>() < 1e-6);

  const fs::path back = dir / "back";
  require_ok(run_cli({"-q", "decompress", file.string(), "--all", "--out", back.string()}));
  ImageFolderSource original(in), decoded(back);
  REQUIRE(decoded.info().views == original.info().views);
  for (std::size_t v = 0; v < 13; ++v) {
    const auto a = original.read_view(v), b = decoded.read_view(v);
    for (std::size_t l = 0; l < 13; ++l) CHECK(max_abs_diff(a[l], b[l]) < 1e-5);
  }
  // One pair by its angles; an unsampled pair names the nearest sampled one.
  const fs::path one = dir / "one.exr";
  require_ok(run_cli({"decompress", file.string(), "--view", "30,60", "--light", "60,300", "--out", one.string()}));
  const auto v = original.info().views.find(30, 60).value(), l = original.info().lights.find(60, 300).value();
  CHECK(max_abs_diff(read_image_file(one), original.read_image(v, l)) < 1e-5);
  const auto bad =
      run_cli({"decompress", file.string(), "--view", "31,60", "--light", "60,300", "--out", one.string()});
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Catch::Contains("31,60") && Catch::Contains("nearest is 30,60"));
}

TEST_CASE("compress: the measured error equals the eigenvalue-tail prediction within 1 % for every material",
          "[cli][compress]") {
  test::ScratchDir dir("cc-tail");
  for (const auto& material : generator_material_names()) {
    GeneratedBtf source(MaterialParams{material, 3, 16}, bonn81(), bonn81(), gpu::ComputeBackend::Cpu);
    CompressOptions opts;
    opts.components = 5;
    opts.storage = Storage::Float;
    opts.backend = gpu::ComputeBackend::Cpu;
    const auto report = compress_btf_to_file(source, opts, dir / (material + ".exr"));
    INFO(material << ": measured " << report.relative_error << ", predicted " << report.predicted_relative_error);
    REQUIRE(report.predicted_relative_error > 0);
    CHECK(std::fabs(report.relative_error / report.predicted_relative_error - 1.0) < 0.01);
  }
}

TEST_CASE("cli compress: a DFMF file with 151 x 151 directions compresses and decompresses to its decoded values",
          "[cli][compress]") {
  test::ScratchDir dir("cc-dfmf");
  const fs::path btf = dir / "pebbles.btf";
  require_ok(run_cli({"-q", "generate", "--material", "pebbles", "--size", "16", "--sampling", "ubo151", "--format",
                      "btf", "--backend", "cpu", "--out", btf.string()}));
  const fs::path file = dir / "pebbles.exr";
  require_ok(run_cli(
      {"-q", "compress", btf.string(), "-c", "150", "--storage", "float", "--backend", "cpu", "--out", file.string()}));
  DfmfSource dfmf(btf);
  CompressedBtf compressed(file);
  REQUIRE(compressed.info().views == ubo151());
  CHECK(compressed.relative_error() < 5e-4);
  for (std::size_t v : {std::size_t{0}, std::size_t{77}, std::size_t{150}}) {
    const auto decoded = dfmf.read_view(v);
    for (std::size_t l : {std::size_t{0}, std::size_t{64}, std::size_t{150}})
      // Components with λ_k < 1e-7 λ_1 are dropped by design (docs/design.md §4), so "exact" holds up to
      // that tail: about sqrt(1e-7) of the data's scale.
      CHECK(max_abs_diff(compressed.reconstruct(v, l), decoded[l]) < 2e-3);
  }
}

TEST_CASE("cli convert: vkbtf -> PVF -> vkbtf is lossless, and PVF compresses like any input", "[cli][compress]") {
  test::ScratchDir dir("cc-pvf");
  const fs::path in = generated_folder(dir, "weave", 8);
  const fs::path a = dir / "a.exr", pvf = dir / "a.btf", b = dir / "b.exr";
  require_ok(run_cli({"-q", "compress", in.string(), "-c", "4", "--backend", "cpu", "--out", a.string()}));
  require_ok(run_cli({"-q", "convert", a.string(), pvf.string(), "--to", "pvf"}));
  require_ok(run_cli({"-q", "convert", pvf.string(), b.string()}));
  CompressedBtf fa(a), fb(b);
  CHECK(fb.components() == 4);
  CHECK(fa.weights() == fb.weights());
  for (std::size_t v = 0; v < 13; ++v) {
    const auto va = fa.read_view(v), vb = fb.read_view(v);
    CHECK(va.mean.rgb == vb.mean.rgb);
    for (int k = 0; k < 4; ++k) CHECK(va.eigen[k].rgb == vb.eigen[k].rgb);
  }
  require_ok(
      run_cli({"-q", "compress", pvf.string(), "-c", "3", "--backend", "cpu", "--out", (dir / "c.exr").string()}));
  require_ok(run_cli({"-q", "convert", pvf.string(), (dir / "folder").string(), "--format", "exr"}));
  CHECK(ImageFolderSource(dir / "folder").info().image_count() == 169);
}

TEST_CASE("cli compress: bad inputs are clear errors that leave no output and keep an existing one",
          "[cli][compress]") {
  test::ScratchDir dir("cc-bad");
  const fs::path in = generated_folder(dir, "knit", 8);
  const fs::path good = dir / "good.exr";
  require_ok(run_cli({"-q", "compress", in.string(), "-c", "3", "--backend", "cpu", "--out", good.string()}));
  const auto good_bytes = test::read_bytes(good);

  // A truncated and a corrupted compressed file.
  auto truncated = good_bytes;
  truncated.resize(truncated.size() / 2);
  test::write_bytes(dir / "truncated.exr", truncated);
  auto corrupt = good_bytes;
  for (std::size_t i = 8; i < 200 && i < corrupt.size(); i += 7) corrupt[i] ^= 0x5a;
  test::write_bytes(dir / "corrupt.exr", corrupt);
  for (const char* name : {"truncated.exr", "corrupt.exr"}) {
    const auto path = (dir / name).string();
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"info", path},
             {"decompress", path, "--view", "0,0", "--light", "0,0", "--out", (dir / "x.png").string()}}) {
      const auto r = run_cli(args);
      INFO(args[0] << " " << name << ": " << r.err);
      CHECK(r.signal == 0);
      CHECK(r.exit_code == 1);
      CHECK_THAT(r.err, Catch::Contains(name));
    }
  }
  CHECK_FALSE(fs::exists(dir / "x.png"));

  struct Case {
    std::vector<std::string> args;
    int exit;
    std::string expect;
  };
  // A folder with one image missing, and one with a wrong-size image.
  const fs::path missing = dir / "missing", wrong = dir / "wrong";
  fs::copy(in, missing, fs::copy_options::recursive);
  fs::remove(missing / "tv030_pv060" / "tl060_pl120_tv030_pv060.exr");
  fs::copy(in, wrong, fs::copy_options::recursive);
  write_exr(wrong / "tv060_pv000" / "tl030_pl180_tv060_pv000.exr", Image(7, 8, 0.5f));
  const std::string out = good.string();  // every failing run targets the existing good file
  const std::vector<Case> cases = {
      {{"compress", in.string(), "-c", "0", "--out", out}, 2, "--components"},
      {{"compress", in.string(), "-c", "13", "--backend", "cpu", "--out", out},
       1,
       "components must be in 1..12 (L = 13)"},
      {{"compress", missing.string(), "-c", "3", "--backend", "cpu", "--out", out}, 1, "missing image"},
      {{"compress", wrong.string(), "-c", "3", "--backend", "cpu", "--out", out}, 1, "is 7x8, expected 8x8"},
      {{"compress", (dir / "nothing").string(), "-c", "3", "--out", out}, 1, "nothing"},
      {{"compress", in.string(), "-c", "3", "--backend", "cpu", "--out", (dir / "no" / "x.exr").string()},
       1,
       "does not exist"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args);
    INFO(c.args[1] << " -> " << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == c.exit);
    CHECK_THAT(r.err, Catch::Contains(c.expect));
    CHECK(test::read_bytes(good) == good_bytes);
  }
  for (const auto& e : fs::directory_iterator(dir.path()))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}
