// The render rows of `vkbtf bench`: frames per second of the BTF shader (deferred, the default of
// `vkbtf render`, and forward, the path a host embeds) and, in the same run, of a one-fetch
// Lambert shader on the same mesh and view; the profile of the deferred tile-set frame; the
// triplanar mapping; the tile set under the procedural sky.
#pragma once
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_row.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::cli {

// Prints its lines on stdout, adds its figures to `extra` (the JSON keys of docs/performance.md)
// and returns the table's rows. `scratch` is an empty folder for the generated inputs.
std::vector<Row> bench_render(gpu::Context& ctx, bool quick, const std::filesystem::path& scratch,
                              nlohmann::json& extra);

}  // namespace vkbtf::cli
