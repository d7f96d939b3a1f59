// OpenEXR through the OpenEXR 3 C++ API (internal to the engine: engine/io, and the header check
// for the multi-part readers of compressed files and tile sets).
#pragma once
#include <cstdint>
#include <filesystem>

#include "core/image.hpp"

namespace vkbtf {

[[nodiscard]] Image read_exr_file(const std::filesystem::path& path);
void write_exr_file(const std::filesystem::path& path, const Image& image, bool half);

// Walks the OpenEXR header(s) of `path` (single- or multi-part) the way OpenEXR 3.1 reads them and
// throws vkbtf::Error "PATH: corrupt OpenEXR header (...)" when an attribute declares more bytes
// than the file holds, or a value of a known type whose length is not its declared size (see
// exr_header_check.cpp). The library allocates sizes read from the header before it reads the
// bytes, so every OpenEXR reader in the engine calls this first.
void check_exr_attribute_sizes(const std::filesystem::path& path, std::uintmax_t file_size);

}  // namespace vkbtf
