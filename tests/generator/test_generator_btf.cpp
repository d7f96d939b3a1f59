// GeneratedBtf: its description, that its CPU images equal ProceduralMaterial::evaluate bit for
// bit, and that the GPU backend agrees with the CPU reference (no validation messages), under both
// lighting models and with the camera blur.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "btf/generator/generator.hpp"
#include "generator/generator_test_util.hpp"
#include "gpu/gpu_test_context.hpp"

using namespace vkbtf;

TEST_CASE("generator: GeneratedBtf describes itself and equals evaluate() exactly (CPU)", "[generator]") {
  const auto lighting = GENERATE(GeneratorLighting::Measured, GeneratorLighting::Direct);
  const double blur = GENERATE(0.0, 0.5);
  INFO("lighting " << lighting_name(lighting) << ", blur " << blur);
  const MaterialParams params{"pebbles", 1, 24, lighting, blur};
  GeneratedBtf btf(params, test13(), test13(), gpu::ComputeBackend::Cpu);
  const BtfInfo& info = btf.info();
  CHECK(info.width == 24);
  CHECK(info.height == 24);
  CHECK(info.image_count() == 169);
  CHECK(info.source == "generated:pebbles seed 1");
  CHECK(info.views == test13());
  for (const std::size_t v : {std::size_t{0}, std::size_t{5}, std::size_t{12}}) {
    const std::vector<Image> images = btf.read_view(v);
    REQUIRE(images.size() == 13);
    for (std::size_t l = 0; l < images.size(); ++l) {
      INFO("view " << v << ", light " << l);
      REQUIRE(vkbtf::test::bit_identical(images[l], btf.material().evaluate(info.views[v], info.lights[l])));
    }
  }
  // Other direction sets: the margins differ, the values do not.
  GeneratedBtf wide(params, bonn81(), DirectionSet("one", {{30, 60}}), gpu::ComputeBackend::Cpu);
  const std::size_t wide_view = *wide.info().views.find(30, 60), narrow = *info.views.find(30, 60);
  CHECK(vkbtf::test::bit_identical(wide.read_view(wide_view)[0], btf.read_view(narrow)[narrow]));
}

TEST_CASE("generator: the GPU backend equals the CPU reference", "[generator][gpu]") {
  gpu::Context& ctx = vkbtf::test::gpu_context();
  for (const auto lighting : {GeneratorLighting::Measured, GeneratorLighting::Direct})
    for (const std::string name : {"knit", "leather", "pebbles", "weave", "bump", "step"}) {
      INFO(name << ", " << lighting_name(lighting) << " lighting");
      GeneratedBtf gpu_btf({name, 2, 24, lighting}, test13(), test13(), gpu::ComputeBackend::Gpu, &ctx);
      GeneratedBtf cpu_btf({name, 2, 24, lighting}, test13(), test13(), gpu::ComputeBackend::Cpu);
      // Only the CPU backend may be read ahead on another thread (the GPU one shares the device).
      CHECK_FALSE(gpu_btf.concurrent_reads());
      CHECK(cpu_btf.concurrent_reads());
      test::BackendDifference diff;
      for (const std::size_t v : {std::size_t{0}, std::size_t{4}, std::size_t{9}}) {
        const auto g = gpu_btf.read_view(v), c = cpu_btf.read_view(v);
        REQUIRE(g.size() == c.size());
        for (std::size_t l = 0; l < g.size(); ++l) diff.add(g[l], c[l]);
      }
      INFO(diff.describe());
      CHECK(diff.within_tolerance());
      // Determinism on the device: the same view again is bit-identical.
      const auto first = gpu_btf.read_view(4), again = gpu_btf.read_view(4);
      for (std::size_t l = 0; l < first.size(); ++l) REQUIRE(vkbtf::test::bit_identical(first[l], again[l]));
    }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("generator: evaluate() varies continuously between sampled directions", "[generator]") {
  const ProceduralMaterial m({"leather", 4, 24});
  const Image at = m.evaluate({30, 60}, {45, 200});
  double mean = 0;
  for (float v : at.rgb) mean += v;
  mean /= double(at.rgb.size());
  // Half a degree away the image barely changes; a sampling step away (15°) it clearly does, and
  // by much more than 30 times the half-degree change would suggest if it were a jump.
  const double near = vkbtf::test::mean_abs_difference(at, m.evaluate({30.5, 60}, {45, 200.5}));
  const double far = vkbtf::test::mean_abs_difference(at, m.evaluate({45, 60}, {45, 215}));
  CHECK(near < 0.05 * mean);
  CHECK(far > 0.2 * mean);
  CHECK(far > 10 * near);
}
