// Image transfers: staging upload of a level, mip generation by blits, readback of one level.
#include <algorithm>

#include "core/error.hpp"
#include "gpu/barriers.hpp"
#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"

namespace vkbtf::gpu {
namespace {

constexpr VkAccessFlags2 kAnyAccess = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

std::string label(const Image2D& image) {
  return image.desc().debug_name.empty() ? std::string("image") : "image '" + image.desc().debug_name + "'";
}

VkDeviceSize level_bytes(const Image2D& image, std::uint32_t level) {
  return level_byte_size(image.format(), image.level_width(level), image.level_height(level));
}

}  // namespace

void upload_image(const Context& ctx, Image2D& image, const void* data, VkDeviceSize size, std::uint32_t first_layer,
                  std::uint32_t layer_count, VkImageLayout final_layout) {
  upload_image_level(ctx, image, 0, data, size, first_layer, layer_count, final_layout);
}

void upload_image_level(const Context& ctx, Image2D& image, std::uint32_t level, const void* data, VkDeviceSize size,
                        std::uint32_t first_layer, std::uint32_t layer_count, VkImageLayout final_layout) {
  VKBTF_CHECK(layer_count > 0 && first_layer + layer_count <= image.layers(),
              label(image) << ": layers " << first_layer << "+" << layer_count << " outside its " << image.layers());
  VKBTF_CHECK(level < image.mip_levels(),
              label(image) << ": no mip level " << level << " (it has " << image.mip_levels() << ")");
  const VkDeviceSize layer_size = level_bytes(image, level);
  VKBTF_CHECK(size == layer_size * layer_count, label(image) << ": upload of " << size << " bytes, " << layer_count
                                                             << " layers need " << layer_size * layer_count);
  const auto* bytes = static_cast<const std::byte*>(data);
  const VkDeviceSize chunk = staging_chunk_bytes();
  const std::uint32_t per_chunk =
      static_cast<std::uint32_t>(std::clamp<VkDeviceSize>(chunk / layer_size, 1, layer_count));
  Buffer staging(ctx, layer_size * per_chunk, 0, MemoryUse::Upload, "image upload staging");
  for (std::uint32_t done = 0; done < layer_count;) {
    const std::uint32_t n = std::min(per_chunk, layer_count - done);
    staging.write(bytes + done * layer_size, n * layer_size, 0);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      image.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                       VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
      VkBufferImageCopy region{};
      region.imageSubresource = {image.aspect(), level, first_layer + done, n};
      region.imageExtent = {image.level_width(level), image.level_height(level), 1};
      vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      image.transition(cmd, final_layout, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, kAnyAccess);
    });
    done += n;
  }
}

void generate_mipmaps(const Context& ctx, Image2D& image, VkImageLayout final_layout) {
  VKBTF_CHECK(image.layout() != VK_IMAGE_LAYOUT_UNDEFINED, label(image)
                                                               << ": mip generation before level 0 was written");
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), image.format(), &fp);
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  VKBTF_CHECK((fp.optimalTilingFeatures & need) == need, label(image) << ": the device cannot blit format "
                                                                      << static_cast<int>(image.format())
                                                                      << " with linear filtering");
  const std::uint32_t levels = image.mip_levels();
  const VkImageAspectFlags aspect = image.aspect();
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    image_barrier(cmd, image.handle(), {aspect, 0, 1, 0, image.layers()}, image.layout(),
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    if (levels > 1)  // the old contents of levels 1.. are replaced: no need to keep them
      image_barrier(cmd, image.handle(), {aspect, 1, levels - 1, 0, image.layers()}, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                    VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    for (std::uint32_t level = 1; level < levels; ++level) {
      VkImageBlit2 blit{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
      blit.srcSubresource = {aspect, level - 1, 0, image.layers()};
      blit.srcOffsets[1] = {static_cast<std::int32_t>(image.level_width(level - 1)),
                            static_cast<std::int32_t>(image.level_height(level - 1)), 1};
      blit.dstSubresource = {aspect, level, 0, image.layers()};
      blit.dstOffsets[1] = {static_cast<std::int32_t>(image.level_width(level)),
                            static_cast<std::int32_t>(image.level_height(level)), 1};
      VkBlitImageInfo2 info{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
      info.srcImage = image.handle();
      info.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
      info.dstImage = image.handle();
      info.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
      info.regionCount = 1;
      info.pRegions = &blit;
      info.filter = VK_FILTER_LINEAR;
      vkCmdBlitImage2(cmd, &info);
      image_barrier(cmd, image.handle(), {aspect, level, 1, 0, image.layers()}, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    }
    image.set_layout(VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    image.transition(cmd, final_layout, VK_PIPELINE_STAGE_2_BLIT_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, kAnyAccess);
  });
}

std::vector<std::byte> readback_image(const Context& ctx, Image2D& image, std::uint32_t layer, std::uint32_t level) {
  VKBTF_CHECK(layer < image.layers() && level < image.mip_levels(),
              label(image) << ": no layer " << layer << " level " << level << " to read back");
  const VkImageLayout original = image.layout();
  VKBTF_CHECK(original != VK_IMAGE_LAYOUT_UNDEFINED, label(image) << ": read back before anything was written");
  const VkDeviceSize size = level_bytes(image, level);
  Buffer staging(ctx, size, 0, MemoryUse::Readback, "image readback staging");
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    image.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {image.aspect(), level, layer, 1};
    region.imageExtent = {image.level_width(level), image.level_height(level), 1};
    vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1, &region);
    barrier_transfer_to_host(cmd);
    image.transition(cmd, original, VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, kAnyAccess);
  });
  std::vector<std::byte> out(size);
  staging.read(out.data(), size, 0);
  return out;
}

}  // namespace vkbtf::gpu
