// The vkbtf compressed BTF file (docs/compressed-format.md): a multi-part OpenEXR file with one
// part per view (mean + eigen-textures) and a last `weights` part. CompressedWriter streams it
// view by view through an AtomicOutput; CompressedBtf reads it with full validation;
// CompressedBtfSource presents the decompressed BTF as a dataset.
#pragma once
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "btf/dataset.hpp"
#include "compress/pca.hpp"
#include "core/image.hpp"

namespace vkbtf {

// What a compressed file's headers say (fixed when the file is opened for writing).
struct CompressedHeader {
  BtfInfo info;        // sizes, both direction sets (degrees), source
  int components = 0;  // C
  Storage storage = Storage::Half;
  std::string settings;  // the compressor's settings, JSON text
};

class CompressedWriter {
 public:
  // Opens a temporary next to `target` with every part's header. vkbtf::Error if the folder is
  // not writable or the header is inconsistent (C out of 1..L−1, empty sizes).
  CompressedWriter(const std::filesystem::path& target, CompressedHeader header);
  ~CompressedWriter();
  CompressedWriter(const CompressedWriter&) = delete;
  CompressedWriter& operator=(const CompressedWriter&) = delete;

  [[nodiscard]] const CompressedHeader& header() const;
  [[nodiscard]] const std::filesystem::path& target() const;

  // Writes view v's part now (mean and eigen-textures) and keeps its weights and eigenvalues for
  // the weights part. Each view exactly once, in any order.
  void write_view(std::size_t view, const ViewPca& pca);
  // Writes the weights part, closes the file and renames it over the target. Every view must
  // have been written. Returns the file's size in bytes.
  std::size_t commit();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// A compressed file, opened with full validation: kind, version, part count and names, channel
// sets and types, sizes, direction lists, weights part shape, finite weights and eigenvalues,
// every part complete (truncation is caught at open). Pixel values of a view are checked for
// finiteness when that view is read. Every problem is a vkbtf::Error "PATH: problem".
// Not thread-safe: reads share one open file.
class CompressedBtf {
 public:
  explicit CompressedBtf(const std::filesystem::path& path);
  ~CompressedBtf();
  CompressedBtf(CompressedBtf&&) noexcept;
  CompressedBtf& operator=(CompressedBtf&&) noexcept;

  [[nodiscard]] const std::filesystem::path& path() const;
  [[nodiscard]] const CompressedHeader& header() const;
  [[nodiscard]] const BtfInfo& info() const { return header().info; }
  [[nodiscard]] int components() const { return header().components; }
  [[nodiscard]] Storage storage() const { return header().storage; }
  [[nodiscard]] int format_version() const;

  // One view's basis, read from its part: mean and C eigen-textures as images (values as stored).
  struct ViewBasis {
    Image mean;
    std::vector<Image> eigen;
  };
  [[nodiscard]] ViewBasis read_view(std::size_t view) const;
  // The same basis as a ViewPca (weights, eigenvalues and dropped count filled in).
  [[nodiscard]] ViewPca read_view_pca(std::size_t view) const;

  // β(view, light, k), k < C.
  [[nodiscard]] float weight(std::size_t view, std::size_t light, int k) const;
  // All weights, [view][light][k] flattened: index (view·L + light)·C + k.
  [[nodiscard]] const std::vector<float>& weights() const;
  // The L eigenvalues of view v's Gram matrix, descending.
  [[nodiscard]] std::vector<double> eigenvalues(std::size_t view) const;
  [[nodiscard]] int dropped(std::size_t view) const;
  // ‖X_v‖_F² and ‖X_v − X̂_v‖_F² as measured by the compressor (the error is known from the file).
  [[nodiscard]] double view_energy(std::size_t view) const;
  [[nodiscard]] double view_squared_error(std::size_t view) const;
  // Global relative error ‖X − X̂‖_F / ‖X‖_F recorded when the file was written.
  [[nodiscard]] double relative_error() const;

  // Decompresses one image (reads the view's part).
  [[nodiscard]] Image reconstruct(std::size_t view, std::size_t light) const;

  // For `vkbtf info FILE`: kind, version, sizes, both direction lists, C, storage, source,
  // settings, dropped components and the recorded error (when known), as text and as JSON.
  [[nodiscard]] std::string summary_text() const;
  [[nodiscard]] std::string summary_json() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// True when `path` is an OpenEXR file whose first part says vkbtf.kind = compressed (no full
// validation; never throws).
[[nodiscard]] bool is_compressed_file(const std::filesystem::path& path);

// For a file that starts with the OpenEXR magic number but cannot be opened as (multi-part)
// OpenEXR, e.g. a truncated one: "PATH: problem" as the readers of compressed files and tile sets
// would report it. Empty when the file opens, or is not an OpenEXR file at all (never throws).
[[nodiscard]] std::string openexr_damage(const std::filesystem::path& path);

// The decompressed BTF as a dataset: read_view(v) reconstructs the L images of view v.
class CompressedBtfSource : public BtfSource {
 public:
  explicit CompressedBtfSource(const std::filesystem::path& path);
  [[nodiscard]] const BtfInfo& info() const override { return file_.info(); }
  [[nodiscard]] std::vector<Image> read_view(std::size_t view) override;
  [[nodiscard]] Image read_image(std::size_t view, std::size_t light) override;
  [[nodiscard]] const CompressedBtf& file() const { return file_; }
  [[nodiscard]] bool concurrent_reads() const override { return true; }  // one open file, one call at a time

 private:
  CompressedBtf file_;
};

}  // namespace vkbtf
