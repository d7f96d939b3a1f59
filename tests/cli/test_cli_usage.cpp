// The command-line contract: --help everywhere, exit code 2 for usage errors, errors on stderr.
#include <catch2/catch.hpp>

#include "support.hpp"

using vkbtf::test::run_cli;

TEST_CASE("cli: every subcommand has --help and exits 0", "[cli]") {
  for (const char* sub : {"generate", "info", "bench", "compress", "decompress", "convert", "synthesize", "tile"}) {
    const auto r = run_cli({sub, "--help"});
    INFO(sub << ": " << r.err);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("Usage") || Catch::Contains("OPTIONS"));
  }
  const auto top = run_cli({"--help"});
  CHECK(top.exit_code == 0);
  CHECK_THAT(top.out, Catch::Contains("generate"));
  CHECK_THAT(top.out, Catch::Contains("3 a Vulkan validation message"));  // the exit codes are listed
}

TEST_CASE("cli: usage errors exit 2 with a message on stderr", "[cli]") {
  struct Case {
    std::vector<std::string> args;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {{}, "subcommand"},
      {{"frobnicate"}, "frobnicate"},
      {{"generate", "--size", "64", "--out", "x"}, "--material"},
      {{"generate", "--material", "velvet", "--size", "64", "--out", "x"}, "velvet"},
      {{"generate", "--material", "knit", "--size", "0", "--out", "x"}, "--size"},
      {{"generate", "--material", "knit", "--size", "-5", "--out", "x"}, "--size"},
      {{"generate", "--material", "knit", "--size", "64", "--sampling", "bonn82", "--out", "x"}, "bonn82"},
      {{"generate", "--material", "knit", "--size", "64", "--format", "tiff", "--out", "x"}, "tiff"},
      {{"info"}, "--device"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args);
    INFO("args: " << (c.args.empty() ? std::string("(none)") : c.args[0]) << " ... stderr: " << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.expect));
    CHECK(r.out.find("error") == std::string::npos);
  }
}
