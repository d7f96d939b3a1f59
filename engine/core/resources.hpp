// Process resource readings for reports and benchmarks: peak and current resident memory.
#pragma once
#include <cstddef>

namespace vkbtf {

// Peak resident set size of this process in bytes (VmHWM), 0 if unknown.
[[nodiscard]] std::size_t peak_resident_bytes();
// Current resident set size in bytes (VmRSS), 0 if unknown.
[[nodiscard]] std::size_t current_resident_bytes();
// Resets the peak so a later reading covers only what follows (Linux: /proc/self/clear_refs); false if not possible.
bool reset_peak_resident();

// False in a build with AddressSanitizer: its quarantine keeps freed memory resident for a while
// (up to 256 MiB by default), so growth of resident memory says nothing about leaks there.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kResidentMemoryFollowsFrees = false;
#else
inline constexpr bool kResidentMemoryFollowsFrees = true;
#endif

}  // namespace vkbtf
