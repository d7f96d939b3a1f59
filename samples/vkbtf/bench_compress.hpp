// The compression rows of `vkbtf bench`: decoding the generated PNG folder alone with the
// compressor's reader, compressing it on each backend, the CPU Gram kernel against the peak of a
// single-precision rank-k update of the same shape, and peak resident memory (docs/performance.md).
#pragma once
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_row.hpp"
#include "compress/pca.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::cli {

// Decode-only and compress rows of `folder` (appended to `rows`); returns the JSON figures
// (stages, compress_over_decode, gram GFLOPS and peak, memory). `scratch` takes the outputs.
nlohmann::json bench_compress_folder(gpu::Context& ctx, const std::filesystem::path& folder,
                                     const std::filesystem::path& scratch, std::vector<Row>& rows);

// Compresses `folder` at C = 5 on `backend` and returns its row (the peak resident memory of that
// compression alone); `stages` takes its times and report figures under the row's key.
Row bench_compress_one(const std::filesystem::path& folder, const std::filesystem::path& out,
                       gpu::ComputeBackend backend, gpu::Context* ctx, nlohmann::json& stages, const std::string& key);

}  // namespace vkbtf::cli
