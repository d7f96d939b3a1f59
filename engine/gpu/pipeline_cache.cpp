// PipelineCache: creation from validated file data, readback of the driver's data, atomic save.
#include "gpu/pipeline_cache.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {

namespace {

// The version-one header (Vulkan spec, vkGetPipelineCacheData): length, version, vendor, device, UUID.
constexpr std::size_t kHeaderBytes = 16 + VK_UUID_SIZE;

std::uint32_t read_u32(std::span<const std::byte> b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

}  // namespace

PipelineCache::PipelineCache(const Context& ctx) : PipelineCache(ctx, {}) {}

PipelineCache::PipelineCache(const Context& ctx, std::span<const std::byte> initial) {
  VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  info.initialDataSize = initial.size();
  info.pInitialData = initial.empty() ? nullptr : initial.data();
  VkPipelineCache cache = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreatePipelineCache(ctx.device(), &info, nullptr, &cache), "Vulkan: cannot create a pipeline cache");
  cache_ = UniquePipelineCache(ctx.device(), cache);
  ctx.set_debug_name(cache, VK_OBJECT_TYPE_PIPELINE_CACHE, "vkbtf pipeline cache");
}

std::string PipelineCache::header_problem(const Context& ctx, std::span<const std::byte> b) {
  if (b.size() < kHeaderBytes) return "shorter than a pipeline-cache header";
  const std::uint32_t length = read_u32(b, 0), version = read_u32(b, 4);
  if (length < kHeaderBytes || length > b.size()) return "header length " + std::to_string(length) + " is invalid";
  if (version != VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
    return "header version " + std::to_string(version) + " is unknown";
  const VkPhysicalDeviceProperties& p = ctx.properties();
  if (read_u32(b, 8) != p.vendorID || read_u32(b, 12) != p.deviceID) return "written for another device";
  if (std::memcmp(b.data() + 16, p.pipelineCacheUUID, VK_UUID_SIZE) != 0)
    return "written by another driver version (cache UUID differs)";
  return {};
}

PipelineCache PipelineCache::load(const Context& ctx, const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    PipelineCache empty(ctx);
    empty.note_ = path.string() + ": no saved pipeline cache yet";
    return empty;
  }
  std::ifstream in(path, std::ios::binary);
  VKBTF_CHECK(in && std::filesystem::is_regular_file(path, ec), path.string() << ": cannot read the pipeline cache");
  std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  VKBTF_CHECK(!in.bad(), path.string() << ": cannot read the pipeline cache");
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(raw.data()), raw.size());
  const std::string problem = header_problem(ctx, bytes);
  if (!problem.empty()) {
    PipelineCache empty(ctx);
    empty.note_ = path.string() + ": " + problem + "; starting with an empty pipeline cache";
    return empty;
  }
  PipelineCache loaded(ctx, bytes);
  loaded.loaded_ = true;
  loaded.note_ = path.string() + ": pipeline cache loaded (" + std::to_string(raw.size()) + " bytes)";
  return loaded;
}

std::vector<std::byte> PipelineCache::data() const {
  VKBTF_CHECK(cache_, "pipeline cache: not created");
  std::size_t size = 0;
  VKBTF_VK_CHECK(vkGetPipelineCacheData(cache_.device(), cache_.get(), &size, nullptr),
                 "Vulkan: cannot query the pipeline cache size");
  std::vector<std::byte> out(size);
  VKBTF_VK_CHECK(vkGetPipelineCacheData(cache_.device(), cache_.get(), &size, out.data()),
                 "Vulkan: cannot read the pipeline cache");
  out.resize(size);
  return out;
}

void PipelineCache::save(const std::filesystem::path& path) const {
  const std::vector<std::byte> bytes = data();
  AtomicOutput output(path);
  {
    std::ofstream out(output.temp_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    VKBTF_CHECK(out.good(), path.string() << ": cannot write the pipeline cache");
  }
  output.commit();
}

}  // namespace vkbtf::gpu
