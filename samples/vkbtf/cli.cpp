// The `vkbtf` program: parses the command line (cli_app.cpp) and runs the subcommand, keeping the
// exit-code contract (0 ok, 1 bad input or failure, 2 usage error, CLI11's own codes mapped to 2;
// 3 when a Vulkan validation message arrived during the run, whatever the command returned).
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli_app.hpp"
#include "commands.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/exit_codes.hpp"
#include "core/progress.hpp"
#include "gpu/context.hpp"

using namespace vkbtf::cli;

namespace {

int run_command(const CommandLine& line) {
  try {
    switch (line.command) {
      case Subcommand::Generate: return run_generate(line.generate);
      case Subcommand::Info: return run_info(line.info);
      case Subcommand::Bench:
        return line.bench.compression_table.empty() ? run_bench(line.bench) : run_compression_table(line.bench);
      case Subcommand::Compress: return run_compress(line.compress);
      case Subcommand::Decompress: return run_decompress(line.decompress);
      case Subcommand::Convert: return run_convert(line.convert);
      case Subcommand::Synthesize: return run_synthesize(line.synthesize);
      case Subcommand::Tile: return run_tile(line.tile);
      case Subcommand::Render: return run_render(line.render);
      case Subcommand::GenerateMesh: return run_generate_mesh(line.generate_mesh);
      case Subcommand::GenerateEnv: return run_generate_env(line.generate_env);
      case Subcommand::None: break;
    }
  } catch (const vkbtf::Error& e) {
    std::fprintf(stderr, "vkbtf: error: %s\n", e.what());
    return vkbtf::kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkbtf: error: %s\n", e.what());
    return vkbtf::kExitFailure;
  }
  return vkbtf::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  vkbtf::install_output_cleanup_handlers();
  CommandLine line;
  const int parse_code = parse_command_line(argc, argv, line, std::cout, std::cerr);
  if (parse_code >= 0) return parse_code;
  vkbtf::Progress::set_quiet(line.quiet);
  const int code = run_command(line);
  // Every context the command created is gone by now, so every message has been counted.
  if (const std::size_t messages = vkbtf::gpu::ValidationLog::process_count(); messages > 0) {
    std::fprintf(stderr, "vkbtf: error: %zu Vulkan validation message(s) during the run\n", messages);
    return vkbtf::kExitValidation;
  }
  return code;
}
