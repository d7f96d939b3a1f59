// GPU test support: one shared Context for the test process (options from the environment, so
// lavapipe + validation under the test runner), and the end-of-test check that no validation
// message arrived (the messages are printed when some did); a guard for the staging chunk size.
#pragma once
#include <catch2/catch.hpp>

#include <memory>
#include <sstream>
#include <string>

#include "gpu/context.hpp"
#include "gpu/memory.hpp"

namespace vkbtf::test {

inline vkbtf::gpu::Context& gpu_context() {
  static std::unique_ptr<vkbtf::gpu::Context> ctx = vkbtf::gpu::Context::create();
  return *ctx;
}

inline std::string validation_report(const vkbtf::gpu::Context& ctx) {
  std::ostringstream s;
  s << ctx.validation_message_count() << " validation message(s):";
  for (const std::string& m : ctx.validation_messages()) s << "\n  " << m;
  return s.str();
}

// Puts the process-wide staging chunk size back however the test ends.
struct StagingChunkGuard {
  VkDeviceSize saved = vkbtf::gpu::staging_chunk_bytes();
  ~StagingChunkGuard() { vkbtf::gpu::set_staging_chunk_bytes(saved); }
};

}  // namespace vkbtf::test

// Every GPU test ends with this.
#define REQUIRE_NO_VALIDATION_MESSAGES(ctx)         \
  do {                                              \
    INFO(::vkbtf::test::validation_report(ctx));    \
    REQUIRE((ctx).validation_message_count() == 0); \
  } while (0)
