// Fuzz target: the command-line parser of `vkbtf` (nothing runs, so no file is touched and no Vulkan
// device is started). The first byte selects the subcommand (every one in cli_app.cpp, or none:
// the bytes decide), the rest split at NUL bytes are the arguments. Parsing must end with -1 (would
// run), 0 (help/version) or 2 (usage error); any exception escaping it is a finding, and so is a
// command line accepted with a value its option's check refuses (the checks must see the value
// the option receives).
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "cli_app.hpp"
#include "commands.hpp"

namespace {

bool accepted_values_hold(const vkbtf::cli::CommandLine& line) {
  using vkbtf::cli::Subcommand;
  switch (line.command) {
    case Subcommand::Generate: return line.generate.size >= 4 && line.generate.size <= 4096;
    case Subcommand::Bench: return line.bench.table_size >= 8 && line.bench.table_size <= 512;
    case Subcommand::Compress: return line.compress.components > 0;
    case Subcommand::Convert: return line.convert.components > 0;
    case Subcommand::Synthesize: {
      const vkbtf::synth::SynthesizeOptions& s = line.synthesize.settings;
      const int t = s.tile_size;  // 0 and −1: tile size and overlap not given (auto)
      const bool tile_ok =
          t == vkbtf::synth::SynthesizeOptions::kAutoTileSize || (t >= 4 && t <= 8192 && (t & (t - 1)) == 0);
      const bool overlap_ok = s.overlap == vkbtf::synth::SynthesizeOptions::kAutoOverlap || s.overlap >= 0;
      const bool epsilon_ok = !s.epsilon || (*s.epsilon > 0 && std::isfinite(*s.epsilon));
      return tile_ok && overlap_ok && epsilon_ok && s.tries >= 1 && s.feather >= 0 && s.feather <= 16;
    }
    case Subcommand::Render:
      return vkbtf::cli::check_render_size(line.render.size).empty() &&
             line.render.uv_scale >= 0 &&  // 0: from the file
             std::isfinite(line.render.uv_scale) && std::isfinite(line.render.uv_rotate) &&
             std::isfinite(line.render.exposure) && vkbtf::cli::check_render_numbers(line.render.camera, 3, 3).empty();
    default: return true;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kSubcommands[] = {"generate", "info",       "compress", "decompress", "convert",
                                             "bench",    "synthesize", "tile",     "render",     nullptr};
  constexpr std::size_t kChoices = sizeof kSubcommands / sizeof kSubcommands[0];
  std::vector<std::string> args{"vkbtf"};
  if (const char* sub = kSubcommands[data[0] % kChoices]) args.emplace_back(sub);
  const std::string rest(reinterpret_cast<const char*>(data + 1), size - 1);
  std::size_t start = 0;
  while (start < rest.size()) {
    std::size_t end = rest.find('\0', start);
    if (end == std::string::npos) end = rest.size();
    args.push_back(rest.substr(start, end - start));
    start = end + 1;
  }
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  vkbtf::cli::CommandLine line;
  std::ostringstream out, err;
  const int code = vkbtf::cli::parse_command_line(static_cast<int>(args.size()), argv.data(), line, out, err);
  if (code != -1 && code != 0 && code != 2) __builtin_trap();
  if (code == -1 && !accepted_values_hold(line)) __builtin_trap();
  return 0;
}
