// BTFs as folders of images in the Bonn/UTIA naming: ImageFolderSource reads them (flat or one
// folder per view, both name spellings of docs/input-formats.md), ImageFolderWriter writes
// DIR/tvTTT_pvPPP/tlTTT_plPPP_tvTTT_pvPPP.(png|exr).
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btf/dataset.hpp"

namespace vkbtf {

class AtomicOutput;

// The four angles (integer degrees, as written) that an image-folder file name carries.
struct ImageFolderName {
  long theta_light = 0, phi_light = 0, theta_view = 0, phi_view = 0;
};

// Parses one file name (no folder part) as ImageFolderSource does: an image extension (.png .jpg
// .jpeg .exr .hdr, any case) and `tl<digits>`, `pl<digits>`, `tv<digits>`, `pv<digits>` anywhere
// (the first match of each, at most 6 digits); nullopt when the file is not a BTF image.
[[nodiscard]] std::optional<ImageFolderName> parse_image_folder_name(const std::string& file_name);

// Reads every image whose file name carries tl<deg>, pl<deg>, tv<deg>, pv<deg> (anywhere in the
// name, any separators) in `folder` and its direct subfolders; other files are ignored. The view
// and light sets are built from the names (sorted by θ, then φ). The constructor checks that every
// (view, light) pair exists exactly once and reads the first image for the size; read_view checks
// that each image has that size.
class ImageFolderSource : public BtfSource {
 public:
  explicit ImageFolderSource(const std::filesystem::path& folder);
  [[nodiscard]] const BtfInfo& info() const override { return info_; }
  // The L images of one view, read on 2 threads.
  [[nodiscard]] std::vector<Image> read_view(std::size_t view) override;
  [[nodiscard]] Image read_image(std::size_t view, std::size_t light) override;
  [[nodiscard]] const std::filesystem::path& image_path(std::size_t view, std::size_t light) const;
  [[nodiscard]] bool concurrent_reads() const override { return true; }  // files decoded on the CPU

 private:
  Image read_checked(std::size_t view, std::size_t light) const;
  std::filesystem::path folder_;
  BtfInfo info_;
  std::vector<std::filesystem::path> paths_;  // [view * lights + light]
};

enum class ImageFolderFormat { Png8, Png16, Exr32 };

// Writes the folder through an AtomicOutput temporary folder; finish() checks that every view was
// written and moves it into place, replacing an old folder. Each view's L images are encoded on
// 2 threads. Throws vkbtf::Error if the direction sets have non-integer angles (names carry degrees).
class ImageFolderWriter : public BtfSink {
 public:
  ImageFolderWriter(std::filesystem::path folder, BtfInfo info, ImageFolderFormat format, int png_zlib_level = 1);
  ~ImageFolderWriter() override;
  ImageFolderWriter(const ImageFolderWriter&) = delete;
  ImageFolderWriter& operator=(const ImageFolderWriter&) = delete;

  void write_view(std::size_t view, const std::vector<Image>& images) override;
  void finish() override;
  // The temporary folder that finish() moves into place: sidecar files (a JSON description, a
  // contact sheet) written here land in the output folder atomically with the images.
  [[nodiscard]] const std::filesystem::path& staging_folder() const;

  // "tv030_pv060" and "tl000_pl000_tv030_pv060.png" (integer degrees, 3 digits).
  [[nodiscard]] static std::string view_folder_name(const Direction& view);
  [[nodiscard]] static std::string image_file_name(const Direction& view, const Direction& light,
                                                   ImageFolderFormat format);

 private:
  std::filesystem::path folder_;
  BtfInfo info_;
  ImageFolderFormat format_;
  int zlib_level_;
  std::unique_ptr<AtomicOutput> out_;
  std::vector<bool> written_;
  bool finished_ = false;
};

}  // namespace vkbtf
