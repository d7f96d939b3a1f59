// GpuGenerator: buffers and texel views of the lattice, bounce table, direct and indirect stores,
// hits and output images; the four compute pipelines; the per-view submit.
#include "btf/generator/gpu_generator.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "gpu/barriers.hpp"
#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/pipeline.hpp"
#include "vkbtf_shaders.hpp"

namespace vkbtf::generator {

using namespace vkbtf::gpu;

namespace {
constexpr std::uint32_t kLocal = 8;
constexpr VkDeviceSize kMaxOutputBytes = VkDeviceSize{96} << 20;  // per shading dispatch

std::uint32_t groups(int items) { return static_cast<std::uint32_t>((items + kLocal - 1) / kLocal); }
}  // namespace

struct GpuGenerator::Resources {
  const Context& ctx;
  GeneratorLayout layout;
  GenPush base;
  int light_count;
  int lights_per_dispatch;
  Buffer heights, attributes, light_dirs, bounce, direct, indirect, hits, output;
  BufferView heights_view, attributes_view, light_dirs_view, bounce_view, direct_view, indirect_view, hits_view;
  ComputePipeline hit_pipeline, direct_pipeline, indirect_pipeline, shade_pipeline;
  DescriptorSet hit_set, direct_set, indirect_set, shade_set;

  Resources(const Context& c, const GeneratorLayout& l) : ctx(c), layout(l), base(l.base()) {}
};

GpuGenerator::GpuGenerator(const Context& ctx, const SurfaceLattice& lattice,
                           const std::vector<glm::vec4>& bounce_table, const GeneratorLayout& layout,
                           const DirectionSet& lights)
    : r_(std::make_unique<Resources>(ctx, layout)) {
  Resources& r = *r_;
  r.light_count = static_cast<int>(lights.size());
  const int n = layout.size();
  const VkDeviceSize image_bytes = VkDeviceSize(n) * VkDeviceSize(n) * 3 * sizeof(float);
  const VkDeviceSize output_cap = std::min<VkDeviceSize>(kMaxOutputBytes, ctx.limits().maxStorageBufferRange);
  VKBTF_CHECK(image_bytes <= output_cap, "generator: a " << n << "² image does not fit one GPU storage buffer");
  r.lights_per_dispatch =
      static_cast<int>(std::min<VkDeviceSize>(VkDeviceSize(r.light_count), output_cap / image_bytes));
  const VkDeviceSize direct_elements = VkDeviceSize(layout.grid_points()) * VkDeviceSize(r.light_count);
  const VkDeviceSize indirect_elements =
      layout.indirect() ? VkDeviceSize(layout.receiver_points()) * VkDeviceSize(r.light_count) : 1;
  const VkDeviceSize texel_limit = ctx.limits().maxTexelBufferElements;
  VKBTF_CHECK(direct_elements <= texel_limit && indirect_elements <= texel_limit &&
                  lattice.attributes.size() <= texel_limit && bounce_table.size() <= texel_limit,
              "generator: the light maps of " << r.light_count << " lights at " << n
                                              << "² exceed the device's texel-buffer limit");

  std::vector<glm::vec4> dirs;
  for (const auto& d : lights) dirs.push_back(layout.light_direction(d));
  // Without a bounce the table and the indirect store are never read; one element keeps them valid.
  const std::vector<glm::vec4> table = bounce_table.empty() ? std::vector<glm::vec4>(1) : bounce_table;
  const VkBufferUsageFlags texel = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
  const VkBufferUsageFlags rw_texel = texel | VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT;
  r.heights = create_buffer_with_data(ctx, std::span<const float>(lattice.heights), texel, "generator heights");
  r.attributes =
      create_buffer_with_data(ctx, std::span<const glm::vec4>(lattice.attributes), texel, "generator attributes");
  r.light_dirs = create_buffer_with_data(ctx, std::span<const glm::vec4>(dirs), texel, "generator light dirs");
  r.bounce = create_buffer_with_data(ctx, std::span<const glm::vec4>(table), texel, "generator bounce rays");
  r.direct = Buffer(ctx, direct_elements * sizeof(glm::vec4), rw_texel, MemoryUse::GpuOnly, "generator direct maps");
  r.indirect =
      Buffer(ctx, indirect_elements * sizeof(glm::vec4), rw_texel, MemoryUse::GpuOnly, "generator indirect maps");
  r.hits =
      Buffer(ctx, VkDeviceSize(n) * VkDeviceSize(n) * sizeof(GenHit), rw_texel, MemoryUse::GpuOnly, "generator hits");
  r.output = Buffer(ctx, image_bytes * VkDeviceSize(r.lights_per_dispatch), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                    MemoryUse::Readback, "generator images");
  const VkFormat rgba = VK_FORMAT_R32G32B32A32_SFLOAT;
  r.heights_view = BufferView(ctx, r.heights, VK_FORMAT_R32_SFLOAT);
  r.attributes_view = BufferView(ctx, r.attributes, rgba);
  r.light_dirs_view = BufferView(ctx, r.light_dirs, rgba);
  r.bounce_view = BufferView(ctx, r.bounce, rgba);
  r.direct_view = BufferView(ctx, r.direct, rgba);
  r.indirect_view = BufferView(ctx, r.indirect, rgba);
  r.hits_view = BufferView(ctx, r.hits, rgba);

  const auto u = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, s = VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
  r.hit_pipeline =
      ComputePipeline(ctx, shaders::generate_hits_comp, {{0, u}, {1, u}, {2, s}}, sizeof(GenPush), "generate_hits");
  r.direct_pipeline = ComputePipeline(ctx, shaders::generate_direct_comp, {{0, u}, {1, u}, {2, u}, {3, s}},
                                      sizeof(GenPush), "generate_direct");
  r.indirect_pipeline = ComputePipeline(ctx, shaders::generate_indirect_comp, {{0, u}, {1, u}, {2, s}}, sizeof(GenPush),
                                        "generate_indirect");
  r.shade_pipeline = ComputePipeline(ctx, shaders::generate_shade_comp,
                                     {{0, u}, {1, u}, {2, u}, {3, u}, {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                                     sizeof(GenPush), "generate_shade");
  r.hit_set = r.hit_pipeline.make_descriptor_set(ctx);
  r.hit_set.uniform_texel_buffer(0, r.heights_view).uniform_texel_buffer(1, r.attributes_view);
  r.hit_set.storage_texel_buffer(2, r.hits_view);
  r.direct_set = r.direct_pipeline.make_descriptor_set(ctx);
  r.direct_set.uniform_texel_buffer(0, r.heights_view).uniform_texel_buffer(1, r.attributes_view);
  r.direct_set.uniform_texel_buffer(2, r.light_dirs_view).storage_texel_buffer(3, r.direct_view);
  r.indirect_set = r.indirect_pipeline.make_descriptor_set(ctx);
  r.indirect_set.uniform_texel_buffer(0, r.direct_view).uniform_texel_buffer(1, r.bounce_view);
  r.indirect_set.storage_texel_buffer(2, r.indirect_view);
  r.shade_set = r.shade_pipeline.make_descriptor_set(ctx);
  r.shade_set.uniform_texel_buffer(0, r.hits_view).uniform_texel_buffer(1, r.direct_view);
  r.shade_set.uniform_texel_buffer(2, r.indirect_view).uniform_texel_buffer(3, r.light_dirs_view);
  r.shade_set.storage_buffer(4, r.output);

  // Every light's direct map, then (with a bounce) its indirect map, once for the whole BTF
  // (light = z of the dispatch grid, in chunks that respect the 65535 group limit).
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    const auto over_lights = [&](ComputePipeline& pipeline, const DescriptorSet& set, glm::ivec4 frame) {
      pipeline.bind(cmd, set);
      for (int first = 0; first < r.light_count; first += 65535) {
        GenPush push = r.base;
        push.image.w = first;
        push.lights = glm::ivec4(std::min(65535, r.light_count - first), r.light_count, r.base.lights.z, 0);
        pipeline.push(cmd, push);
        vkCmdDispatch(cmd, groups(frame.z), groups(frame.w), static_cast<std::uint32_t>(push.lights.x));
      }
      barrier_compute_to_compute(cmd);  // the next pass and the shading submits read the maps
    };
    over_lights(r.direct_pipeline, r.direct_set, r.base.grid);
    if (layout.indirect()) over_lights(r.indirect_pipeline, r.indirect_set, r.base.receivers);
  });
}

GpuGenerator::~GpuGenerator() = default;

std::vector<Image> GpuGenerator::render_view(const Direction& view) {
  Resources& r = *r_;
  const int n = r.base.image.x;
  const std::size_t texels = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  const GenPush view_push = r.layout.for_view(view);  // the same push values as the CPU reference
  std::vector<Image> images(static_cast<std::size_t>(r.light_count));
  for (int first = 0; first < r.light_count; first += r.lights_per_dispatch) {
    const int count = std::min(r.lights_per_dispatch, r.light_count - first);
    r.ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      barrier_compute_to_compute(cmd);  // after the previous submit's use of hits and output
      if (first == 0) {
        r.hit_pipeline.bind(cmd, r.hit_set);
        r.hit_pipeline.push(cmd, view_push);
        vkCmdDispatch(cmd, groups(n), groups(n), 1);
        barrier_compute_to_compute(cmd);
      }
      GenPush push = view_push;
      push.image.w = first;
      push.lights = glm::ivec4(count, r.light_count, r.base.lights.z, 0);
      r.shade_pipeline.bind(cmd, r.shade_set);
      r.shade_pipeline.push(cmd, push);
      vkCmdDispatch(cmd, groups(n), groups(n), static_cast<std::uint32_t>(count));
      barrier_compute_to_host(cmd);
    });
    const std::size_t floats = texels * 3;
    for (int i = 0; i < count; ++i) {
      Image& image = images[static_cast<std::size_t>(first + i)];
      image = Image(n, n);
      r.output.read(image.rgb.data(), floats * sizeof(float), VkDeviceSize(i) * floats * sizeof(float));
    }
  }
  return images;
}

}  // namespace vkbtf::generator
