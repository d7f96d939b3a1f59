// The soak run's content: small generated materials (two compressed BTFs and one tile set made from
// one of them, all on the CPU in a private temporary folder) kept on the host, and the built-in
// meshes; a "segment" uploads one material and one mesh, and releases them when it ends.
#pragma once
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "compress/compressed_file.hpp"
#include "io/mesh.hpp"
#include "render/material_gpu.hpp"
#include "render/renderer.hpp"
#include "synth/tileset_file.hpp"

namespace vkbtf::soak {

class SoakContent {
 public:
  // Writes the material files into a fresh folder under the system temporary folder (removed by
  // the destructor) and reads them back; vkbtf::Error on any failure.
  SoakContent();
  ~SoakContent();
  SoakContent(const SoakContent&) = delete;
  SoakContent& operator=(const SoakContent&) = delete;

  [[nodiscard]] std::size_t material_count() const { return compressed_.size() + tile_sets_.size(); }
  [[nodiscard]] std::size_t mesh_count() const { return meshes_.size(); }
  [[nodiscard]] std::string material_name(std::size_t i) const;
  [[nodiscard]] const std::string& mesh_name(std::size_t i) const { return meshes_[i].name; }

  // Material i (compressed ones first, then tile sets) and mesh j uploaded to the GPU.
  [[nodiscard]] render::MaterialGpu upload_material(const gpu::Context& ctx, std::size_t i) const;
  [[nodiscard]] render::MeshGpu upload_mesh(const gpu::Context& ctx, std::size_t j) const;

 private:
  std::filesystem::path folder_;
  std::vector<std::unique_ptr<CompressedBtf>> compressed_;
  std::vector<std::unique_ptr<synth::TileSet>> tile_sets_;
  std::vector<Mesh> meshes_;
};

}  // namespace vkbtf::soak
