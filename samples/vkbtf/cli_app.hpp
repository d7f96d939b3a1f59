// The command line of `vkbtf` without running anything: which subcommand and its options, or the
// exit code that parsing alone decides (help, version, usage errors).
#pragma once
#include <ostream>

#include "commands.hpp"

namespace vkbtf::cli {

enum class Subcommand {
  None,
  Generate,
  Info,
  Bench,
  Compress,
  Decompress,
  Convert,
  Synthesize,
  Tile,
  Render,
  GenerateMesh,
  GenerateEnv
};

struct CommandLine {
  Subcommand command = Subcommand::None;
  bool quiet = false;
  GenerateOptions generate;
  InfoOptions info;
  BenchOptions bench;
  CompressCliOptions compress;
  DecompressOptions decompress;
  ConvertOptions convert;
  SynthesizeOptions synthesize;
  TileOptions tile;
  RenderOptions render;
  GenerateMeshOptions generate_mesh;
  GenerateEnvOptions generate_env;
};

// Parses argv into `line`. Returns -1 when `line.command` should run, otherwise the exit code to
// return at once: 0 after --help / --version, 2 for a usage error (message written to `err`).
int parse_command_line(int argc, const char* const* argv, CommandLine& line, std::ostream& out, std::ostream& err);

// parse_command_line with the results and all text discarded (the fuzz target of the parser).
int parse_only(int argc, const char* const* argv);

}  // namespace vkbtf::cli
