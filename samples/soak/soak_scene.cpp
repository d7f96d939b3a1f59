// The soak run's materials (generated, compressed and synthesized on the CPU) and meshes.
#include "soak_scene.hpp"

#include <unistd.h>

#include "btf/generator/generator.hpp"
#include "compress/pca.hpp"
#include "io/mesh_builtin.hpp"
#include "synth/synthesize.hpp"

namespace fs = std::filesystem;

namespace vkbtf::soak {

namespace {

constexpr int kExemplar = 32;  // texels per side of the generated materials

fs::path compress_generated(const fs::path& folder, const std::string& material, std::uint32_t seed, int components) {
  GeneratedBtf btf(MaterialParams{material, seed, kExemplar}, test13(), test13(), gpu::ComputeBackend::Cpu);
  CompressOptions o;
  o.components = components;
  o.storage = Storage::Half;
  o.backend = gpu::ComputeBackend::Cpu;
  const fs::path out = folder / (material + ".exr");
  (void)compress_btf_to_file(btf, o, out);
  return out;
}

}  // namespace

SoakContent::SoakContent() {
  folder_ = fs::temp_directory_path() / ("vkbtf-soak-" + std::to_string(::getpid()));
  fs::remove_all(folder_);
  fs::create_directories(folder_);
  const fs::path leather = compress_generated(folder_, "leather", 3, 3);
  const fs::path weave = compress_generated(folder_, "weave", 5, 2);
  compressed_.push_back(std::make_unique<CompressedBtf>(leather));
  compressed_.push_back(std::make_unique<CompressedBtf>(weave));

  synth::SynthesizeOptions s;
  s.tile_size = 8;
  s.overlap = 1;
  s.tries = 8;
  s.backend = gpu::ComputeBackend::Cpu;
  s.pictures = false;
  s.quality = false;
  const fs::path tiles = folder_ / "leather-tiles.exr";
  (void)synth::synthesize_tile_set(leather, tiles, s);
  tile_sets_.push_back(std::make_unique<synth::TileSet>(tiles));

  for (const char* name : {"sphere", "torus", "plane", "knot", "bunny"}) {
    meshes_.push_back(make_builtin_mesh(name));
    meshes_.back().name = name;
  }
}

SoakContent::~SoakContent() {
  std::error_code ec;
  fs::remove_all(folder_, ec);
}

std::string SoakContent::material_name(std::size_t i) const {
  if (i < compressed_.size()) return compressed_[i]->path().filename().string();
  return tile_sets_[i - compressed_.size()]->path().filename().string();
}

render::MaterialGpu SoakContent::upload_material(const gpu::Context& ctx, std::size_t i) const {
  if (i < compressed_.size()) return render::MaterialGpu::from_compressed(ctx, *compressed_[i]);
  return render::MaterialGpu::from_tile_set(ctx, *tile_sets_[i - compressed_.size()]);
}

render::MeshGpu SoakContent::upload_mesh(const gpu::Context& ctx, std::size_t j) const {
  return render::upload_mesh(ctx, meshes_[j]);
}

}  // namespace vkbtf::soak
