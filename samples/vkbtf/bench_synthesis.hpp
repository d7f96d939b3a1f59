// The synthesis rows of `vkbtf bench`: the whole synthesize stage at the target size with time per
// stage, the GPU/CPU ratio of the overlap-error evaluation measured in the same run, and the
// quality figures of all four materials (knit and weave reported, not gated).
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::cli {

// Prints its table on stdout and returns its JSON (rows, ratio, quality). `scratch` is an empty
// folder for the generated inputs.
nlohmann::json bench_synthesis(gpu::Context& ctx, bool quick, const std::filesystem::path& scratch);

}  // namespace vkbtf::cli
