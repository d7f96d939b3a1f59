// GpuOverlapScorer: the overlap errors of docs/design.md §5 (eq. 3 and 4) for a whole batch of
// candidate diamond sets per dispatch, on the GPU (shaders/compute/synth_overlap.comp). The
// feature image is uploaded once as RGBA32F texel buffers; each batch uploads only the four
// diamond centres of every set and reads back six sums per (set, quadrant).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/handle.hpp"
#include "gpu/pipeline.hpp"
#include "synth/search.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::synth {

struct GpuOverlapScorerOptions {
  // Candidate sets per dispatch (and preferred_batch()); score() splits larger calls.
  std::size_t batch = 256;
  // Upper bound on the RGBA texels of one feature texel buffer; 0 means the device's
  // maxTexelBufferElements. A feature image that does not fit is split over its dimensions into
  // several parts, scored by one dispatch each (a smaller bound here exercises that path).
  std::uint64_t max_texels_per_part = 0;
};

class GpuOverlapScorer final : public OverlapScorer {
 public:
  // Uploads the feature image (its width and height must be the geometry's exemplar). Keeps a
  // reference to ctx; the feature image and geometry are not needed afterwards. Throws
  // vkbtf::Error on a size mismatch, an empty image, a device without subgroup arithmetic in
  // compute shaders, or an image too large for the device's texel buffers.
  GpuOverlapScorer(gpu::Context& ctx, const FeatureImage& features, const TileGeometry& geometry,
                   const GpuOverlapScorerOptions& options = {});

  // Fills d and reference_rms of the 16 overlaps of every set (d_max = 0, as the CPU scorer).
  // Throws vkbtf::Error if a centre is not TileGeometry::centre_valid.
  void score(const std::vector<CandidateSet>& candidates, std::vector<OverlapScores>& scores) override;
  [[nodiscard]] std::size_t preferred_batch() const override { return batch_; }

  // Feature-buffer parts (1 unless the image exceeds max_texels_per_part).
  [[nodiscard]] int parts() const { return static_cast<int>(parts_.size()); }
  // GPU time of the scoring dispatches (timestamps around them, transfers excluded), summed over
  // every score() call; has_timestamps() is false when the queue has no timestamps (then 0).
  [[nodiscard]] bool has_timestamps() const { return query_pool_.get() != VK_NULL_HANDLE; }
  [[nodiscard]] double gpu_seconds() const { return gpu_seconds_; }
  [[nodiscard]] int dispatches() const { return dispatches_; }

 private:
  struct Part {
    gpu::Buffer buffer;
    gpu::BufferView view;
    gpu::DescriptorSet set;
    std::uint32_t first_chunk = 0;  // first RGBA chunk of the feature vector it holds
    std::uint32_t chunks = 0;       // RGBA chunks per texel in this part
  };
  void upload_features(const FeatureImage& features);
  void score_batch(const CandidateSet* candidates, std::size_t count, OverlapScores* scores);

  gpu::Context& ctx_;
  int width_ = 0;
  int height_ = 0;
  std::uint32_t band_size_ = 0;  // texel pairs per overlap
  std::uint32_t chunks_ = 0;     // RGBA chunks per feature vector, ceil(D / 4)
  std::size_t batch_ = 256;
  std::uint64_t options_limit_ = 0;  // GpuOverlapScorerOptions::max_texels_per_part
  const TileGeometry geometry_;
  gpu::ComputePipeline pipeline_;
  gpu::Buffer offsets_;
  gpu::BufferView offsets_view_;
  std::vector<Part> parts_;
  gpu::Buffer centres_;          // device-local, one uvec4 per set of a batch
  gpu::Buffer centres_staging_;  // host-written source of the per-batch copy
  gpu::Buffer sums_;             // device-local, two vec4 per (set, quadrant)
  gpu::Buffer sums_readback_;
  gpu::UniqueQueryPool query_pool_;
  double timestamp_period_ns_ = 0;
  std::uint64_t timestamp_mask_ = 0;
  double gpu_seconds_ = 0;
  int dispatches_ = 0;
  std::vector<float> host_sums_;
};

}  // namespace vkbtf::synth
