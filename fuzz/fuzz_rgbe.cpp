// Fuzz target: the Radiance RGBE decoder (the project's own parser), straight from memory.
#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "io/rgbe.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  try {
    const vkbtf::Image img = vkbtf::decode_rgbe("input.hdr", bytes);
    if (img.rgb.size() != static_cast<std::size_t>(img.width) * img.height * 3) __builtin_trap();
  } catch (const vkbtf::Error&) {}
  return 0;
}
