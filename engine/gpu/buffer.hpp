// Buffer (a VkBuffer with its own memory), BufferView (texel-buffer view), and the staging
// upload/readback functions that work whether or not the buffer is host-visible.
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

class Buffer {
 public:
  Buffer() = default;
  // usage always gains TRANSFER_SRC and TRANSFER_DST (for staging). Throws vkbtf::Error on size 0,
  // a size beyond the device's limits, or allocation failure.
  Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use = MemoryUse::GpuOnly,
         const std::string& debug_name = {});

  [[nodiscard]] VkBuffer handle() const { return buffer_.get(); }
  [[nodiscard]] VkDeviceSize size() const { return size_; }
  [[nodiscard]] VkBufferUsageFlags usage() const { return usage_; }
  [[nodiscard]] VkDeviceMemory memory() const { return memory_.memory(); }
  [[nodiscard]] const Allocation& allocation() const { return memory_; }
  [[nodiscard]] bool host_visible() const { return memory_.host_visible(); }
  [[nodiscard]] std::byte* mapped() const { return static_cast<std::byte*>(memory_.mapped()); }
  [[nodiscard]] const std::string& name() const { return name_; }

  // Host access of a mapped buffer (Upload/Readback): memcpy plus flush / invalidate.
  void write(const void* data, VkDeviceSize size, VkDeviceSize offset = 0);
  void read(void* out, VkDeviceSize size, VkDeviceSize offset = 0) const;
  void flush(VkDeviceSize offset = 0, VkDeviceSize size = VK_WHOLE_SIZE) const { memory_.flush(offset, size); }
  void invalidate(VkDeviceSize offset = 0, VkDeviceSize size = VK_WHOLE_SIZE) const {
    memory_.invalidate(offset, size);
  }

 private:
  UniqueBuffer buffer_;
  Allocation memory_;
  VkDeviceSize size_ = 0;
  VkBufferUsageFlags usage_ = 0;
  std::string name_;
};

// Writes bytes into the buffer at offset and waits until done. A mapped buffer is written directly;
// any other goes through a staging buffer and a copy, with barriers against earlier and later GPU work.
void upload_to_buffer(const Context& ctx, Buffer& dst, const void* data, VkDeviceSize size, VkDeviceSize offset = 0);
// Reads bytes back to the host after all submitted GPU work (copy through staging when not mapped;
// a barrier to host reads either way).
void readback_buffer(const Context& ctx, const Buffer& src, void* out, VkDeviceSize size, VkDeviceSize offset = 0);

template <typename T>
void upload_to_buffer(const Context& ctx, Buffer& dst, std::span<const T> values, VkDeviceSize offset = 0) {
  upload_to_buffer(ctx, dst, values.data(), values.size_bytes(), offset);
}
template <typename T>
[[nodiscard]] std::vector<T> readback_vector(const Context& ctx, const Buffer& src, std::size_t count,
                                             VkDeviceSize offset = 0) {
  std::vector<T> out(count);
  readback_buffer(ctx, src, out.data(), count * sizeof(T), offset);
  return out;
}
// A GpuOnly buffer holding the values.
template <typename T>
[[nodiscard]] Buffer create_buffer_with_data(const Context& ctx, std::span<const T> values, VkBufferUsageFlags usage,
                                             const std::string& debug_name = {}) {
  Buffer buffer(ctx, values.size_bytes(), usage, MemoryUse::GpuOnly, debug_name);
  upload_to_buffer(ctx, buffer, values.data(), values.size_bytes(), 0);
  return buffer;
}

// A texel-buffer view (samplerBuffer / imageBuffer in GLSL). Checks the format's buffer features
// against the buffer's usage, the offset alignment and maxTexelBufferElements.
class BufferView {
 public:
  BufferView() = default;
  BufferView(const Context& ctx, const Buffer& buffer, VkFormat format, VkDeviceSize offset = 0,
             VkDeviceSize range = VK_WHOLE_SIZE, const std::string& debug_name = {});
  [[nodiscard]] VkBufferView handle() const { return view_.get(); }
  [[nodiscard]] VkFormat format() const { return format_; }
  [[nodiscard]] VkDeviceSize elements() const { return elements_; }

 private:
  UniqueBufferView view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkDeviceSize elements_ = 0;
};

// Bytes per texel of the uncompressed formats the engine uses (R/RG/RGBA 8, 16, 32 bit); 0 if unknown.
[[nodiscard]] std::uint32_t format_texel_size(VkFormat format);

}  // namespace vkbtf::gpu
