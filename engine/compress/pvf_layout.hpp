// Constants of the Bonn PVF layout (docs/input-formats.md) shared by its reader and writer. Internal.
#pragma once
#include <cstdint>

namespace vkbtf::pvf_layout {

inline constexpr char kSignature[] = "!PVF06FC";  // 8 bytes; "!PVF06FCR" adds rotation matrices
inline constexpr std::uint32_t kLegacyMagic = 301074;
inline constexpr std::uint32_t kMetaVersion = 4;    // the meta-block version vkbtf writes
inline constexpr std::uint32_t kMaxCount = 100000;  // views, lights

}  // namespace vkbtf::pvf_layout
