// A material of either kind opened by path: a vkbtf compressed BTF or a tile set, what `vkbtf
// render` and `decompress` read and every host renders; its GPU upload; one decompressed image
// at sampled directions, as `vkbtf decompress` writes it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>

#include "compress/compressed_file.hpp"
#include "gpu/context.hpp"
#include "render/material_gpu.hpp"
#include "synth/tileset_file.hpp"

namespace vkbtf::app {

struct MaterialFile {
  std::filesystem::path path;
  std::unique_ptr<CompressedBtf> compressed;  // exactly one of the two is set
  std::unique_ptr<synth::TileSet> tiles;

  [[nodiscard]] bool is_tile_set() const { return tiles != nullptr; }
  [[nodiscard]] const DirectionSet& views() const;
  [[nodiscard]] const DirectionSet& lights() const;
  [[nodiscard]] int components() const;
  [[nodiscard]] double texel_size_mm() const;
};

// Opens `path` with full validation. vkbtf::Error "PATH: file not found", the OpenEXR damage of a
// truncated file, or "PATH: not a vkbtf compressed BTF or tile set (...)".
[[nodiscard]] MaterialFile open_material_file(const std::filesystem::path& path);

// The material on the GPU (MaterialGpu::from_compressed or from_tile_set).
[[nodiscard]] render::MaterialGpu upload_material(const gpu::Context& ctx, const MaterialFile& material);

// The index of `want` in `set` (within 0.05°); vkbtf::Error "FILE: has no sampled WHAT direction
// at T,P (within 0.05°); the nearest is T,P" otherwise.
[[nodiscard]] std::size_t match_direction(const DirectionSet& set, const Direction& want,
                                          const std::filesystem::path& file, const char* what);

// What `vkbtf decompress --view --light [--size --seed]` writes: a compressed file's image at the
// sampled pair, or a tile set's hashed tiling of width × height (seed: `seed_given` ? seed : the
// tile set's). A size given for a compressed file, or none for a tile set, is a vkbtf::Error.
struct DecompressRequest {
  Direction view, light;
  int width = 0, height = 0;  // 0: not given
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::filesystem::path out;  // named in the size-limit error of a tiling
};
[[nodiscard]] Image decompress_image(const MaterialFile& material, const DecompressRequest& request);

}  // namespace vkbtf::app
