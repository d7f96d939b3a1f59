// Fuzz target: the Bonn DFMF reader. Bytes -> a temporary .btf -> DfmfSource, then the first and
// the last view are decoded. Only vkbtf::Error is an acceptable outcome of bad bytes.
#include <cstdint>

#include "btf/dfmf.hpp"
#include "core/error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vkbtf::fuzz::write_input("input.btf", data, size);
  try {
    vkbtf::DfmfSource source(path);
    const auto& info = source.info();
    if (info.views.size() > 0) {
      (void)source.read_view(0);
      (void)source.read_image(info.views.size() - 1, info.lights.size() - 1);
    }
  } catch (const vkbtf::Error&) {}
  return 0;
}
