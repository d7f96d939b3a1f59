// Fuzz target: the command-line parser of `vkbtf` (nothing runs, so no file is touched and no Vulkan
// device is started). The first byte selects the subcommand (every one in cli_app.cpp, or none:
// the bytes decide), the rest split at NUL bytes are the arguments. Parsing must end with -1 (would
// run), 0 (help/version) or 2 (usage error); any exception escaping it is a finding.
#include <cstdint>
#include <string>
#include <vector>

#include "cli_app.hpp"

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
  const int code = vkbtf::cli::parse_only(static_cast<int>(args.size()), argv.data());
  if (code != -1 && code != 0 && code != 2) __builtin_trap();
  return 0;
}
