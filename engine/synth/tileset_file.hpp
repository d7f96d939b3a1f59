// The vkbtf tile-set file (docs/tileset-format.md): a multi-part OpenEXR file with, per view, the
// Wei atlas (4T × 4T) of the mean and the C eigen-textures, and a last `weights` part with the
// weights and eigenvalues copied from the compressed source; the header holds what rendering
// needs (directions, T, colours, hash seed and version, diamonds, source). TileSetWriter streams
// it view by view through an AtomicOutput; TileSet reads it with full validation.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "btf/dataset.hpp"
#include "compress/pca.hpp"
#include "core/image.hpp"
#include "synth/tile_geometry.hpp"

namespace vkbtf::synth {

// Version of the tiling hash (tiling.hpp's fmix32 edge hash); a reader refuses other versions.
inline constexpr int kTileHashVersion = 1;
inline constexpr int kTileColours = 2;

// Everything a tile-set file says besides the atlas pixels.
struct TileSetHeader {
  int tile_size = 0;  // T; the atlas is 4T × 4T
  int overlap = 0;
  double epsilon = 0;
  int colours = kTileColours;  // per edge direction
  std::uint64_t seed = 1;      // the default seed of the hashed tiling
  int hash_version = kTileHashVersion;
  DiamondSet diamonds;  // centres in the exemplar
  int exemplar_width = 0, exemplar_height = 0;
  DirectionSet views, lights;
  int components = 0;  // C
  Storage storage = Storage::Half;
  std::string source;               // the compressed file synthesized from
  std::string source_btf;           // what that file was compressed from (its vkbtf.source)
  double texel_size_mm = 0;         // the exemplar's texel size in mm (0: unknown), kept by atlas and tilings
  std::string settings;             // the synthesis settings, JSON
  std::vector<float> weights;       // β[view][light][k], index (view·L + light)·C + k
  std::vector<double> eigenvalues;  // L per view, [view][j]
  std::vector<int> dropped;         // per view

  [[nodiscard]] int atlas_size() const { return 4 * tile_size; }
};

// The atlas layers of one view: mean and eigen-textures, each 4T × 4T × 3 floats (RGB
// interleaved, row 0 at the top); eigen-texture k at eigen[k·P …], P = 16·T²·3.
struct AtlasLayers {
  std::vector<float> mean;
  std::vector<float> eigen;
};

class TileSetWriter {
 public:
  // Opens a temporary next to `target` with every part's header; vkbtf::Error on inconsistent sizes.
  TileSetWriter(const std::filesystem::path& target, TileSetHeader header);
  ~TileSetWriter();
  TileSetWriter(const TileSetWriter&) = delete;
  TileSetWriter& operator=(const TileSetWriter&) = delete;

  [[nodiscard]] const TileSetHeader& header() const;
  // Writes view v's atlas part (values are rounded to the storage precision). Each view once.
  void write_view(std::size_t view, const AtlasLayers& layers);
  // Writes the weights part and closes the file, still under its temporary name (returned): a
  // complete tile set that can be opened before it is committed. Once.
  const std::filesystem::path& finish();
  // finish() if not done, then renames the file over the target; returns its size in bytes.
  std::size_t commit();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// A tile-set file, opened with full validation (kind, version, hash version, every attribute,
// part names and shapes, channel sets and types, diamonds within the exemplar, the weights part,
// truncation). Every problem is a vkbtf::Error "PATH: problem"; a compressed BTF given here is
// "PATH: is a compressed BTF, not a tile set". Not thread-safe (reads share one open file).
class TileSet {
 public:
  explicit TileSet(const std::filesystem::path& path);
  ~TileSet();
  TileSet(TileSet&&) noexcept;
  TileSet& operator=(TileSet&&) noexcept;

  [[nodiscard]] const std::filesystem::path& path() const;
  [[nodiscard]] const TileSetHeader& header() const;
  [[nodiscard]] int format_version() const;
  [[nodiscard]] int tile_size() const { return header().tile_size; }
  [[nodiscard]] int atlas_size() const { return header().atlas_size(); }
  [[nodiscard]] int components() const { return header().components; }
  [[nodiscard]] std::size_t view_count() const { return header().views.size(); }
  [[nodiscard]] std::size_t light_count() const { return header().lights.size(); }
  [[nodiscard]] std::uint64_t seed() const { return header().seed; }
  [[nodiscard]] float weight(std::size_t view, std::size_t light, int k) const;

  // View v's atlas layers as stored (finite values checked).
  [[nodiscard]] AtlasLayers read_view(std::size_t view) const;
  // The atlas decompressed at one direction pair: m + Σ_k β(v,l,k) E_k in float, k = 1..C in order
  // (the compressed file's arithmetic).
  [[nodiscard]] Image reconstruct_atlas(std::size_t view, std::size_t light) const;
  // A few lines for `vkbtf info`: kind and versions, T, colours, seed, atlas size, directions,
  // components and storage, sizes in bytes, exemplar and diamonds, texel size, source and settings.
  [[nodiscard]] std::string summary_text() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// m + Σ_k β_k E_k per value, in float, k in order; `values` P floats per layer.
[[nodiscard]] Image reconstruct_layers(int width, int height, const AtlasLayers& layers, const float* betas,
                                       int components);

// True when `path` is an OpenEXR file whose first part says vkbtf.kind = tileset (never throws).
[[nodiscard]] bool is_tile_set_file(const std::filesystem::path& path);

}  // namespace vkbtf::synth
