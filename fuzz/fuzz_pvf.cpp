// Fuzz target: the Bonn PVF reader. Bytes -> a temporary .btf -> PvfReader, then the first and the
// last view records are read in full. Only vkbtf::Error is an acceptable outcome of bad bytes.
#include <cstdint>

#include "compress/pvf.hpp"
#include "core/error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vkbtf::fuzz::write_input("input.btf", data, size);
  try {
    const vkbtf::PvfReader reader(path);
    const std::size_t views = reader.info().views.size();
    const int c = reader.max_components();
    for (const std::size_t v : {std::size_t{0}, views - 1}) {
      const vkbtf::ViewPca pca = reader.read_view(v, c);
      const std::size_t p = static_cast<std::size_t>(pca.width) * pca.height * 3;
      if (pca.mean.size() != p || pca.eigen.size() != p * static_cast<std::size_t>(c) ||
          pca.weights.size() != reader.info().lights.size() * static_cast<std::size_t>(c))
        __builtin_trap();
    }
  } catch (const vkbtf::Error&) {}
  return 0;
}
