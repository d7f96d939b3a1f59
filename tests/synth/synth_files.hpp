// Small compressed materials for the synthesis tests: a generated BTF (64², test13 directions,
// CPU generator) compressed at C = 5 (half storage, CPU PCA) into a process-wide scratch folder,
// once per material; and a small tile set synthesized from one (CPU scorer).
#pragma once
#include <filesystem>
#include <map>
#include <string>

#include "btf/generator/generator.hpp"
#include "compress/pca.hpp"
#include "support.hpp"
#include "synth/synthesize.hpp"

namespace vkbtf::test {

inline ScratchDir& synth_scratch() {
  static ScratchDir dir("synth-files");
  return dir;
}

// FILE.exr of `material` (knit, leather, pebbles, weave), 64² × test13 × test13, C = 5.
inline std::filesystem::path compressed_material(const std::string& material, int size = 64) {
  static std::map<std::string, std::filesystem::path> made;
  const std::string key = material + "-" + std::to_string(size);
  if (auto it = made.find(key); it != made.end()) return it->second;
  const std::filesystem::path out = synth_scratch() / (key + ".exr");
  GeneratedBtf source(MaterialParams{material, 1, size}, test13(), test13(), gpu::ComputeBackend::Cpu);
  CompressOptions options;
  options.components = 5;
  options.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(source, options, out);
  made[key] = out;
  return out;
}

inline synth::SynthesizeOptions small_synthesis(int tile_size = 16) {
  synth::SynthesizeOptions o;
  o.tile_size = tile_size;
  o.overlap = tile_size / 8;
  o.tries = 64;
  o.seed = 3;
  o.backend = gpu::ComputeBackend::Cpu;
  o.pictures = false;
  o.quality = false;
  return o;
}

}  // namespace vkbtf::test
