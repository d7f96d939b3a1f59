// Exit code 3: a `vkbtf` command that met a Vulkan validation message exits 3, whatever it would
// have returned, so a test that runs it as a subprocess cannot pass over such a message. The
// messages are provoked from outside: the validation layer's best-practices checks (turned on by
// its VK_LAYER_ENABLES setting) warn about calls the engine makes on purpose.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/exit_codes.hpp"
#include "support.hpp"

using vkbtf::test::CliResult;
using vkbtf::test::run_program;

namespace {

constexpr const char* kBestPractices = "VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT";

}  // namespace

TEST_CASE("cli: a command that met a validation message exits 3", "[cli][gpu]") {
  // The same command, validation on, without and with the extra checks: 0, then 3.
  const CliResult clean = run_program("env", {"VKBTF_VALIDATION=1", VKBTF_CLI_PATH, "info", "--device"});
  INFO("clean run stderr: " << clean.err);
  REQUIRE(clean.exit_code == vkbtf::kExitOk);

  const CliResult warned =
      run_program("env", {"VKBTF_VALIDATION=1", kBestPractices, VKBTF_CLI_PATH, "info", "--device"});
  INFO("stderr: " << warned.err);
  CHECK(warned.signal == 0);
  CHECK(warned.exit_code == vkbtf::kExitValidation);
  CHECK_THAT(warned.err, Catch::Contains("vkbtf: vulkan ") && Catch::Contains("BestPractices"));
  CHECK_THAT(warned.err, Catch::Contains("Vulkan validation message(s) during the run"));
  CHECK_THAT(warned.out, Catch::Contains("llvmpipe") || Catch::Contains("apiVersion"));  // the command itself ran

  // Without validation nothing is counted, whatever the layer settings say.
  const CliResult off = run_program("env", {"VKBTF_VALIDATION=0", kBestPractices, VKBTF_CLI_PATH, "info", "--device"});
  CHECK(off.exit_code == vkbtf::kExitOk);
}

TEST_CASE("cli: exit 3 also replaces a failure's exit 1", "[cli][gpu]") {
  // generate on the GPU creates the device, then fails on the output folder that does not exist.
  const std::vector<std::string> args = {"-q", "generate",   "--material", "knit",  "--size",
                                         "8",  "--sampling", "test13",     "--out", "/nonexistent/folder/x"};
  std::vector<std::string> plain = {"VKBTF_VALIDATION=1", VKBTF_CLI_PATH};
  plain.insert(plain.end(), args.begin(), args.end());
  const CliResult failed = run_program("env", plain);
  INFO("stderr: " << failed.err);
  REQUIRE(failed.exit_code == vkbtf::kExitFailure);

  std::vector<std::string> warned_args = {"VKBTF_VALIDATION=1", kBestPractices, VKBTF_CLI_PATH};
  warned_args.insert(warned_args.end(), args.begin(), args.end());
  const CliResult warned = run_program("env", warned_args);
  INFO("stderr: " << warned.err);
  CHECK(warned.exit_code == vkbtf::kExitValidation);
  CHECK_THAT(warned.err, Catch::Contains("does not exist"));  // the failure is still reported
}
