// Image2D creation, views, layout tracking, samplers and RGBA float <-> texel conversion.
#include "gpu/image.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <glm/gtc/packing.hpp>

#include "core/error.hpp"
#include "gpu/barriers.hpp"
#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {
namespace {

std::string label(const ImageDesc& d) {
  return d.debug_name.empty() ? std::string("image") : "image '" + d.debug_name + "'";
}

}  // namespace

std::uint32_t full_mip_count(std::uint32_t width, std::uint32_t height) {
  const std::uint32_t largest = std::max({width, height, 1u});
  return static_cast<std::uint32_t>(std::bit_width(largest));
}

bool is_depth_format(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return true;
    default: return false;
  }
}

std::uint32_t bc_block_bytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_BC1_RGB_UNORM_BLOCK:
    case VK_FORMAT_BC1_RGB_SRGB_BLOCK:
    case VK_FORMAT_BC1_RGBA_UNORM_BLOCK:
    case VK_FORMAT_BC1_RGBA_SRGB_BLOCK:
    case VK_FORMAT_BC4_UNORM_BLOCK:
    case VK_FORMAT_BC4_SNORM_BLOCK: return 8;
    case VK_FORMAT_BC2_UNORM_BLOCK:
    case VK_FORMAT_BC2_SRGB_BLOCK:
    case VK_FORMAT_BC3_UNORM_BLOCK:
    case VK_FORMAT_BC3_SRGB_BLOCK:
    case VK_FORMAT_BC5_UNORM_BLOCK:
    case VK_FORMAT_BC5_SNORM_BLOCK:
    case VK_FORMAT_BC6H_UFLOAT_BLOCK:
    case VK_FORMAT_BC6H_SFLOAT_BLOCK:
    case VK_FORMAT_BC7_UNORM_BLOCK:
    case VK_FORMAT_BC7_SRGB_BLOCK: return 16;
    default: return 0;
  }
}

VkDeviceSize level_byte_size(VkFormat format, std::uint32_t width, std::uint32_t height) {
  if (const std::uint32_t block = bc_block_bytes(format))
    return VkDeviceSize{(width + 3) / 4} * ((height + 3) / 4) * block;
  const std::uint32_t texel = format_texel_size(format);
  VKBTF_CHECK(texel > 0, "format " << static_cast<int>(format) << " has no known texel size");
  return VkDeviceSize{width} * height * texel;
}

Image2D::Image2D(const Context& ctx, const ImageDesc& desc) : desc_(desc) {
  const std::string what = label(desc_);
  VKBTF_CHECK(bc_block_bytes(desc_.format) == 0 || ctx.enabled_features().textureCompressionBC,
              what << ": the device does not support BC texture compression");
  VKBTF_CHECK(desc_.width > 0 && desc_.height > 0 && desc_.layers > 0,
              what << ": size " << desc_.width << "x" << desc_.height << "x" << desc_.layers << " has a zero");
  const VkPhysicalDeviceLimits& limits = ctx.limits();
  VKBTF_CHECK(desc_.width <= limits.maxImageDimension2D && desc_.height <= limits.maxImageDimension2D,
              what << ": " << desc_.width << "x" << desc_.height << " exceeds maxImageDimension2D ("
                   << limits.maxImageDimension2D << ")");
  VKBTF_CHECK(desc_.layers <= limits.maxImageArrayLayers, what << ": " << desc_.layers
                                                               << " layers exceed maxImageArrayLayers ("
                                                               << limits.maxImageArrayLayers << ")");
  const std::uint32_t full = full_mip_count(desc_.width, desc_.height);
  if (desc_.mip_levels == 0) desc_.mip_levels = full;
  VKBTF_CHECK(desc_.mip_levels <= full,
              what << ": " << desc_.mip_levels << " mip levels, at most " << full << " possible");
  desc_.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

  VkImageFormatProperties fp{};
  const VkResult supported = vkGetPhysicalDeviceImageFormatProperties(
      ctx.physical_device(), desc_.format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, desc_.usage, 0, &fp);
  VKBTF_CHECK(supported == VK_SUCCESS, what << ": the device does not support format " << static_cast<int>(desc_.format)
                                            << " with usage 0x" << std::hex << desc_.usage);
  VKBTF_CHECK(
      desc_.layers <= fp.maxArrayLayers && desc_.mip_levels <= fp.maxMipLevels,
      what << ": the format allows at most " << fp.maxArrayLayers << " layers and " << fp.maxMipLevels << " levels");

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc_.format;
  info.extent = {desc_.width, desc_.height, 1};
  info.mipLevels = desc_.mip_levels;
  info.arrayLayers = desc_.layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc_.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateImage(ctx.device(), &info, nullptr, &image), what << ": cannot create");
  image_ = UniqueImage(ctx.device(), image);
  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(ctx.device(), image, &req);
  memory_ = Allocation(ctx, req, MemoryUse::GpuOnly, what);
  VKBTF_VK_CHECK(vkBindImageMemory(ctx.device(), image, memory_.memory(), 0), what << ": cannot bind memory");
  ctx.set_debug_name(image, VK_OBJECT_TYPE_IMAGE, desc_.debug_name);
  const bool array = desc_.array_view || desc_.layers > 1;
  view_ = create_view(ctx, array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D, 0, desc_.mip_levels, 0,
                      desc_.layers);
}

std::uint32_t Image2D::level_width(std::uint32_t level) const { return std::max(1u, desc_.width >> level); }
std::uint32_t Image2D::level_height(std::uint32_t level) const { return std::max(1u, desc_.height >> level); }

bool has_stencil_aspect(VkFormat format) {
  return format == VK_FORMAT_D16_UNORM_S8_UINT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
         format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

VkImageAspectFlags Image2D::aspect() const {
  if (has_stencil_aspect(desc_.format)) return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
  return is_depth_format(desc_.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

VkImageSubresourceRange Image2D::full_range() const { return {aspect(), 0, desc_.mip_levels, 0, desc_.layers}; }

void Image2D::transition(VkCommandBuffer cmd, VkImageLayout new_layout, VkPipelineStageFlags2 src_stages,
                         VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access) {
  image_barrier(cmd, handle(), full_range(), layout_, new_layout, src_stages, src_access, dst_stages, dst_access);
  layout_ = new_layout;
}

UniqueImageView Image2D::create_view(const Context& ctx, VkImageViewType type, std::uint32_t base_level,
                                     std::uint32_t level_count, std::uint32_t base_layer,
                                     std::uint32_t layer_count) const {
  VKBTF_CHECK(base_level + level_count <= desc_.mip_levels && base_layer + layer_count <= desc_.layers,
              label(desc_) << ": view of levels " << base_level << "+" << level_count << ", layers " << base_layer
                           << "+" << layer_count << " lies outside the image");
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = handle();
  info.viewType = type;
  info.format = desc_.format;
  info.subresourceRange = {aspect(), base_level, level_count, base_layer, layer_count};
  VkImageView view = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateImageView(ctx.device(), &info, nullptr, &view), label(desc_) << ": cannot create a view");
  ctx.set_debug_name(view, VK_OBJECT_TYPE_IMAGE_VIEW, desc_.debug_name);
  return UniqueImageView(ctx.device(), view);
}

std::vector<std::byte> encode_rgba(VkFormat format, std::span<const float> rgba) {
  VKBTF_CHECK(rgba.size() % 4 == 0, "encode_rgba: " << rgba.size() << " floats are not whole RGBA texels");
  std::vector<std::byte> out(rgba.size() * format_texel_size(format) / 4);
  switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT: std::memcpy(out.data(), rgba.data(), rgba.size_bytes()); break;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      for (std::size_t i = 0; i < rgba.size(); ++i) {
        const std::uint16_t h = glm::packHalf1x16(rgba[i]);
        std::memcpy(out.data() + 2 * i, &h, 2);
      }
      break;
    case VK_FORMAT_R8G8B8A8_UNORM:
      for (std::size_t i = 0; i < rgba.size(); ++i)
        out[i] = static_cast<std::byte>(std::lround(std::clamp(rgba[i], 0.0f, 1.0f) * 255.0f));
      break;
    default:
      throw Error("encode_rgba: format " + std::to_string(static_cast<int>(format)) +
                  " is not RGBA32F, RGBA16F or RGBA8");
  }
  return out;
}

std::vector<float> decode_rgba(VkFormat format, std::span<const std::byte> texels) {
  const std::uint32_t texel = format_texel_size(format);
  VKBTF_CHECK(texel > 0 && texels.size() % texel == 0, "decode_rgba: not a whole number of texels");
  std::vector<float> out(texels.size() / texel * 4);
  switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT: std::memcpy(out.data(), texels.data(), texels.size()); break;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      for (std::size_t i = 0; i < out.size(); ++i) {
        std::uint16_t h = 0;
        std::memcpy(&h, texels.data() + 2 * i, 2);
        out[i] = glm::unpackHalf1x16(h);
      }
      break;
    case VK_FORMAT_R8G8B8A8_UNORM:
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(texels[i]) / 255.0f;
      break;
    default:
      throw Error("decode_rgba: format " + std::to_string(static_cast<int>(format)) +
                  " is not RGBA32F, RGBA16F or RGBA8");
  }
  return out;
}

Sampler::Sampler(const Context& ctx, const SamplerDesc& desc, const std::string& debug_name) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = desc.filter;
  info.minFilter = desc.filter;
  info.mipmapMode = desc.mipmaps ? desc.mipmap_mode : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = desc.address;
  info.minLod = 0.0f;
  info.maxLod = desc.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f;
  if (desc.max_anisotropy > 1.0f && ctx.enabled_features().samplerAnisotropy) {
    info.anisotropyEnable = VK_TRUE;
    info.maxAnisotropy = std::min(desc.max_anisotropy, ctx.limits().maxSamplerAnisotropy);
  }
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  VkSampler sampler = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler), "Vulkan: cannot create a sampler");
  sampler_ = UniqueSampler(ctx.device(), sampler);
  ctx.set_debug_name(sampler, VK_OBJECT_TYPE_SAMPLER, debug_name);
}

}  // namespace vkbtf::gpu
