// The per-draw state both BTF renderers (renderer.hpp, deferred.hpp) keep: frame slots, each a
// uniform region per draw and a descriptor set per draw, written with a material's bindings; and
// the samplers of those bindings.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/descriptors.hpp"
#include "gpu/image.hpp"
#include "gpu/pipeline.hpp"
#include "render/material_gpu.hpp"

namespace vkbtf::render {

// The material bindings 0..6 of render_interface.h (layers, weights, direction sets, frame block).
[[nodiscard]] std::vector<gpu::DescriptorBinding> material_bindings();

// The material layers' sampler: linear, repeating (tilings), trilinear or the nearest level.
[[nodiscard]] gpu::SamplerDesc layer_sampler_desc(bool nearest_mip_level, float max_anisotropy);
// Nearest texels of level 0 (direction lookup cubemaps, the G-buffer).
[[nodiscard]] gpu::SamplerDesc texel_sampler_desc();

class DrawSlots {
 public:
  DrawSlots() = default;
  // `frames` slots of `draws` uniform regions (RenderFrame) and descriptor sets of `layout_of`'s set 0.
  DrawSlots(const gpu::Context& ctx, const gpu::Pipeline& layout_of, std::uint32_t frames, std::uint32_t draws,
            const std::string& name);

  // Starts slot `slot`: the GPU has finished the work last recorded with it.
  void begin_frame(std::uint32_t slot);
  // Writes `frame` (a RenderFrame) into the slot's next uniform region and the material's bindings
  // into its next descriptor set, and returns the set. vkbtf::Error past `draws` in one frame.
  gpu::DescriptorSet& next(const void* frame, const MaterialGpu& material, VkSampler layer_sampler,
                           VkSampler lookup_sampler);
  // Draws recorded in the current slot so far.
  [[nodiscard]] std::uint32_t used() const { return slots_.empty() ? 0 : slots_[slot_].used; }
  [[nodiscard]] std::uint32_t frames() const { return static_cast<std::uint32_t>(slots_.size()); }

 private:
  struct Slot {
    gpu::Buffer uniforms;
    std::vector<gpu::DescriptorSet> sets;
    std::uint32_t used = 0;
  };
  std::vector<Slot> slots_;
  std::uint32_t slot_ = 0;
  VkDeviceSize stride_ = 0;
};

}  // namespace vkbtf::render
