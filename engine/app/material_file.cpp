// Opening a compressed BTF or a tile set by path, and its decompressed images.
#include "app/material_file.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "synth/tiling_output.hpp"

namespace vkbtf::app {

const DirectionSet& MaterialFile::views() const { return tiles ? tiles->header().views : compressed->info().views; }
const DirectionSet& MaterialFile::lights() const { return tiles ? tiles->header().lights : compressed->info().lights; }
int MaterialFile::components() const { return tiles ? tiles->components() : compressed->components(); }
double MaterialFile::texel_size_mm() const {
  return tiles ? tiles->header().texel_size_mm : compressed->info().texel_size_mm;
}

MaterialFile open_material_file(const std::filesystem::path& path) {
  VKBTF_CHECK(std::filesystem::exists(path), path.string() << ": file not found");
  MaterialFile m;
  m.path = path;
  if (synth::is_tile_set_file(path)) {
    m.tiles = std::make_unique<synth::TileSet>(path);
    return m;
  }
  if (!is_compressed_file(path)) {
    const std::string damage = openexr_damage(path);  // a truncated or corrupt OpenEXR file says so
    if (!damage.empty()) throw Error(damage);
    throw file_error(path, "not a vkbtf compressed BTF or tile set (vkbtf.kind = compressed | tileset)");
  }
  m.compressed = std::make_unique<CompressedBtf>(path);
  return m;
}

render::MaterialGpu upload_material(const gpu::Context& ctx, const MaterialFile& material) {
  return material.tiles ? render::MaterialGpu::from_tile_set(ctx, *material.tiles)
                        : render::MaterialGpu::from_compressed(ctx, *material.compressed);
}

namespace {
std::string describe(const Direction& d) {
  char b[64];
  std::snprintf(b, sizeof b, "%g,%g", d.theta_deg, d.phi_deg);
  return b;
}
}  // namespace

std::size_t match_direction(const DirectionSet& set, const Direction& want, const std::filesystem::path& file,
                            const char* what) {
  if (auto i = set.find(want.theta_deg, want.phi_deg, 0.05)) return *i;
  throw file_error(file, std::string("has no sampled ") + what + " direction at " + describe(want) +
                             " (within 0.05°); the nearest is " + describe(set[set.nearest(want)]));
}

Image decompress_image(const MaterialFile& material, const DecompressRequest& r) {
  if (material.tiles) {
    if (r.width == 0) throw file_error(material.path, "is a tile set: give --size WxH to evaluate its tiling");
    synth::check_tiling_size(r.out, r.width, r.height);
    const std::size_t v = match_direction(material.views(), r.view, material.path, "view");
    const std::size_t l = match_direction(material.lights(), r.light, material.path, "light");
    return synth::evaluate_tiling(*material.tiles, r.width, r.height, r.seed_given ? r.seed : material.tiles->seed(), v,
                                  l);
  }
  if (r.width != 0) throw file_error(material.path, "--size applies to tile sets only; this is not one");
  const std::size_t v = match_direction(material.views(), r.view, material.path, "view");
  const std::size_t l = match_direction(material.lights(), r.light, material.path, "light");
  return material.compressed->reconstruct(v, l);
}

}  // namespace vkbtf::app
