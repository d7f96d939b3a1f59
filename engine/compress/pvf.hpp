// Bonn PVF files (`!PVF06FC`, docs/input-formats.md): per-view PCA in the eigen-texture layout, read
// and written view by view, and the lossless conversions PVF ↔ vkbtf compressed file.
#pragma once
#include <filesystem>
#include <memory>
#include <vector>

#include "btf/dataset.hpp"
#include "compress/pca.hpp"

namespace vkbtf {

// True when the file starts with a PVF signature (`!PVF06FC`, `!PVF06FCR`).
[[nodiscard]] bool is_pvf_file(const std::filesystem::path& path);

// Reads the header and indexes every view record at open, checking counts, sizes against the
// file length, and the layout (the per-texel light-field layout, the legacy magic-number variant
// and colour data other than RGB are refused by name). Values are read and checked (finite) per view.
class PvfReader {
 public:
  explicit PvfReader(const std::filesystem::path& path);
  ~PvfReader();
  PvfReader(const PvfReader&) = delete;
  PvfReader& operator=(const PvfReader&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const;
  // Directions in degrees (from the file's float radians, snapped to 0.001° when within 0.0001°).
  [[nodiscard]] const BtfInfo& info() const;
  [[nodiscard]] int components(std::size_t view) const;  // k of that view's record
  [[nodiscard]] int max_components() const;
  [[nodiscard]] int scalar_size(std::size_t view) const;  // 2, 4 or 8 bytes

  // View v as a ViewPca with `components` ≥ k components (the extra ones zero, counted as dropped,
  // like all-zero components in the file). Eigenvalues: the file's when they agree with
  // Σ_l W_lk² within 0.1 %, else Σ_l W_lk² (docs/input-formats.md: writers disagree on their scale); the
  // entries past k are 0. Values multiplied by the header's rgb_scale per channel when it is not 1.
  [[nodiscard]] ViewPca read_view(std::size_t view, int components) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Writes a PVF file through an AtomicOutput: header at open, then one record per view in view
// order; commit() renames it into place once every view is written.
class PvfWriter {
 public:
  // scalar_size 4 (float, lossless for vkbtf data) or 2 (half: rounds the weights).
  PvfWriter(const std::filesystem::path& target, const BtfInfo& info, int components, int scalar_size = 4);
  ~PvfWriter();
  PvfWriter(const PvfWriter&) = delete;
  PvfWriter& operator=(const PvfWriter&) = delete;

  void write_view(const ViewPca& pca);
  void commit();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// vkbtf compressed file → PVF (float scalars): mean, eigen-textures, weights and the first C
// eigenvalues carried exactly; the directions as float radians.
void convert_compressed_to_pvf(const std::filesystem::path& in, const std::filesystem::path& out);
// PVF → vkbtf compressed file: C = the largest k of any view, storage half when every mean and
// eigen-texture value is exactly a half (so vkbtf → PVF → vkbtf gives the same arrays), else float.
void convert_pvf_to_compressed(const std::filesystem::path& in, const std::filesystem::path& out);

}  // namespace vkbtf
