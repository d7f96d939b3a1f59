// Kind detection and the dataset adapters for PVF and compressed inputs.
#include "compress/open_input.hpp"

#include <cstring>
#include <fstream>

#include "btf/dfmf.hpp"
#include "btf/open_btf.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pvf.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

namespace {

// A PVF file decompressed view by view.
class PvfSource : public BtfSource {
 public:
  explicit PvfSource(const fs::path& path) : reader_(path) {}
  [[nodiscard]] const BtfInfo& info() const override { return reader_.info(); }
  [[nodiscard]] std::vector<Image> read_view(std::size_t view) override {
    VKBTF_CHECK(view < info().views.size(), reader_.path().string() << ": view " << view << " is out of range");
    const ViewPca pca = reader_.read_view(view, reader_.components(view));
    std::vector<Image> images;
    images.reserve(info().lights.size());
    for (std::size_t l = 0; l < info().lights.size(); ++l) images.push_back(pca.reconstruct(static_cast<int>(l)));
    return images;
  }
  [[nodiscard]] bool concurrent_reads() const override { return true; }  // a file decoded on the CPU

 private:
  PvfReader reader_;
};

bool starts_with_exr_magic(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char magic[4] = {0, 0, 0, 0};
  f.read(reinterpret_cast<char*>(magic), 4);
  return f.gcount() == 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

}  // namespace

BtfFileKind detect_btf_kind(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return BtfFileKind::Missing;
  if (fs::is_directory(path, ec)) return BtfFileKind::ImageFolder;
  if (is_pvf_file(path)) return BtfFileKind::Pvf;
  if (starts_with_exr_magic(path)) return is_compressed_file(path) ? BtfFileKind::Compressed : BtfFileKind::OtherExr;
  std::ifstream f(path, std::ios::binary);
  unsigned char head[16] = {};
  f.read(reinterpret_cast<char*>(head), sizeof head);
  const auto sig = match_bonn_signature(head, static_cast<std::size_t>(f.gcount()));
  if (sig && sig->family == "DFMF") return BtfFileKind::Dfmf;
  return BtfFileKind::Other;
}

std::string to_string(BtfFileKind kind) {
  switch (kind) {
    case BtfFileKind::ImageFolder: return "image folder";
    case BtfFileKind::Dfmf: return "Bonn DFMF .btf";
    case BtfFileKind::Pvf: return "Bonn PVF .btf (per-view PCA)";
    case BtfFileKind::Compressed: return "vkbtf compressed BTF";
    case BtfFileKind::OtherExr: return "OpenEXR file that is not a vkbtf compressed BTF";
    case BtfFileKind::Other: return "unknown file";
    case BtfFileKind::Missing: return "missing";
  }
  return "unknown";
}

std::unique_ptr<BtfSource> open_btf_input(const fs::path& path) {
  switch (detect_btf_kind(path)) {
    case BtfFileKind::Pvf: return std::make_unique<PvfSource>(path);
    case BtfFileKind::Compressed: return std::make_unique<CompressedBtfSource>(path);
    case BtfFileKind::OtherExr:
      throw file_error(path,
                       "is an OpenEXR file but not a vkbtf compressed BTF (vkbtf.kind is missing or not 'compressed')");
    default: return open_btf(path);  // folders, DFMF, and the clear errors for everything else
  }
}

}  // namespace vkbtf
