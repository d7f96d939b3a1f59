// Fuzz target: read_image_file (format sniffed from the bytes) on a temporary file. Built three
// times, as fuzz_png, fuzz_jpeg and fuzz_exr: the same code, each run from its own format's seeds
// (libpng, stb_image and OpenEXR behind the project's wrappers and limits).
#include <cstdint>

#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vkbtf::fuzz::write_input("input.img", data, size);
  try {
    const vkbtf::Image img = vkbtf::read_image_file(path);
    if (img.rgb.size() != static_cast<std::size_t>(img.width) * img.height * 3) __builtin_trap();
  } catch (const vkbtf::Error&) {}
  return 0;
}
