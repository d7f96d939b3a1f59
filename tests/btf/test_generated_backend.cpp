// The generator under the engine's one backend choice: `auto` follows gpu::choose_backend's rule
// on the context it is given (the generator opens no device of its own).
#include <catch2/catch.hpp>

#include "btf/generator/generator.hpp"
#include "gpu/context.hpp"
#include "gpu/gpu_test_context.hpp"

using namespace vkbtf;

TEST_CASE("generated btf: auto without a context is the CPU backend", "[btf]") {
  GeneratedBtf btf(MaterialParams{"pebbles", 1, 8}, test13(), test13(), gpu::ComputeBackend::Auto);
  CHECK(btf.backend() == gpu::ComputeBackend::Cpu);
  CHECK(btf.concurrent_reads());
}

TEST_CASE("generated btf: auto on a context picks by its device type and renders the images of that backend",
          "[btf][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  const gpu::ComputeBackend expected = gpu::choose_backend(gpu::ComputeBackend::Auto, &ctx).backend;
  GeneratedBtf automatic(MaterialParams{"pebbles", 1, 8}, test13(), test13(), gpu::ComputeBackend::Auto, &ctx);
  GeneratedBtf chosen(MaterialParams{"pebbles", 1, 8}, test13(), test13(), expected, &ctx);
  CHECK(automatic.backend() == expected);
  const std::vector<Image> a = automatic.read_view(3), b = chosen.read_view(3);
  REQUIRE(a.size() == b.size());
  for (std::size_t l = 0; l < a.size(); ++l) CHECK(a[l].rgb == b[l].rgb);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
