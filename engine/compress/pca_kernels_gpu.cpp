// GPU kernels of the PCA: the centred view is uploaded once as an RGBA32F texel buffer (docs/design.md
// §9: texel buffers, not storage buffers, for bulk reads on lavapipe); pca_inner_products.comp
// computes the Gram matrix and the projection onto the stored eigen-textures as partial sums
// per tile and chunk, which are added here in double.
#include <algorithm>
#include <vector>

#include "compress/pca_kernels.hpp"
#include "core/error.hpp"
#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/pipeline.hpp"
#include "pca_interface.h"
#include "vkbtf_shaders.hpp"

namespace vkbtf::pca_detail {
namespace {

using gpu_interface::PcaInnerPush;
constexpr std::uint32_t kTile = VKBTF_PCA_TILE;
constexpr std::uint32_t kPairs = kTile * kTile;
// Texels per chunk: each invocation accumulates 16 texels (64 products) in float before the
// group's reduction; the chunks' partial sums are added in double. The shader takes the groups
// chunk by chunk (every tile of one chunk, then the next chunk), so the 81 columns of one chunk
// (81 · 1024 · 16 bytes = 1.3 MiB) stay in a core's cache while all their tiles are computed:
// with the groups tile by tile (a tile's 16 columns streamed over all of P, again for every tile)
// the Gram took about 1.3 times as long on lavapipe (measured on 2 loaded cores). Smaller chunks cost more per-group overhead.
constexpr std::uint32_t kChunkTexels = VKBTF_PCA_GROUP_SIZE * 16;

// Columns of a P-row matrix in a texel buffer, each padded to Q = ceil(P/4) RGBA32F texels.
struct TexelColumns {
  gpu::Buffer buffer;
  gpu::BufferView view;
  std::uint32_t columns = 0;
  std::uint32_t texels_per_column = 0;
  std::vector<float> padded;  // staging for P not divisible by 4
};

class GpuKernels final : public PcaKernels {
 public:
  explicit GpuKernels(gpu::Context* ctx) {
    if (!ctx) {
      owned_ = gpu::Context::create();
      ctx = owned_.get();
    }
    ctx_ = ctx;
    const auto& p11 = ctx_->properties11();
    const VkSubgroupFeatureFlags need = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
    VKBTF_CHECK(
        (p11.subgroupSupportedOperations & need) == need && (p11.subgroupSupportedStages & VK_SHADER_STAGE_COMPUTE_BIT),
        ctx_->device_name() << ": the GPU compressor needs subgroup arithmetic in compute shaders; use --backend cpu");
    pipeline_ = gpu::ComputePipeline(*ctx_, shaders::pca_inner_products_comp,
                                     {{0, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
                                      {1, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
                                      {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                                     sizeof(PcaInnerPush), "pca inner products");
  }

  void load_view(const ViewMatrix& centred) override {
    upload(data_, centred, "pca view data");
    loaded_ = true;
  }

  Eigen::MatrixXd gram() override {
    VKBTF_CHECK(loaded_, "PCA kernels: no view loaded");
    return inner_products(data_, data_, true);
  }

  Eigen::MatrixXd project(const ViewMatrix& eigen, Eigen::MatrixXd* eigen_gram) override {
    VKBTF_CHECK(loaded_, "PCA kernels: no view loaded");
    upload(eigen_, eigen, "pca eigen-textures");
    if (eigen_gram) *eigen_gram = inner_products(eigen_, eigen_, true);
    return inner_products(eigen_, data_, false);
  }

 private:
  void upload(TexelColumns& dst, const ViewMatrix& m, const char* name) {
    const auto rows = static_cast<std::uint64_t>(m.rows());
    const auto q = static_cast<std::uint32_t>((rows + 3) / 4);
    const auto cols = static_cast<std::uint32_t>(m.cols());
    const std::uint64_t texels = std::uint64_t{q} * cols;
    VKBTF_CHECK(texels <= ctx_->limits().maxTexelBufferElements,
                ctx_->device_name() << ": a view of " << rows << " values x " << cols << " columns needs " << texels
                                    << " texels, more than the device's texel-buffer limit "
                                    << ctx_->limits().maxTexelBufferElements << "; use --backend cpu");
    const VkDeviceSize bytes = texels * 16;
    // On a CPU or integrated device (one memory) the shader reads host-written memory directly;
    // a discrete GPU gets device-local memory through the staging path.
    const auto type = ctx_->properties().deviceType;
    const bool unified = type == VK_PHYSICAL_DEVICE_TYPE_CPU || type == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
    if (dst.buffer.handle() == VK_NULL_HANDLE || dst.buffer.size() < bytes)
      dst.buffer = gpu::Buffer(*ctx_, bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                               unified ? gpu::MemoryUse::Upload : gpu::MemoryUse::GpuOnly, name);
    if (rows % 4 == 0) {
      gpu::upload_to_buffer(*ctx_, dst.buffer, m.data(), bytes, 0);
    } else {
      dst.padded.assign(texels * 4, 0.0f);
      for (std::uint32_t c = 0; c < cols; ++c)
        std::copy(m.col(c).data(), m.col(c).data() + rows,
                  dst.padded.begin() + static_cast<std::ptrdiff_t>(std::uint64_t{c} * q * 4));
      gpu::upload_to_buffer(*ctx_, dst.buffer, dst.padded.data(), bytes, 0);
    }
    if (dst.columns != cols || dst.texels_per_column != q || dst.view.handle() == VK_NULL_HANDLE)
      dst.view = gpu::BufferView(*ctx_, dst.buffer, VK_FORMAT_R32G32B32A32_SFLOAT, 0, bytes, name);
    dst.columns = cols;
    dst.texels_per_column = q;
  }

  // out(i, j) = Σ a_i · b_j over the columns' texels; symmetric: a and b are the same columns.
  Eigen::MatrixXd inner_products(const TexelColumns& a, const TexelColumns& b, bool symmetric) {
    VKBTF_CHECK(a.texels_per_column == b.texels_per_column, "PCA kernels: column lengths differ");
    PcaInnerPush push{};
    push.texels_per_column = a.texels_per_column;
    push.columns_a = a.columns;
    push.columns_b = b.columns;
    push.tiles_a = (a.columns + kTile - 1) / kTile;
    push.tiles_b = (b.columns + kTile - 1) / kTile;
    push.chunk_texels = kChunkTexels;
    push.chunks = std::max<std::uint32_t>(1, (a.texels_per_column + kChunkTexels - 1) / kChunkTexels);
    push.symmetric = symmetric ? 1u : 0u;
    const std::uint64_t groups = std::uint64_t{push.tiles_a} * push.tiles_b * push.chunks;
    const VkDeviceSize bytes = groups * kPairs * sizeof(float);
    if (partials_.handle() == VK_NULL_HANDLE || partials_.size() < bytes)
      partials_ =
          gpu::Buffer(*ctx_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Readback, "pca partial sums");
    gpu::DescriptorSet set = pipeline_.make_descriptor_set(*ctx_);
    set.uniform_texel_buffer(0, a.view).uniform_texel_buffer(1, b.view).storage_buffer(2, partials_, 0, bytes);
    ctx_->submit_and_wait([&](VkCommandBuffer cmd) {
      pipeline_.bind(cmd, set);
      pipeline_.push(cmd, push);
      gpu::dispatch_groups(cmd, groups);
    });
    const std::vector<float> partials = gpu::readback_vector<float>(*ctx_, partials_, groups * kPairs);
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(a.columns, b.columns);
    for (std::uint32_t ta = 0; ta < push.tiles_a; ++ta)
      for (std::uint32_t tb = symmetric ? ta : 0; tb < push.tiles_b; ++tb)
        for (std::uint32_t chunk = 0; chunk < push.chunks; ++chunk) {
          const float* part =
              partials.data() + ((std::uint64_t{ta} * push.tiles_b + tb) * push.chunks + chunk) * kPairs;
          for (std::uint32_t i = 0; i < kTile; ++i)
            for (std::uint32_t j = 0; j < kTile; ++j) {
              const std::uint32_t r = ta * kTile + i, c = tb * kTile + j;
              if (r < a.columns && c < b.columns) out(r, c) += part[i * kTile + j];
            }
        }
    if (!symmetric) return out;
    Eigen::MatrixXd full = out.selfadjointView<Eigen::Upper>();  // mirror the upper triangle
    return full;
  }

  std::unique_ptr<gpu::Context> owned_;
  gpu::Context* ctx_ = nullptr;
  gpu::ComputePipeline pipeline_;
  TexelColumns data_, eigen_;
  gpu::Buffer partials_;
  bool loaded_ = false;
};

}  // namespace

std::unique_ptr<PcaKernels> make_gpu_kernels(gpu::Context* ctx) { return std::make_unique<GpuKernels>(ctx); }

}  // namespace vkbtf::pca_detail
