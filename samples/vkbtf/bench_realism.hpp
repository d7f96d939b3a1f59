// The realism rows of `vkbtf bench`: for every built-in material at two sizes, generated at
// bonn81 (with the default measured lighting unless told otherwise), the largest near-black share over the images at
// view θ = 0° under lights at θ 60°–75°, and the compression error and mean PSNR at C = 5 and 16.
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

#include "btf/generator/generator.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::cli {

// Prints its table on stdout and returns its JSON rows. `scratch` is a folder for the compressed files.
nlohmann::json bench_realism(gpu::Context& ctx, bool quick, GeneratorLighting lighting, double camera_blur,
                             const std::filesystem::path& scratch);

}  // namespace vkbtf::cli
