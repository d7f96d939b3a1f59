// PipelineCache: an owned VkPipelineCache that starts empty or from a file saved by an earlier run
// (used only when its header names this device: vendor, device and cache UUID), and saves its data
// to a file atomically (AtomicOutput).
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "gpu/handle.hpp"

namespace vkbtf::gpu {

class Context;

using UniquePipelineCache = DeviceHandle<VkPipelineCache, vkDestroyPipelineCache>;

class PipelineCache {
 public:
  PipelineCache() = default;
  // An empty cache.
  explicit PipelineCache(const Context& ctx);
  // The cache saved in `path`. A missing file, or one whose header does not match this device or
  // driver (another GPU, a driver update, a truncated or foreign file), gives an empty cache with
  // loaded_from_file() false and the reason in load_note(): a stale cache is not an error.
  // vkbtf::Error "PATH: ..." only when the file exists but cannot be read.
  static PipelineCache load(const Context& ctx, const std::filesystem::path& path);

  [[nodiscard]] VkPipelineCache handle() const { return cache_.get(); }
  [[nodiscard]] bool loaded_from_file() const { return loaded_; }
  [[nodiscard]] const std::string& load_note() const { return note_; }

  // The driver's current cache data (header included).
  [[nodiscard]] std::vector<std::byte> data() const;
  // Writes data() to `path` under a temporary name, then renames it into place.
  void save(const std::filesystem::path& path) const;

  // Empty when `bytes` starts with a version-one header for this device; otherwise why not.
  [[nodiscard]] static std::string header_problem(const Context& ctx, std::span<const std::byte> bytes);

 private:
  PipelineCache(const Context& ctx, std::span<const std::byte> initial);
  UniquePipelineCache cache_;
  bool loaded_ = false;
  std::string note_;
};

}  // namespace vkbtf::gpu
