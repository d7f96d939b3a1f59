// The `weights` part of the compressed file (docs/compressed-format.md), which the tile-set file
// (docs/tileset-format.md) stores unchanged: its shape, its names, and writing and reading it with
// full validation. Owned by compress/; later stages include it, never the reverse.
#pragma once
#include <OpenEXR/ImfForward.h>
#include <OpenEXR/ImfHeader.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

namespace vkbtf {

class AtomicOutput;

inline constexpr const char* kWeightsPart = "weights";
inline constexpr const char* kWeightsChannel = "Y";

// The weights part: one FLOAT channel Y, width max(L, 3), height V·(C + 2). For view v, rows
// v·(C+2) + k (k < C) hold β(v, l, k) in column l; row v·(C+2) + C the L eigenvalues (column
// j = λ_{j+1}); row v·(C+2) + C + 1 columns 0, 1, 2 = dropped count, ‖X_v‖_F², ‖X_v − X̂_v‖_F².
inline std::size_t weights_width(std::size_t lights) { return std::max<std::size_t>(lights, 3); }
inline std::size_t weights_height(std::size_t views, int components) {
  return views * (static_cast<std::size_t>(components) + 2);
}
inline std::size_t weights_row(std::size_t view, int components, int row_in_view) {
  return view * (static_cast<std::size_t>(components) + 2) + static_cast<std::size_t>(row_in_view);
}

// What the weights part holds, in the library's logical order.
struct WeightsPart {
  std::vector<float> weights;         // β[view][light][k], index (view·L + light)·C + k
  std::vector<double> eigenvalues;    // L per view, [view][j]
  std::vector<int> dropped;           // per view
  std::vector<double> energy;         // per view, ‖X_v‖_F²
  std::vector<double> squared_error;  // per view, ‖X_v − X̂_v‖_F²

  // Every vector sized for `views` × `lights` × `components`, all zero.
  static WeightsPart zeros(std::size_t views, std::size_t lights, int components);
};

// What row v·(C+2) + C + 1 carries: the compressed file's full per-view record, or (the tile
// set) the dropped count alone, with columns 1 and 2 written as 0 and not read.
enum class ViewRecord { DroppedEnergyError, DroppedOnly };

// The weights part's header: named `weights`, the given display window (shared by every part of
// a multi-part file), its own data window, scan lines, no compression.
[[nodiscard]] Imf::Header weights_part_header(int display_width, int display_height, std::size_t views,
                                              std::size_t lights, int components);

// Writes `data` as part `part` of `file` (whose header came from weights_part_header). With
// ViewRecord::DroppedOnly, energy and squared_error are not written (those cells are 0).
// The sizes must match (vkbtf::Error otherwise); OpenEXR's exceptions pass through.
void write_weights_part(Imf::MultiPartOutputFile& file, int part, const WeightsPart& data, std::size_t views,
                        std::size_t lights, int components, ViewRecord record);

// The end of writing a file whose last part is the weights part: writes `data` as part `part`,
// closes `file` and renames `out`'s temporary over its target; returns the file's size in bytes
// (0 if unknown). A failure is a vkbtf::Error "TARGET: writing the weights part failed: …".
std::size_t finish_with_weights_part(std::unique_ptr<Imf::MultiPartOutputFile>& file, AtomicOutput& out, int part,
                                     const WeightsPart& data, std::size_t views, std::size_t lights, int components,
                                     ViewRecord record);
// The same without the rename: `out`'s temporary is then a complete file, not yet under its name.
void close_with_weights_part(std::unique_ptr<Imf::MultiPartOutputFile>& file, const AtomicOutput& out, int part,
                             const WeightsPart& data, std::size_t views, std::size_t lights, int components,
                             ViewRecord record);

// Reads and validates part `part` of `file` as the weights part: name, shape, the one float
// channel, completeness, finite values, non-negative eigenvalues, valid per-view records. Any
// problem is a vkbtf::Error "PATH: …". With ViewRecord::DroppedOnly, energy and squared_error
// come back 0.
[[nodiscard]] WeightsPart read_weights_part(Imf::MultiPartInputFile& file, int part, const std::filesystem::path& path,
                                            std::size_t views, std::size_t lights, int components, ViewRecord record);

}  // namespace vkbtf
