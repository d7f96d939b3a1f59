// Errors: vkbtf::Error for bad input and recoverable failures (the CLI maps it to exit code 1),
// VKBTF_CHECK to raise one, VKBTF_FATAL for broken internal invariants (aborts).
#pragma once
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vkbtf {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "PATH: problem": the form of every error about a file.
[[nodiscard]] inline Error file_error(const std::filesystem::path& path, const std::string& problem) {
  return Error(path.string() + ": " + problem);
}

[[noreturn]] void fatal(const char* file, int line, const std::string& message);

}  // namespace vkbtf

// Recoverable: throws vkbtf::Error with the streamed message, e.g.
//   VKBTF_CHECK(n > 0, path.string() << ": image count is zero");
#define VKBTF_CHECK(cond, msg)                         \
  do {                                                 \
    if (!(cond)) {                                     \
      std::ostringstream vkbtf_check_stream_;          \
      vkbtf_check_stream_ << msg;                      \
      throw ::vkbtf::Error(vkbtf_check_stream_.str()); \
    }                                                  \
  } while (0)

// Fatal: an internal invariant is broken; prints file:line and the message, then aborts.
#define VKBTF_FATAL(msg)                                           \
  do {                                                             \
    std::ostringstream vkbtf_fatal_stream_;                        \
    vkbtf_fatal_stream_ << msg;                                    \
    ::vkbtf::fatal(__FILE__, __LINE__, vkbtf_fatal_stream_.str()); \
  } while (0)
