// The renderer's pipeline cache: a renderer built with a cache renders the same image as one
// without; the cache saved to a file (atomically) reloads for this device and renders the same
// image again; a file of another device/driver, a truncated or absent file give an empty cache.
#include <catch2/catch.hpp>

#include <cstring>

#include "compress/compressed_file.hpp"
#include "gpu/gpu_test_context.hpp"
#include "gpu/pipeline_cache.hpp"
#include "io/mesh_builtin.hpp"
#include "render/headless.hpp"
#include "render_test_support.hpp"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

TEST_CASE("render pipeline cache: save, reload and render identically", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_pipeline_cache");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 16, test13(), 3, Storage::Half);
  const CompressedBtf file(path);
  const MaterialGpu material = MaterialGpu::from_compressed(ctx, file);
  const Mesh sphere = make_builtin_mesh("sphere");
  SceneParams scene;
  scene.width = scene.height = 48;
  scene.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(40, 50), glm::vec3(1.0f)}};
  auto render = [&](VkPipelineCache cache) {
    scene.pipeline_cache = cache;
    return render_mesh_image(ctx, material, sphere, scene);
  };
  const Image without = render(VK_NULL_HANDLE);
  REQUIRE(test::mean_value(without) > 0.0);

  const std::filesystem::path cache_file = dir / "pipelines.bin";
  gpu::PipelineCache fresh = gpu::PipelineCache::load(ctx, cache_file);
  CHECK_FALSE(fresh.loaded_from_file());
  const Image first = render(fresh.handle());
  CHECK(first.rgb == without.rgb);
  const std::vector<std::byte> saved = fresh.data();
  REQUIRE(gpu::PipelineCache::header_problem(ctx, saved).empty());
  fresh.save(cache_file);
  fresh.save(cache_file);  // over an existing file
  CHECK(test::read_bytes(cache_file).size() == saved.size());
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    entries += e.path().filename() == "pipelines.bin";
  CHECK(entries == 1);

  const gpu::PipelineCache reloaded = gpu::PipelineCache::load(ctx, cache_file);
  INFO(reloaded.load_note());
  REQUIRE(reloaded.loaded_from_file());
  const Image second = render(reloaded.handle());
  CHECK(second.rgb == without.rgb);
  CHECK(reloaded.data().size() >= 32u);

  SECTION("a cache of another driver version is not used") {
    std::vector<std::uint8_t> bytes = test::read_bytes(cache_file);
    bytes[16] ^= 0xFF;  // first byte of the cache UUID
    test::write_bytes(dir / "foreign.bin", bytes);
    const gpu::PipelineCache foreign = gpu::PipelineCache::load(ctx, dir / "foreign.bin");
    CHECK_FALSE(foreign.loaded_from_file());
    CHECK(foreign.load_note().find("UUID") != std::string::npos);
    CHECK(render(foreign.handle()).rgb == without.rgb);
  }
  SECTION("a truncated cache is not used") {
    std::vector<std::uint8_t> bytes = test::read_bytes(cache_file);
    bytes.resize(20);
    test::write_bytes(dir / "short.bin", bytes);
    const gpu::PipelineCache cut = gpu::PipelineCache::load(ctx, dir / "short.bin");
    CHECK_FALSE(cut.loaded_from_file());
    CHECK(cut.load_note().find("short.bin") != std::string::npos);
  }
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
