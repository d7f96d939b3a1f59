// Helpers shared by the tests: scratch folders, running the vkbtf program, reading files.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vkbtf::test {

// A fresh empty folder under the system temp folder, removed when the object dies.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct CliResult {
  int exit_code = -1;    // -1 if killed by a signal
  int signal = 0;        // the signal, if any
  std::string out, err;  // stdout and stderr
};

// Runs the built `vkbtf` program with the arguments (no shell); captures both streams. Checks (as a
// Catch2 CHECK of the calling test) that it met no Vulkan validation message: no exit code 3, no
// message echoed on stderr. run_program checks nothing.
CliResult run_cli(const std::vector<std::string>& args);
// Runs `program` (a path, or a name looked up in PATH) with the arguments, the same way.
CliResult run_program(const std::string& program, const std::vector<std::string>& args);

std::vector<unsigned char> read_bytes(const std::filesystem::path& p);
void write_bytes(const std::filesystem::path& p, const std::vector<unsigned char>& bytes);

}  // namespace vkbtf::test
