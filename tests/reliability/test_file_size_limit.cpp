// Writes past the file-size limit (RLIMIT_FSIZE, `ulimit -f` in a child shell): `vkbtf` ignores
// SIGXFSZ, so the write fails with EFBIG like any other failed write, the command exits 1 with one
// error line, and no temporary `.NAME.tmp-PID` stays behind. Two write paths: a pre-sized,
// memory-mapped DFMF file and a streamed multi-part EXR.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

namespace fs = std::filesystem;
using vkbtf::test::CliResult;

namespace {

// vkbtf with `args` under a file-size limit of `blocks` (the shell's ulimit -f units: 512 or 1024
// bytes), through /bin/sh so the limit applies to the child only.
CliResult run_cli_with_file_limit(int blocks, const std::vector<std::string>& args) {
  std::vector<std::string> sh_args = {"-c", "ulimit -f " + std::to_string(blocks) + " && exec \"$0\" \"$@\"",
                                      VKBTF_CLI_PATH};
  sh_args.insert(sh_args.end(), args.begin(), args.end());
  return vkbtf::test::run_program("/bin/sh", sh_args);
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

void check_failed_cleanly(const CliResult& r, const fs::path& dir, const std::vector<std::string>& expected) {
  INFO("stderr: " << r.err);
  CHECK(r.signal == 0);  // not killed by SIGXFSZ
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("vkbtf: error:") && Catch::Contains("too large"));
  std::vector<std::string> names = entries(dir);
  std::sort(names.begin(), names.end());
  CHECK(names == expected);  // nothing else: no temporary, no partial output
}

}  // namespace

TEST_CASE("file-size limit: a DFMF write past it fails with EFBIG and leaves no temporary", "[reliability][cli]") {
  vkbtf::test::ScratchDir dir("fsize-btf");
  // 32² texels × 13 × 13 directions at full rank is about 2.4 MB; the limit is at most 64 KiB.
  const CliResult r =
      run_cli_with_file_limit(64, {"-q", "generate", "--material", "leather", "--size", "32", "--sampling", "test13",
                                   "--format", "btf", "--backend", "cpu", "--out", (dir / "big.btf").string()});
  check_failed_cleanly(r, dir.path(), {});
  // The same command without the limit succeeds: the limit was the only problem.
  const CliResult ok =
      vkbtf::test::run_cli({"-q", "generate", "--material", "leather", "--size", "32", "--sampling", "test13",
                            "--format", "btf", "--backend", "cpu", "--out", (dir / "big.btf").string()});
  CHECK(ok.exit_code == 0);
  CHECK(fs::file_size(dir / "big.btf") > 64 * 1024);
}

TEST_CASE("file-size limit: a compressed EXR write past it fails with EFBIG and leaves no temporary",
          "[reliability][cli]") {
  vkbtf::test::ScratchDir dir("fsize-exr");
  const fs::path input = dir / "in";
  const CliResult gen =
      vkbtf::test::run_cli({"-q", "generate", "--material", "pebbles", "--size", "32", "--sampling", "test13",
                            "--format", "exr", "--backend", "cpu", "--out", input.string()});
  REQUIRE(gen.exit_code == 0);
  // 13 views of a mean and 5 eigen-textures at half: about 480 KB, far above the limit.
  const CliResult r = run_cli_with_file_limit(64, {"-q", "compress", input.string(), "--components", "5", "--backend",
                                                   "cpu", "--out", (dir / "c.exr").string()});
  check_failed_cleanly(r, dir.path(), {"in"});
}
