// GpuOverlapScorer: uploads the feature image once, then scores each batch of candidate diamond
// sets with synth_overlap.comp (one dispatch per feature part) and turns the sums into d and
// reference_rms exactly as overlap_error() does on the CPU.
#include "synth/gpu_overlap_scorer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"
#include "synth_overlap_interface.h"
#include "vkbtf_shaders.hpp"

namespace vkbtf::synth {
namespace {

using gpu_interface::SynthOverlapPush;
constexpr std::uint32_t kGroupsPerSet = SYNTH_OVERLAP_GROUPS_PER_SET;
constexpr std::uint32_t kSumsPerGroup = SYNTH_OVERLAP_SUMS_PER_GROUP;
constexpr VkDeviceSize kRgba32f = 4 * sizeof(float);
constexpr VkDeviceSize kUploadBlockBytes = VkDeviceSize{16} << 20;

// The shader finds every texel pair itself from the four centres of a set and this table, which
// holds, per (quadrant, band texel), the texel-index offset of the pair's texel from the
// horizontal and from the vertical diamond's centre (offset = dy * width + dx, so texel =
// centre + offset). The table depends only on the geometry: a few KiB uploaded once, where
// explicit pair lists would be 16 overlaps × band size × 8 bytes per set and batch (about 15 MiB
// per batch of 256 sets for 64² tiles with overlap 8).
std::vector<std::int32_t> band_offset_table(const TileGeometry& g) {
  std::vector<std::int32_t> table;
  table.reserve(kQuadrants.size() * g.band().size() * 4);
  const int width = g.exemplar_width();
  for (Quadrant q : kQuadrants)
    for (const LocalTexel& l : g.band()) {
      const Texel p = g.tile_texel(q, l);
      const Texel h = g.diamond_offset(horizontal_edge(q), p);
      const Texel v = g.diamond_offset(vertical_edge(q), p);
      table.insert(table.end(), {h.y * width + h.x, v.y * width + v.x, 0, 0});
    }
  return table;
}

void check_subgroups(const gpu::Context& ctx) {
  const VkPhysicalDeviceVulkan11Properties& p = ctx.properties11();
  const VkSubgroupFeatureFlags needed = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
  VKBTF_CHECK((p.subgroupSupportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0 &&
                  (p.subgroupSupportedOperations & needed) == needed,
              "GPU overlap scorer: " << ctx.device_name() << " has no subgroup arithmetic in compute shaders");
}

}  // namespace

GpuOverlapScorer::GpuOverlapScorer(gpu::Context& ctx, const FeatureImage& features, const TileGeometry& geometry,
                                   const GpuOverlapScorerOptions& options)
    : ctx_(ctx),
      width_(features.width),
      height_(features.height),
      batch_(options.batch),
      options_limit_(options.max_texels_per_part),
      geometry_(geometry) {
  VKBTF_CHECK(features.width == geometry.exemplar_width() && features.height == geometry.exemplar_height(),
              "GPU overlap scorer: feature image " << features.width << "x" << features.height << " is not the "
                                                   << geometry.exemplar_width() << "x" << geometry.exemplar_height()
                                                   << " exemplar of the tile geometry");
  VKBTF_CHECK(features.dims > 0 && features.values.size() == features.texels() * features.dims,
              "GPU overlap scorer: feature image of " << features.dims << " dimensions holds " << features.values.size()
                                                      << " values for " << features.texels() << " texels");
  VKBTF_CHECK(batch_ >= 1, "GPU overlap scorer: batch must be at least 1");
  check_subgroups(ctx);
  band_size_ = static_cast<std::uint32_t>(geometry.band().size());
  chunks_ = static_cast<std::uint32_t>((features.dims + 3) / 4);

  pipeline_ = gpu::ComputePipeline(ctx, shaders::synth_overlap_comp,
                                   {{0, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
                                    {1, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
                                    {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                                    {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                                   sizeof(SynthOverlapPush), "synth overlap scorer");

  const std::vector<std::int32_t> table = band_offset_table(geometry);
  offsets_ = gpu::create_buffer_with_data(ctx, std::span<const std::int32_t>(table),
                                          VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, "synth overlap band offsets");
  offsets_view_ =
      gpu::BufferView(ctx, offsets_, VK_FORMAT_R32G32B32A32_SINT, 0, VK_WHOLE_SIZE, "synth overlap band offsets view");
  upload_features(features);

  const VkDeviceSize centre_bytes = batch_ * 4 * sizeof(std::int32_t);
  const VkDeviceSize sum_bytes = batch_ * kGroupsPerSet * kSumsPerGroup * kRgba32f;
  centres_ = gpu::Buffer(ctx, centre_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::GpuOnly,
                         "synth overlap centres");
  centres_staging_ = gpu::Buffer(ctx, centre_bytes, 0, gpu::MemoryUse::Upload, "synth overlap centres staging");
  sums_ =
      gpu::Buffer(ctx, sum_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::GpuOnly, "synth overlap sums");
  sums_readback_ = gpu::Buffer(ctx, sum_bytes, 0, gpu::MemoryUse::Readback, "synth overlap sums readback");
  host_sums_.resize(batch_ * kGroupsPerSet * kSumsPerGroup * 4);

  for (std::size_t i = 0; i < parts_.size(); ++i) {
    Part& part = parts_[i];
    part.set = pipeline_.make_descriptor_set(ctx);
    part.set.uniform_texel_buffer(0, part.view)
        .uniform_texel_buffer(1, offsets_view_)
        .storage_buffer(2, centres_)
        .storage_buffer(3, sums_);
    ctx.set_debug_name(part.set.handle(), VK_OBJECT_TYPE_DESCRIPTOR_SET,
                       "synth overlap set, feature part " + std::to_string(i));
  }

  if (ctx.timestamp_valid_bits() > 0) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2;
    VkQueryPool pool = VK_NULL_HANDLE;
    VKBTF_VK_CHECK(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool), "GPU overlap scorer: vkCreateQueryPool");
    query_pool_ = gpu::UniqueQueryPool(ctx.device(), pool);
    ctx.set_debug_name(pool, VK_OBJECT_TYPE_QUERY_POOL, "synth overlap timestamps");
    timestamp_period_ns_ = ctx.limits().timestampPeriod;
    const std::uint32_t bits = ctx.timestamp_valid_bits();
    timestamp_mask_ = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  }
}

void GpuOverlapScorer::upload_features(const FeatureImage& features) {
  // Split over the feature dimensions when one texel buffer cannot hold every chunk of every
  // texel: each part holds a contiguous range of chunks for all texels, so a dispatch reads one
  // binding with no per-fetch selection, and later parts add to the sums of earlier ones.
  const std::uint64_t texels = features.texels();
  // The shader indexes texels with 32-bit signed ints, so a part also stays below 2^31 texels.
  std::uint64_t limit = std::min<std::uint64_t>(ctx_.limits().maxTexelBufferElements, INT32_MAX);
  if (options_limit_ != 0) limit = std::min(limit, options_limit_);
  const std::uint64_t max_chunks = limit / texels;
  VKBTF_CHECK(max_chunks >= 1, "GPU overlap scorer: " << features.width << "x" << features.height
                                                      << " texels exceed the " << limit
                                                      << " elements of a texel buffer");
  const std::uint64_t part_count = (chunks_ + max_chunks - 1) / max_chunks;
  const std::uint32_t per_part = static_cast<std::uint32_t>((chunks_ + part_count - 1) / part_count);
  const std::size_t dims = static_cast<std::size_t>(features.dims);
  for (std::uint32_t first = 0; first < chunks_; first += per_part) {
    Part part;
    part.first_chunk = first;
    part.chunks = std::min(per_part, chunks_ - first);
    const std::string name = "synth overlap features part " + std::to_string(parts_.size());
    const VkDeviceSize texel_bytes = part.chunks * kRgba32f;
    part.buffer = gpu::Buffer(ctx_, texels * texel_bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                              gpu::MemoryUse::GpuOnly, name);
    // Repack block by block: the part's chunks of each texel, dimensions past D padded with 0
    // (both sides of a difference are 0 there, so the sums are unchanged).
    const std::uint64_t block = std::max<std::uint64_t>(1, kUploadBlockBytes / texel_bytes);
    std::vector<float> packed;
    for (std::uint64_t t0 = 0; t0 < texels; t0 += block) {
      const std::uint64_t t1 = std::min(texels, t0 + block);
      packed.assign((t1 - t0) * part.chunks * 4, 0.0f);
      for (std::uint64_t t = t0; t < t1; ++t) {
        const float* src = features.at(static_cast<std::size_t>(t));
        float* dst = packed.data() + (t - t0) * part.chunks * 4;
        const std::size_t begin = std::size_t{part.first_chunk} * 4;
        const std::size_t end = std::min(dims, begin + std::size_t{part.chunks} * 4);
        std::copy(src + begin, src + end, dst);
      }
      gpu::upload_to_buffer(ctx_, part.buffer, packed.data(), packed.size() * sizeof(float), t0 * texel_bytes);
    }
    part.view = gpu::BufferView(ctx_, part.buffer, VK_FORMAT_R32G32B32A32_SFLOAT, 0, VK_WHOLE_SIZE, name + " view");
    parts_.push_back(std::move(part));
  }
}

void GpuOverlapScorer::score(const std::vector<CandidateSet>& candidates, std::vector<OverlapScores>& scores) {
  scores.assign(candidates.size(), {});
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const CandidateSet& c = candidates[i];
    for (const Texel& centre : {c.horizontal[0], c.horizontal[1], c.vertical[0], c.vertical[1]})
      VKBTF_CHECK(geometry_.centre_valid(centre),
                  "GPU overlap scorer: set " << i << " has the centre (" << centre.x << ", " << centre.y
                                             << ") outside the valid centres [" << geometry_.centre_min() << ", "
                                             << geometry_.centre_max_x() << "] x [" << geometry_.centre_min() << ", "
                                             << geometry_.centre_max_y() << "]");
  }
  for (std::size_t first = 0; first < candidates.size(); first += batch_)
    score_batch(candidates.data() + first, std::min(batch_, candidates.size() - first), scores.data() + first);
}

void GpuOverlapScorer::score_batch(const CandidateSet* candidates, std::size_t count, OverlapScores* scores) {
  std::vector<std::int32_t> centres(count * 4);
  auto index = [&](const Texel& t) { return t.y * width_ + t.x; };
  for (std::size_t i = 0; i < count; ++i) {
    const CandidateSet& c = candidates[i];
    centres[i * 4 + 0] = index(c.horizontal[0]);
    centres[i * 4 + 1] = index(c.horizontal[1]);
    centres[i * 4 + 2] = index(c.vertical[0]);
    centres[i * 4 + 3] = index(c.vertical[1]);
  }
  const VkDeviceSize centre_bytes = centres.size() * sizeof(std::int32_t);
  const std::uint32_t groups = static_cast<std::uint32_t>(count * kGroupsPerSet);
  const VkDeviceSize sum_bytes = groups * kSumsPerGroup * kRgba32f;
  centres_staging_.write(centres.data(), centre_bytes);
  VkQueryPool pool = query_pool_.get();

  ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
    // The previous batch's shader and copy accesses of these buffers finish before this batch
    // overwrites them.
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                        VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                        VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT |
                            VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkBufferCopy centre_copy{0, 0, centre_bytes};
    vkCmdCopyBuffer(cmd, centres_staging_.handle(), centres_.handle(), 1, &centre_copy);
    gpu::barrier_transfer_to_compute(cmd);
    if (pool != VK_NULL_HANDLE) {
      vkCmdResetQueryPool(cmd, pool, 0, 2);
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, 0);
    }
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (i > 0) gpu::barrier_compute_to_compute(cmd);  // part i adds to the sums part i − 1 wrote
      const SynthOverlapPush push{groups, band_size_, parts_[i].chunks, i > 0 ? 1u : 0u};
      pipeline_.bind(cmd, parts_[i].set);
      pipeline_.push(cmd, push);
      gpu::dispatch_groups(cmd, groups);
    }
    if (pool != VK_NULL_HANDLE) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, pool, 1);
    gpu::barrier_compute_to_transfer(cmd);
    const VkBufferCopy sum_copy{0, 0, sum_bytes};
    vkCmdCopyBuffer(cmd, sums_.handle(), sums_readback_.handle(), 1, &sum_copy);
    gpu::barrier_transfer_to_host(cmd);
  });
  dispatches_ += static_cast<int>(parts_.size());

  if (pool != VK_NULL_HANDLE) {
    std::array<std::uint64_t, 2> stamps{};
    VKBTF_VK_CHECK(vkGetQueryPoolResults(ctx_.device(), pool, 0, 2, sizeof(stamps), stamps.data(),
                                         sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
                   "GPU overlap scorer: vkGetQueryPoolResults");
    const std::uint64_t ticks = ((stamps[1] & timestamp_mask_) - (stamps[0] & timestamp_mask_)) & timestamp_mask_;
    gpu_seconds_ += static_cast<double>(ticks) * timestamp_period_ns_ * 1e-9;
  }

  sums_readback_.read(host_sums_.data(), sum_bytes);
  const double n = static_cast<double>(band_size_);
  for (std::size_t i = 0; i < count; ++i)
    for (std::uint32_t quadrant = 0; quadrant < kGroupsPerSet; ++quadrant) {
      // (Σ diff of (h, v) = 00, 01, 10, 11), (Σ norm of h = 0, 1, -, -)
      const float* s = host_sums_.data() + (i * kGroupsPerSet + quadrant) * kSumsPerGroup * 4;
      for (int h = 0; h < 2; ++h) {
        const double reference = std::sqrt(static_cast<double>(s[4 + h]) / n);
        for (int v = 0; v < 2; ++v) {
          OverlapError& e = scores[i].overlaps[overlap_index(kQuadrants[quadrant], h, v)];
          e.d = std::sqrt(static_cast<double>(s[2 * h + v]) / n);
          e.reference_rms = reference;
          e.d_max = 0;
        }
      }
    }
}

}  // namespace vkbtf::synth
