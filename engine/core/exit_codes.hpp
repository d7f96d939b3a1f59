// The exit codes of the vkbtf programs (docs/design.md §2), shared by the programs and the tests.
#pragma once

namespace vkbtf {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // bad input or a failure while running
inline constexpr int kExitUsage = 2;       // bad command line
inline constexpr int kExitValidation = 3;  // a Vulkan validation message arrived (VKBTF_VALIDATION=1)

}  // namespace vkbtf
