// synthesize_tile_set on the GPU scorer: the same search result, seams and atlas as the CPU
// scorer (the kept set and every overlap's d within float tolerance), no validation message; and
// the scorer `auto` picks (gpu/compute_backend.hpp), named in the report and the file's settings.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "gpu/compute_backend.hpp"
#include "gpu/gpu_test_context.hpp"
#include "synth/tileset_file.hpp"
#include "synth_files.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

// The small pebbles synthesis at ε = 0.3 on `backend` (on the test device) into `out`.
SynthesisReport synthesize_on(gpu::ComputeBackend backend, const std::filesystem::path& out) {
  SynthesizeOptions o = test::small_synthesis();
  o.epsilon = 0.3;
  o.backend = backend;
  o.gpu_context = &test::gpu_context();
  return synthesize_tile_set(test::compressed_material("pebbles"), out, o);
}

bool settings_name_backend(const std::filesystem::path& tiles, const std::string& backend) {
  return TileSet(tiles).header().settings.find("\"backend\": \"" + backend + "\"") != std::string::npos;
}

}  // namespace

TEST_CASE("synth synthesize: GPU scorer gives the CPU scorer's tile set", "[synth][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("synth-gpu");
  const SynthesisReport cpu = synthesize_on(gpu::ComputeBackend::Cpu, dir / "cpu.exr");
  const SynthesisReport gpu = synthesize_on(gpu::ComputeBackend::Gpu, dir / "gpu.exr");
  CHECK(gpu.kept_index == cpu.kept_index);
  CHECK(gpu.accepted_count == cpu.accepted_count);
  CHECK(gpu.diamonds == cpu.diamonds);
  for (std::size_t i = 0; i < 16; ++i) CHECK(gpu.overlaps[i].d == Approx(cpu.overlaps[i].d).epsilon(1e-4));
  const TileSet a(dir / "cpu.exr"), b(dir / "gpu.exr");
  CHECK(a.read_view(5).eigen == b.read_view(5).eigen);
  CHECK(cpu.backend == "cpu");
  CHECK(gpu.backend == "gpu");
  CHECK(gpu.backend_reason.find(ctx.device_name()) != std::string::npos);
  CHECK(settings_name_backend(dir / "cpu.exr", "cpu"));
  CHECK(settings_name_backend(dir / "gpu.exr", "gpu"));
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("synth synthesize: auto runs the scorer of the one backend rule, and the default is gpu", "[synth][gpu]") {
  CHECK(SynthesizeOptions{}.backend == gpu::ComputeBackend::Gpu);
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("synth-auto");
  const SynthesisReport cpu = synthesize_on(gpu::ComputeBackend::Cpu, dir / "cpu.exr");
  const SynthesisReport automatic = synthesize_on(gpu::ComputeBackend::Auto, dir / "auto.exr");
  const gpu::BackendChoice rule = gpu::choose_backend(gpu::ComputeBackend::Auto, &ctx);
  CHECK(automatic.backend == to_string(rule.backend));
  CHECK(automatic.backend_reason == rule.reason);
  CHECK(automatic.to_table().find("scorer: " + automatic.backend + ", auto: ") != std::string::npos);
  CHECK(settings_name_backend(dir / "auto.exr", automatic.backend));
  CHECK(automatic.kept_index == cpu.kept_index);
  CHECK(automatic.diamonds == cpu.diamonds);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
