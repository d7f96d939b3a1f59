// `vkbtf compress` as a function: per-view PCA of any dataset into a compressed file at `out`
// with the command's settings given by name (backend auto | gpu | cpu, storage half | float).
#pragma once
#include <filesystem>
#include <string>

#include "btf/dataset.hpp"
#include "compress/report.hpp"

namespace vkbtf::app {

// C is checked against the source's light count first (vkbtf::Error "INPUT: components must be
// in 1..L-1 (L = n)"); the GPU backend makes its own device (auto looks at the device itself and
// takes the CPU kernels without one). `verify` rebuilds every image from the stored file for the
// report (CompressOptions::verify). Progress is labelled "compress".
[[nodiscard]] CompressReport compress_source(BtfSource& source, const std::filesystem::path& input,
                                             const std::filesystem::path& out, int components,
                                             const std::string& backend, const std::string& storage,
                                             bool verify = false);

}  // namespace vkbtf::app
