// Fuzz target: glTF 2.0 loading through the project's mesh loader (load_mesh on a temporary file:
// .glb when the bytes start with the binary magic, else .gltf; the project's glTF parser, with Draco and
// meshoptimizer behind it). A mesh that loads must pass validate_mesh. Only vkbtf::Error is acceptable.
#include <cstdint>
#include <cstring>

#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const auto path = vkbtf::fuzz::write_input(binary ? "input.glb" : "input.gltf", data, size);
  try {
    const vkbtf::Mesh mesh = vkbtf::load_mesh(path.string());
    try {
      vkbtf::validate_mesh(mesh, path.string());
    } catch (const vkbtf::Error&) {
      __builtin_trap();  // the loader returned a mesh that breaks its own contract
    }
  } catch (const vkbtf::Error&) {}
  return 0;
}
