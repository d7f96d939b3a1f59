// Buffer, BufferView and the staging upload/readback paths.
#include "gpu/buffer.hpp"

#include <algorithm>
#include <cstring>

#include "core/error.hpp"
#include "gpu/barriers.hpp"
#include "gpu/context.hpp"
#include "gpu/vk_check.hpp"

namespace vkbtf::gpu {
namespace {

std::string label(const std::string& name) { return name.empty() ? std::string("buffer") : "buffer '" + name + "'"; }

void check_range(const Buffer& buffer, VkDeviceSize size, VkDeviceSize offset) {
  VKBTF_CHECK(offset <= buffer.size() && size <= buffer.size() - offset,
              label(buffer.name()) << ": bytes [" << offset << ", " << offset + size << ") lie outside its "
                                   << buffer.size() << " bytes");
}

}  // namespace

Buffer::Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               const std::string& debug_name)
    : size_(size),
      usage_(usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT),
      name_(debug_name) {
  VKBTF_CHECK(size > 0, label(name_) << ": size is zero");
  VKBTF_CHECK(size <= ctx.properties13().maxBufferSize, label(name_) << ": " << size
                                                                     << " bytes exceed the device's maxBufferSize ("
                                                                     << ctx.properties13().maxBufferSize << ")");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage_;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateBuffer(ctx.device(), &info, nullptr, &buffer), label(name_)
                                                                            << ": cannot create " << size << " bytes");
  buffer_ = UniqueBuffer(ctx.device(), buffer);
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
  memory_ = Allocation(ctx, req, use, label(name_));
  VKBTF_VK_CHECK(vkBindBufferMemory(ctx.device(), buffer, memory_.memory(), 0), label(name_) << ": cannot bind memory");
  ctx.set_debug_name(buffer, VK_OBJECT_TYPE_BUFFER, name_);
}

void Buffer::write(const void* data, VkDeviceSize size, VkDeviceSize offset) {
  VKBTF_CHECK(host_visible(), label(name_) << ": not host-visible (use upload_to_buffer)");
  check_range(*this, size, offset);
  std::memcpy(mapped() + offset, data, size);
  memory_.flush(offset, size);
}

void Buffer::read(void* out, VkDeviceSize size, VkDeviceSize offset) const {
  VKBTF_CHECK(host_visible(), label(name_) << ": not host-visible (use readback_buffer)");
  check_range(*this, size, offset);
  memory_.invalidate(offset, size);
  std::memcpy(out, mapped() + offset, size);
}

void upload_to_buffer(const Context& ctx, Buffer& dst, const void* data, VkDeviceSize size, VkDeviceSize offset) {
  check_range(dst, size, offset);
  if (size == 0) return;
  if (dst.host_visible()) {
    // The queue submission that later uses the buffer makes these host writes visible.
    dst.write(data, size, offset);
    return;
  }
  const auto* bytes = static_cast<const std::byte*>(data);
  const VkDeviceSize chunk = staging_chunk_bytes();
  Buffer staging(ctx, std::min(size, chunk), 0, MemoryUse::Upload, "upload staging");
  for (VkDeviceSize done = 0; done < size;) {
    const VkDeviceSize n = std::min(size - done, chunk);
    staging.write(bytes + done, n, 0);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      memory_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
      VkBufferCopy region{0, offset + done, n};
      vkCmdCopyBuffer(cmd, staging.handle(), dst.handle(), 1, &region);
      memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    });
    done += n;
  }
}

void readback_buffer(const Context& ctx, const Buffer& src, void* out, VkDeviceSize size, VkDeviceSize offset) {
  check_range(src, size, offset);
  if (size == 0) return;
  if (src.host_visible()) {
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      memory_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    src.read(out, size, offset);
    return;
  }
  auto* bytes = static_cast<std::byte*>(out);
  const VkDeviceSize chunk = staging_chunk_bytes();
  Buffer staging(ctx, std::min(size, chunk), 0, MemoryUse::Readback, "readback staging");
  for (VkDeviceSize done = 0; done < size;) {
    const VkDeviceSize n = std::min(size - done, chunk);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      memory_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      VkBufferCopy region{offset + done, 0, n};
      vkCmdCopyBuffer(cmd, src.handle(), staging.handle(), 1, &region);
      barrier_transfer_to_host(cmd);
    });
    staging.read(bytes + done, n, 0);
    done += n;
  }
}

std::uint32_t format_texel_size(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8_UINT:
    case VK_FORMAT_R8_SINT: return 1;
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R16_UINT:
    case VK_FORMAT_R16_UNORM: return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_R8G8B8A8_UINT:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R16G16_UNORM:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32_SINT:
    case VK_FORMAT_D32_SFLOAT: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R16G16B16A16_UNORM:
    case VK_FORMAT_R16G16B16A16_UINT:
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R32G32_UINT: return 8;
    case VK_FORMAT_R32G32B32_SFLOAT: return 12;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT:
    case VK_FORMAT_R32G32B32A32_SINT: return 16;
    default: return 0;
  }
}

BufferView::BufferView(const Context& ctx, const Buffer& buffer, VkFormat format, VkDeviceSize offset,
                       VkDeviceSize range, const std::string& debug_name)
    : format_(format) {
  const std::string what = label(buffer.name()) + " texel view";
  const std::uint32_t texel = format_texel_size(format);
  VKBTF_CHECK(texel > 0, what << ": format " << static_cast<int>(format) << " is not a known texel-buffer format");
  const VkBufferUsageFlags texel_usage =
      buffer.usage() & (VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT);
  VKBTF_CHECK(texel_usage != 0, what << ": the buffer was not created with a texel-buffer usage");
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &fp);
  if (texel_usage & VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT)
    VKBTF_CHECK(fp.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT,
                what << ": the device cannot read format " << static_cast<int>(format) << " as a uniform texel buffer");
  if (texel_usage & VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT)
    VKBTF_CHECK(fp.bufferFeatures & VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT,
                what << ": the device cannot use format " << static_cast<int>(format) << " as a storage texel buffer");
  const VkDeviceSize align = std::max<VkDeviceSize>(1, ctx.limits().minTexelBufferOffsetAlignment);
  VKBTF_CHECK(offset % align == 0, what << ": offset " << offset << " is not a multiple of " << align);
  VKBTF_CHECK(offset < buffer.size(), what << ": offset " << offset << " lies beyond the buffer");
  if (range == VK_WHOLE_SIZE) range = (buffer.size() - offset) / texel * texel;
  VKBTF_CHECK(range > 0 && range % texel == 0 && range <= buffer.size() - offset,
              what << ": range " << range << " is not a positive whole number of " << texel
                   << "-byte texels inside the buffer");
  elements_ = range / texel;
  VKBTF_CHECK(elements_ <= ctx.limits().maxTexelBufferElements, what << ": " << elements_
                                                                     << " texels exceed maxTexelBufferElements ("
                                                                     << ctx.limits().maxTexelBufferElements << ")");
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer.handle();
  info.format = format;
  info.offset = offset;
  info.range = range;
  VkBufferView view = VK_NULL_HANDLE;
  VKBTF_VK_CHECK(vkCreateBufferView(ctx.device(), &info, nullptr, &view), what << ": cannot create");
  view_ = UniqueBufferView(ctx.device(), view);
  ctx.set_debug_name(view, VK_OBJECT_TYPE_BUFFER_VIEW, debug_name);
}

}  // namespace vkbtf::gpu
