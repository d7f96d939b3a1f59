// Shared by the fuzz targets: one private temporary folder per process (removed at exit) and a
// helper that writes the fuzzer's bytes to a file inside it. Targets write nowhere else.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace vkbtf::fuzz {

inline const std::filesystem::path& temp_folder() {
  static const std::filesystem::path folder = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/vkbtf-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) std::abort();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(temp_folder(), ec);
    });
    return std::filesystem::path(pattern);
  }();
  return folder;
}

// Writes the bytes to TEMP/name (replacing it) and returns the path.
inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = temp_folder() / name;
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return p;
}

}  // namespace vkbtf::fuzz
