// Image2D: a 2D (array) image with mip levels, its own memory and a view of every layer and level,
// with one tracked layout for the whole image; the staging upload of level 0, mip generation by
// blits, readback of one layer/level, and RGBA float <-> texel conversion.
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gpu/handle.hpp"
#include "gpu/memory.hpp"

namespace vkbtf::gpu {

class Context;

struct ImageDesc {
  std::uint32_t width = 1;
  std::uint32_t height = 1;
  std::uint32_t layers = 1;
  std::uint32_t mip_levels = 1;  // 0: the full chain down to 1x1
  VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;  // TRANSFER_SRC and TRANSFER_DST are always added
  bool array_view = false;                               // view() is a 2D_ARRAY view; always so when layers > 1
  std::string debug_name;
};

// floor(log2(max(width, height))) + 1.
[[nodiscard]] std::uint32_t full_mip_count(std::uint32_t width, std::uint32_t height);
[[nodiscard]] bool is_depth_format(VkFormat format);
// A depth format with a stencil aspect too (D16S8, D24S8, D32S8).
[[nodiscard]] bool has_stencil_aspect(VkFormat format);
// Bytes per 4x4 block of the BC1-BC7 formats; 0 for other formats.
[[nodiscard]] std::uint32_t bc_block_bytes(VkFormat format);
// Tightly packed bytes of a width x height level: texels, or 4x4 blocks for BC formats. Throws for
// formats of unknown size.
[[nodiscard]] VkDeviceSize level_byte_size(VkFormat format, std::uint32_t width, std::uint32_t height);

class Image2D {
 public:
  Image2D() = default;
  // Throws vkbtf::Error when the device does not support the format with that usage, or the size,
  // level count or layer count exceeds its limits.
  Image2D(const Context& ctx, const ImageDesc& desc);

  [[nodiscard]] VkImage handle() const { return image_.get(); }
  [[nodiscard]] VkImageView view() const { return view_.get(); }
  [[nodiscard]] VkFormat format() const { return desc_.format; }
  [[nodiscard]] std::uint32_t width() const { return desc_.width; }
  [[nodiscard]] std::uint32_t height() const { return desc_.height; }
  [[nodiscard]] std::uint32_t layers() const { return desc_.layers; }
  [[nodiscard]] std::uint32_t mip_levels() const { return desc_.mip_levels; }
  [[nodiscard]] const ImageDesc& desc() const { return desc_; }
  [[nodiscard]] std::uint32_t level_width(std::uint32_t level) const;
  [[nodiscard]] std::uint32_t level_height(std::uint32_t level) const;
  [[nodiscard]] VkImageAspectFlags aspect() const;
  [[nodiscard]] VkImageSubresourceRange full_range() const;

  // The layout every subresource is in, as far as this class and the transfer functions know.
  [[nodiscard]] VkImageLayout layout() const { return layout_; }
  // Records a transition of the whole image from layout() to new_layout and tracks it.
  void transition(VkCommandBuffer cmd, VkImageLayout new_layout, VkPipelineStageFlags2 src_stages,
                  VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access);
  // Tells the tracker about a transition recorded by hand.
  void set_layout(VkImageLayout layout) { layout_ = layout; }

  // Another view of a range of levels and layers (e.g. one level as a storage image).
  [[nodiscard]] UniqueImageView create_view(const Context& ctx, VkImageViewType type, std::uint32_t base_level,
                                            std::uint32_t level_count, std::uint32_t base_layer,
                                            std::uint32_t layer_count) const;

 private:
  ImageDesc desc_;
  UniqueImage image_;
  Allocation memory_;
  UniqueImageView view_;
  VkImageLayout layout_ = VK_IMAGE_LAYOUT_UNDEFINED;
};

// Uploads tightly packed level-0 texels (or BC blocks) of layers [first_layer, first_layer + layer_count) through a
// staging buffer (size must be exactly level_byte_size * layer_count) and leaves the whole image in
// final_layout. Other layers keep their contents unless the image was still UNDEFINED.
void upload_image(const Context& ctx, Image2D& image, const void* data, VkDeviceSize size,
                  std::uint32_t first_layer = 0, std::uint32_t layer_count = 1,
                  VkImageLayout final_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
// The same for any one mip level (e.g. precomputed or BC-compressed mips).
void upload_image_level(const Context& ctx, Image2D& image, std::uint32_t level, const void* data, VkDeviceSize size,
                        std::uint32_t first_layer = 0, std::uint32_t layer_count = 1,
                        VkImageLayout final_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
// Fills levels 1.. of every layer from level 0 by linear blits, one level at a time with a barrier
// between levels, and leaves the image in final_layout. Throws if the format cannot be blitted
// with linear filtering.
void generate_mipmaps(const Context& ctx, Image2D& image,
                      VkImageLayout final_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
// The tightly packed texels of one layer and level, after all submitted work; the image returns to
// the layout it had.
[[nodiscard]] std::vector<std::byte> readback_image(const Context& ctx, Image2D& image, std::uint32_t layer,
                                                    std::uint32_t level);

// RGBA floats (4 per texel) <-> texels of R32G32B32A32_SFLOAT, R16G16B16A16_SFLOAT (half, round to
// nearest) or R8G8B8A8_UNORM (round(v * 255), clamped). Other formats throw.
[[nodiscard]] std::vector<std::byte> encode_rgba(VkFormat format, std::span<const float> rgba);
[[nodiscard]] std::vector<float> decode_rgba(VkFormat format, std::span<const std::byte> texels);

struct SamplerDesc {
  VkFilter filter = VK_FILTER_LINEAR;
  bool mipmaps = true;                                              // all levels; false: level 0 only
  VkSamplerMipmapMode mipmap_mode = VK_SAMPLER_MIPMAP_MODE_LINEAR;  // between levels (with mipmaps)
  VkSamplerAddressMode address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  float max_anisotropy = 1.0f;  // > 1 enables anisotropy where the device has it (clamped to its limit)
};

class Sampler {
 public:
  Sampler() = default;
  Sampler(const Context& ctx, const SamplerDesc& desc = {}, const std::string& debug_name = {});
  [[nodiscard]] VkSampler handle() const { return sampler_.get(); }

 private:
  UniqueSampler sampler_;
};

}  // namespace vkbtf::gpu
