// Dispatch from a path to the BTF reader that handles it.
#include "btf/open_btf.hpp"

#include <fstream>
#include <vector>

#include "btf/dfmf.hpp"
#include "btf/image_folder.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

std::unique_ptr<BtfSource> open_btf(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) throw file_error(path, "no such file or folder");
  if (fs::is_directory(status)) return std::make_unique<ImageFolderSource>(path);
  if (!fs::is_regular_file(status)) throw file_error(path, "is neither a file nor a folder");
  std::vector<std::uint8_t> head(16, 0);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw file_error(path, "cannot open the file for reading");
  f.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  const auto sig = match_bonn_signature(head.data(), head.size());
  if (!sig) {
    std::string shown;
    for (std::size_t i = 0; i < head.size() && i < 10 && head[i] >= 32 && head[i] < 127; ++i)
      shown += static_cast<char>(head[i]);
    throw file_error(path,
                     "unknown signature '" + shown + "' (not a BTF: expected a Bonn .btf file or a folder of images)");
  }
  if (sig->family == "DFMF") return std::make_unique<DfmfSource>(path);
  throw file_error(path, "is " + sig->what + " (" + sig->text + "); reading it is not supported yet");
}

}  // namespace vkbtf
