// The soak test: `vkbtf_soak` renders 1000 frames at 256 x 256 headless, switching material
// (two compressed BTFs, one tile set) and mesh (five built-ins) every 100 frames, and its report
// must show flat memory (the live Vulkan allocations after every release equal to those before the
// first upload; every resident-memory reading after the warm-up, the highest and the last, within
// the margin of the reading after the warm-up, with no allowance for the driver), every segment's
// last frame lit and finite, and no validation message. Also: the gpu layer's live-allocation
// counter follows allocations exactly, and submissions reuse one command buffer without growing
// resident memory.
#include <catch2/catch.hpp>

#include <set>

#include <nlohmann/json.hpp>

#include "core/resources.hpp"
#include "gpu/buffer.hpp"
#include "gpu/gpu_test_context.hpp"
#include "gpu/memory.hpp"
#include "support.hpp"

using nlohmann::json;

TEST_CASE("gpu live-allocation counter follows every allocation and release", "[gpu][soak]") {
  auto& ctx = vkbtf::test::gpu_context();
  const vkbtf::gpu::LiveAllocations before = vkbtf::gpu::live_allocations();
  {
    vkbtf::gpu::Buffer a(ctx, 1000, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vkbtf::gpu::MemoryUse::GpuOnly, "counted a");
    const vkbtf::gpu::LiveAllocations one = vkbtf::gpu::live_allocations();
    CHECK(one.count == before.count + 1);
    vkbtf::gpu::Buffer b(ctx, 4096, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vkbtf::gpu::MemoryUse::Upload, "counted b");
    const vkbtf::gpu::LiveAllocations two = vkbtf::gpu::live_allocations();
    CHECK(two.count == before.count + 2);
    const std::uint64_t a_bytes = one.bytes - before.bytes, b_bytes = two.bytes - one.bytes;
    CHECK(b_bytes >= 4096);
    a = std::move(b);  // a's first allocation is freed, b's moves into a
    const vkbtf::gpu::LiveAllocations moved = vkbtf::gpu::live_allocations();
    CHECK(moved.count == before.count + 1);
    CHECK(moved.bytes == before.bytes + b_bytes);
    CHECK(a_bytes >= 1000);
  }
  const vkbtf::gpu::LiveAllocations after = vkbtf::gpu::live_allocations();
  CHECK(after.count == before.count);
  CHECK(after.bytes == before.bytes);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("submit_and_wait reuses one command buffer and keeps resident memory flat", "[gpu][soak]") {
  // A command buffer allocated and freed per submission made the validation layer (1.3.239) keep
  // about 3 KiB of each: 20000 submissions grew resident memory by some 60 MiB (none without it).
  auto& ctx = vkbtf::test::gpu_context();
  std::set<VkCommandBuffer> seen;
  const auto submit = [&] { ctx.submit_and_wait([&](VkCommandBuffer cmd) { seen.insert(cmd); }); };
  for (int i = 0; i < 500; ++i) submit();  // warm-up
  const double before_mib = static_cast<double>(vkbtf::current_resident_bytes()) / (1024.0 * 1024.0);
  for (int i = 0; i < 20000; ++i) submit();
  const double after_mib = static_cast<double>(vkbtf::current_resident_bytes()) / (1024.0 * 1024.0);
  CHECK(seen.size() == 1);
  INFO("resident memory " << before_mib << " MiB -> " << after_mib << " MiB");
  CHECK(before_mib > 0);
  if (vkbtf::kResidentMemoryFollowsFrees) CHECK(after_mib - before_mib < 2.0);
  else WARN("resident memory not checked: AddressSanitizer's quarantine keeps freed memory resident");
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("soak: 1000 frames at 256x256 with material and mesh switched every 100 keep memory flat", "[gpu][soak]") {
  constexpr double kMarginMib = 8.0;  // measured: 3 to 5 MiB above the warm-up reading
  const vkbtf::test::CliResult r = vkbtf::test::run_program(
      VKBTF_SOAK_PATH, {"--frames", "1000", "--size", "256x256", "--switch-every", "100", "--rss-margin-mib", "8"});
  INFO("stderr: " << r.err << "\nstdout: " << r.out);
  REQUIRE(r.exit_code == 0);
  const json report = json::parse(r.out);
  CHECK(report["passed"] == true);
  CHECK(report["frames"] == 1000);
  CHECK(report["validation_enabled"] == true);  // the test environment turns the layer on
  CHECK(report["validation_messages"] == 0);
  const json& warm = report["after_warmup"];
  const json& end = report["end"];
  CHECK(end["vk_allocations"] == warm["vk_allocations"]);
  CHECK(end["vk_bytes"] == warm["vk_bytes"]);
  CHECK(warm["rss_mib"].get<double>() > 0);
  // Resident memory after the warm-up, at its highest and at the end, within the margin: 800 frames
  // and 8 switches. A vertex shader that branches on a uniform (lavapipe recompiles it at every
  // draw and keeps about 300 KiB each) would add some 230 MiB (docs/reliability.md, Soak); the
  // command buffers of the submissions are checked by the test above.
  CHECK(report["rss_margin_mib"].get<double>() == kMarginMib);
  CHECK(report["rss_checked"] == vkbtf::kResidentMemoryFollowsFrees);
  if (vkbtf::kResidentMemoryFollowsFrees) {
    CHECK(report["rss_growth_mib"].get<double>() <= kMarginMib);
    CHECK(report["rss_peak_growth_mib"].get<double>() <= kMarginMib);
  } else {
    WARN("resident memory reported, not checked: AddressSanitizer's quarantine keeps freed memory resident");
  }
  CHECK(report["measured_frames"] == 800);
  REQUIRE(report["segments"].size() == 10);
  std::set<std::string> materials, meshes;
  for (const json& seg : report["segments"]) {
    CHECK(seg["lit_pixels"].get<long>() > 0);
    materials.insert(seg["material"].get<std::string>());
    meshes.insert(seg["mesh"].get<std::string>());
    // Between segments nothing is held on the GPU but the renderer and its target.
    CHECK(seg["after_release"]["vk_allocations"] == report["initial"]["vk_allocations"]);
  }
  CHECK(materials.size() == 3);
  CHECK(meshes.size() == 5);
}
