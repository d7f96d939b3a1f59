// Fuzz target: the vkbtf compressed BTF reader (multi-part OpenEXR behind CompressedBtf's checks).
// Bytes -> a temporary .exr -> CompressedBtf (full validation at open), the summary, then the first
// view's basis and one reconstructed image of the last view. Only vkbtf::Error is acceptable.
#include <cstdint>

#include "compress/compressed_file.hpp"
#include "core/error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vkbtf::fuzz::write_input("input.exr", data, size);
  try {
    const vkbtf::CompressedBtf file(path);
    (void)file.summary_text();
    (void)file.summary_json();
    const vkbtf::BtfInfo& info = file.info();
    const vkbtf::ViewPca pca = file.read_view_pca(0);
    if (pca.mean.size() != info.texels() * 3) __builtin_trap();
    const vkbtf::Image img = file.reconstruct(info.views.size() - 1, info.lights.size() - 1);
    if (img.width != info.width || img.height != info.height) __builtin_trap();
  } catch (const vkbtf::Error&) {}
  return 0;
}
