// Atomic outputs: every file or folder vkbtf writes is built under a temporary name
// (`.NAME.tmp-PID` in the target's folder) and renamed into place only when complete.
// The temporary is removed on failure, on destruction without commit(), and on SIGINT/SIGTERM;
// stale temporaries left by a kill -9 are removed by the next AtomicOutput in the same folder.
#pragma once
#include <filesystem>

namespace vkbtf {

class AtomicOutput {
 public:
  enum class Kind { File, Directory };

  // Checks that the target's folder exists and is writable (vkbtf::Error otherwise), removes the
  // stale temporaries in that folder whose process is gone (of any target), and (for a folder)
  // creates the temporary folder.
  explicit AtomicOutput(std::filesystem::path target, Kind kind = Kind::File);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  // Where to write: a file path or a folder that exists.
  [[nodiscard]] const std::filesystem::path& temp_path() const { return temp_; }
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

  // Flushes the file to disk and renames it over the target (a folder replaces the old folder).
  void commit();
  // Removes the temporary now; the target is untouched.
  void abandon();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  Kind kind_;
  bool done_ = false;
  int slot_ = -1;  // index in the signal-cleanup table
};

// Installs SIGINT/SIGTERM handlers that remove every live temporary, then re-raise the signal, and
// ignores SIGXFSZ, so a write past the file-size limit fails with EFBIG and cleans up like any other
// failed write. Called once by the command-line program; harmless to call twice.
void install_output_cleanup_handlers();

// Writes bytes to `target` atomically (whole file or nothing).
void write_file_atomically(const std::filesystem::path& target, const void* data, std::size_t size);

}  // namespace vkbtf
