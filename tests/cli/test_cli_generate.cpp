// `vkbtf generate` end to end: names and count of the images, values read back against the
// library's generator (exact for EXR, within 8-bit quantisation for PNG), sidecar and contact
// sheet, DFMF output, --backend auto against --backend cpu, and bad arguments.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "btf/dfmf.hpp"
#include "btf/generator/generator.hpp"
#include "btf/generator/realism.hpp"
#include "btf/image_folder.hpp"
#include "generator/generator_test_util.hpp"
#include "gpu/compute_backend.hpp"
#include "gpu/gpu_test_context.hpp"
#include "io/image_io.hpp"
#include "io/srgb.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

TEST_CASE("cli generate: knit at 64² writes the 6561 Bonn-named PNGs, readable within 8-bit quantisation",
          "[cli][generator][gpu]") {
  test::ScratchDir dir("gen-knit");
  const fs::path out = dir / "knit";
  const auto r = run_cli({"--quiet", "generate", "--material", "knit", "--size", "64", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);

  const std::regex view_re("tv(\\d{3})_pv(\\d{3})");
  const std::regex image_re("tl(\\d{3})_pl(\\d{3})_tv(\\d{3})_pv(\\d{3})\\.png");
  std::set<std::string> names;
  std::size_t views = 0;
  for (const auto& v : fs::directory_iterator(out)) {
    if (!v.is_directory()) continue;
    std::smatch vm;
    const std::string vname = v.path().filename().string();
    REQUIRE(std::regex_match(vname, vm, view_re));
    ++views;
    for (const auto& f : fs::directory_iterator(v.path())) {
      std::smatch m;
      const std::string n = f.path().filename().string();
      REQUIRE(std::regex_match(n, m, image_re));
      CHECK(m[3] == vm[1]);  // the view in the file name is the folder's view
      CHECK(m[4] == vm[2]);
      names.insert(n);
    }
  }
  CHECK(views == 81);
  CHECK(names.size() == 6561);
  CHECK(fs::is_regular_file(out / "contact_sheet.png"));

  std::ifstream side(out / "generator.json");
  const auto j = nlohmann::json::parse(side);
  CHECK(j["material"] == "knit");
  CHECK(j["seed"] == 1);
  CHECK(j["size"] == 64);
  CHECK(j["views"].size() == 81);
  CHECK(j["lights"].size() == 81);

  ImageFolderSource back(out);
  REQUIRE(back.info().width == 64);
  REQUIRE(back.info().views == bonn81());
  REQUIRE(back.info().lights == bonn81());
  auto& ctx = test::gpu_context();
  GeneratedBtf expected(MaterialParams{"knit", 1, 64}, bonn81(), bonn81(), gpu::ComputeBackend::Gpu, &ctx);
  for (std::size_t v : {std::size_t{0}, std::size_t{37}, std::size_t{80}}) {
    const auto want = expected.read_view(v);
    const auto got = back.read_view(v);
    double worst = 0;
    for (std::size_t l = 0; l < want.size(); ++l)
      for (std::size_t i = 0; i < want[l].rgb.size(); ++i) {
        const float w = std::clamp(want[l].rgb[i], 0.0f, 1.0f);
        worst = std::max(worst, std::fabs(double(linear_to_srgb(w)) - double(linear_to_srgb(got[l].rgb[i]))));
      }
    INFO("view " << v);
    CHECK(worst * 255.0 <= 0.5 + 1e-3);  // sRGB 8-bit rounding: at most half a code
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("cli generate: EXR output reads back exactly the generated values", "[cli][generator][gpu]") {
  test::ScratchDir dir("gen-exr");
  const fs::path out = dir / "pebbles";
  const auto r = run_cli({"-q", "generate", "--material", "pebbles", "--size", "24", "--seed", "7", "--sampling",
                          "test13", "--format", "exr", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  ImageFolderSource back(out);
  REQUIRE(back.info().views == test13());
  auto& ctx = test::gpu_context();
  GeneratedBtf expected(MaterialParams{"pebbles", 7, 24}, test13(), test13(), gpu::ComputeBackend::Gpu, &ctx);
  for (std::size_t v = 0; v < 13; ++v) {
    const auto want = expected.read_view(v);
    const auto got = back.read_view(v);
    for (std::size_t l = 0; l < 13; ++l) REQUIRE(want[l].rgb == got[l].rgb);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("cli generate: --backend auto reports the backend it chose and writes what --backend cpu writes",
          "[cli][generator][gpu]") {
  test::ScratchDir dir("gen-auto");
  // The folder written and the backend its sidecar reports.
  const auto generate = [&](const std::string& backend) {
    const fs::path out = dir / backend;
    const auto r = run_cli({"-q", "generate", "--material", "weave", "--size", "16", "--seed", "3", "--sampling",
                            "test13", "--format", "exr", "--backend", backend, "--out", out.string()});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    std::ifstream in(out / "generator.json");
    REQUIRE(in);
    return std::pair{out, nlohmann::json::parse(in)["backend"].get<std::string>()};
  };
  const auto [auto_out, auto_backend] = generate("auto");
  const auto [cpu_out, cpu_backend] = generate("cpu");
  // The command opens its device from the environment, as the tests' shared context does: auto's
  // rule on that device is the choice the sidecar must report (the CPU on lavapipe).
  auto& ctx = test::gpu_context();
  CHECK(auto_backend == to_string(gpu::choose_backend(gpu::ComputeBackend::Auto, &ctx).backend));
  CHECK(cpu_backend == "cpu");

  ImageFolderSource automatic(auto_out), cpu(cpu_out);
  REQUIRE(automatic.info().views == test13());
  REQUIRE(cpu.info().views == test13());
  test::BackendDifference diff;
  for (std::size_t v = 0; v < test13().size(); ++v) {
    const auto got = automatic.read_view(v), want = cpu.read_view(v);
    REQUIRE(got.size() == want.size());
    for (std::size_t l = 0; l < want.size(); ++l) {
      if (auto_backend == "cpu") REQUIRE(got[l].rgb == want[l].rgb);  // the same kernels: the same floats
      diff.add(got[l], want[l]);
    }
  }
  INFO(diff.describe());
  CHECK(diff.within_tolerance());
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("cli generate: ubo151 goes to a DFMF file with its sidecars, folders refuse it", "[cli][generator]") {
  test::ScratchDir dir("gen-btf");
  const fs::path out = dir / "leather.btf";
  auto r = run_cli({"-q", "generate", "--material", "leather", "--size", "4", "--sampling", "ubo151", "--format", "btf",
                    "--backend", "cpu", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::is_regular_file(dir / "leather.json"));
  CHECK(fs::is_regular_file(dir / "leather.contact_sheet.png"));
  DfmfSource back(out);
  CHECK(back.info().views == ubo151());
  GeneratedBtf expected(MaterialParams{"leather", 1, 4}, ubo151(), ubo151(), gpu::ComputeBackend::Cpu);
  for (std::size_t v : {std::size_t{0}, std::size_t{150}})
    CHECK(back.read_view(v)[5].rgb == expected.read_view(v)[5].rgb);

  r = run_cli(
      {"generate", "--material", "leather", "--size", "8", "--sampling", "ubo151", "--out", (dir / "f").string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("non-integer") && Catch::Contains("--format btf"));
  CHECK_FALSE(fs::exists(dir / "f"));
}

TEST_CASE("cli generate: an unwritable output is an exit-1 error and leaves nothing behind", "[cli][generator]") {
  test::ScratchDir dir("gen-bad");
  const fs::path out = dir / "missing-parent" / "x";
  const auto r = run_cli({"-q", "generate", "--material", "weave", "--size", "8", "--sampling", "test13", "--backend",
                          "cpu", "--out", out.string()});
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(out.string()));
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 0);
}

TEST_CASE("cli generate: --lighting direct gives the direct model, the sidecar reports near-black shares",
          "[cli][generator]") {
  test::ScratchDir dir("gen-lighting");
  for (const std::string lighting : {"direct", "measured"}) {
    INFO(lighting);
    const fs::path out = dir / lighting;
    const auto r = run_cli({"-q", "generate", "--material", "knit", "--size", "16", "--sampling", "bonn81", "--format",
                            "exr", "--backend", "cpu", "--lighting", lighting, "--out", out.string()});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    ImageFolderSource back(out);
    GeneratedBtf expected(MaterialParams{"knit", 1, 16, lighting_by_name(lighting)}, bonn81(), bonn81(),
                          gpu::ComputeBackend::Cpu);
    for (const std::size_t v : {std::size_t{0}, std::size_t{40}}) {
      const auto want = expected.read_view(v);
      const auto got = back.read_view(v);
      for (const std::size_t l : {std::size_t{0}, std::size_t{60}, std::size_t{80}}) REQUIRE(want[l].rgb == got[l].rgb);
    }
    std::ifstream in(out / "generator.json");
    REQUIRE(in);
    const auto j = nlohmann::json::parse(in);
    CHECK(j["lighting"] == lighting);
    std::size_t grazing = 0;
    for (const auto& d : bonn81()) grazing += NearBlackStats::counts(d) ? 1 : 0;
    CHECK(grazing == 44);  // bonn81's rings at θ = 60° (20 lights) and 75° (24)
    CHECK(j["near_black"]["images"] == 81 * grazing);
    CHECK(j["near_black"]["max_share"].get<double>() >= j["near_black"]["mean_share"].get<double>());
    CHECK_THAT(r.out, Catch::Contains("near-black"));
  }
}

TEST_CASE("cli generate: a bad --lighting or --camera-blur is a usage error naming the option", "[cli][generator]") {
  test::ScratchDir dir("gen-bad-lighting");
  auto r = run_cli(
      {"generate", "--material", "knit", "--size", "8", "--lighting", "ambient", "--out", (dir / "a").string()});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--lighting") && Catch::Contains("ambient"));
  r = run_cli({"generate", "--material", "knit", "--size", "8", "--camera-blur", "0.9", "--out", (dir / "b").string()});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--camera-blur"));
  CHECK_FALSE(fs::exists(dir / "a"));
  CHECK_FALSE(fs::exists(dir / "b"));
}
