// Frame slots of the BTF renderers: uniform regions and descriptor sets written per draw.
#include "render/draw_slots.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "render_interface.h"

namespace vkbtf::render {

std::vector<gpu::DescriptorBinding> material_bindings() {
  return {{VKBTF_RENDER_BINDING_LAYERS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VKBTF_RENDER_MAX_LAYER_IMAGES},
          {VKBTF_RENDER_BINDING_WEIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
          {VKBTF_RENDER_BINDING_VIEW_GEOMETRY, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
          {VKBTF_RENDER_BINDING_VIEW_LOOKUP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
          {VKBTF_RENDER_BINDING_LIGHT_GEOMETRY, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
          {VKBTF_RENDER_BINDING_LIGHT_LOOKUP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
          {VKBTF_RENDER_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}};
}

gpu::SamplerDesc layer_sampler_desc(bool nearest_mip_level, float max_anisotropy) {
  gpu::SamplerDesc d;
  d.address = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  d.max_anisotropy = max_anisotropy;
  if (nearest_mip_level) d.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  return d;
}

gpu::SamplerDesc texel_sampler_desc() {
  gpu::SamplerDesc d;
  d.filter = VK_FILTER_NEAREST;
  d.mipmaps = false;
  return d;
}

DrawSlots::DrawSlots(const gpu::Context& ctx, const gpu::Pipeline& layout_of, std::uint32_t frames, std::uint32_t draws,
                     const std::string& name) {
  VKBTF_CHECK(frames >= 1 && draws >= 1, name << ": frames in flight and draws per frame must be at least 1");
  const VkDeviceSize align = ctx.limits().minUniformBufferOffsetAlignment;
  stride_ = (sizeof(gpu_interface::RenderFrame) + align - 1) / align * align;
  slots_.resize(frames);
  for (std::uint32_t s = 0; s < frames; ++s) {
    slots_[s].uniforms = gpu::Buffer(ctx, stride_ * draws, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUse::Upload,
                                     name + " frame uniforms " + std::to_string(s));
    for (std::uint32_t d = 0; d < draws; ++d) slots_[s].sets.push_back(layout_of.make_descriptor_set(ctx));
  }
}

void DrawSlots::begin_frame(std::uint32_t slot) {
  VKBTF_CHECK(slot < slots_.size(), "BTF renderer: frame slot " << slot << " of " << slots_.size());
  slot_ = slot;
  slots_[slot].used = 0;
}

gpu::DescriptorSet& DrawSlots::next(const void* frame, const MaterialGpu& m, VkSampler layer_sampler,
                                    VkSampler lookup_sampler) {
  Slot& slot = slots_[slot_];
  VKBTF_CHECK(slot.used < slot.sets.size(),
              "BTF renderer: more than " << slot.sets.size() << " draws in one frame (draws_per_frame)");
  const VkDeviceSize offset = stride_ * slot.used;
  slot.uniforms.write(frame, sizeof(gpu_interface::RenderFrame), offset);
  gpu::DescriptorSet& set = slot.sets[slot.used++];
  // Every element of the layer array is written (the shader names each one): the material's
  // images, then its image 0 again.
  for (std::uint32_t i = 0; i < VKBTF_RENDER_MAX_LAYER_IMAGES; ++i)
    set.combined_image_sampler(VKBTF_RENDER_BINDING_LAYERS, m.layers(i < m.layer_image_count() ? i : 0).view(),
                               layer_sampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, i);
  set.uniform_texel_buffer(VKBTF_RENDER_BINDING_WEIGHTS, m.weights())
      .uniform_texel_buffer(VKBTF_RENDER_BINDING_VIEW_GEOMETRY, m.view_directions().geometry_view)
      .combined_image_sampler(VKBTF_RENDER_BINDING_VIEW_LOOKUP, m.view_directions().cubemap.view(), lookup_sampler)
      .uniform_texel_buffer(VKBTF_RENDER_BINDING_LIGHT_GEOMETRY, m.light_directions().geometry_view)
      .combined_image_sampler(VKBTF_RENDER_BINDING_LIGHT_LOOKUP, m.light_directions().cubemap.view(), lookup_sampler)
      .uniform_buffer(VKBTF_RENDER_BINDING_FRAME, slot.uniforms, offset, sizeof(gpu_interface::RenderFrame));
  return set;
}

}  // namespace vkbtf::render
