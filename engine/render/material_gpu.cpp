// Material upload: size computation and device checks first, then the packed layers (one view
// at a time through staging), mip generation, the weight texel buffer and both direction sets.
#include "render/material_gpu.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/gtc/packing.hpp>

#include "compress/compressed_file.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "render_interface.h"
#include "synth/tileset_file.hpp"

namespace vkbtf::render {

namespace {

constexpr VkFormat kLayerFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

std::string mib(std::uint64_t bytes) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB";
  return s.str();
}

DirectionSetGpu upload_directions(const gpu::Context& ctx, const DirectionSet& set, const std::string& what) {
  DirectionSetGpu d;
  d.set = set;
  d.triangulation = std::make_unique<DirectionTriangulation>(set);
  d.lookup = std::make_unique<DirectionLookup>(*d.triangulation);
  const auto& texels = d.lookup->geometry_texels();
  d.geometry = gpu::create_buffer_with_data(ctx, std::span<const float>(texels),
                                            VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, what + " geometry");
  d.geometry_view =
      gpu::BufferView(ctx, d.geometry, VK_FORMAT_R32G32B32A32_SFLOAT, 0, VK_WHOLE_SIZE, what + " geometry");
  const auto n = static_cast<std::uint32_t>(d.lookup->face_size());
  gpu::ImageDesc desc;
  desc.width = desc.height = n;
  desc.layers = 6;
  desc.format = VK_FORMAT_R32_UINT;
  desc.array_view = true;
  desc.debug_name = what + " lookup cubemap";
  d.cubemap = gpu::Image2D(ctx, desc);
  const auto& cube = d.lookup->cubemap();
  gpu::upload_image(ctx, d.cubemap, cube.data(), cube.size() * sizeof(std::uint32_t), 0, 6);
  return d;
}

}  // namespace

std::uint32_t layers_per_view(int components) { return static_cast<std::uint32_t>((3 * (components + 1) + 3) / 4); }
std::uint32_t weight_texels_per_pair(int components) { return static_cast<std::uint32_t>((components + 8) / 8); }

double light_blend_cosine(const Direction& light) {
  return std::max(std::cos(light.theta_deg * 3.14159265358979323846 / 180.0), kMinLightBlendCosine);
}

std::uint64_t direction_set_gpu_bytes(const DirectionLookup& lookup) {
  const auto n = static_cast<std::uint64_t>(lookup.face_size());
  return lookup.geometry_texels().size() * sizeof(float) + 6 * n * n * sizeof(std::uint32_t);
}

LayerSplit split_layers(std::size_t views, std::uint32_t per_view, std::uint32_t max_layers) {
  LayerSplit s;
  if (views == 0 || per_view == 0) return s;
  if (max_layers == 0) return {per_view, 1};
  const std::uint64_t most = std::min<std::uint64_t>(per_view, max_layers / views);
  if (most == 0) return s;
  s.images = static_cast<std::uint32_t>((per_view + most - 1) / most);
  s.per_image = (per_view + s.images - 1) / s.images;
  return s;
}

std::uint32_t max_layers_per_image(const gpu::Context& ctx, std::uint32_t override_limit) {
  const std::uint32_t device = ctx.limits().maxImageArrayLayers;
  return override_limit > 0 ? std::min(device, override_limit) : device;
}

MaterialGpuSize material_gpu_size(std::uint32_t width, std::uint32_t height, std::size_t views, std::size_t lights,
                                  int components, std::uint64_t direction_bytes, std::uint32_t max_layers_per_image) {
  MaterialGpuSize s;
  s.width = width;
  s.height = height;
  const std::uint32_t per_view = layers_per_view(std::max(components, 0));
  const std::uint64_t layers = static_cast<std::uint64_t>(views) * per_view;
  s.layers = static_cast<std::uint32_t>(std::min<std::uint64_t>(layers, 0xffffffffu));
  s.split = split_layers(views, per_view, max_layers_per_image);
  const std::uint64_t image_layers = static_cast<std::uint64_t>(views) * s.split.per_image;
  s.image_layers = static_cast<std::uint32_t>(std::min<std::uint64_t>(image_layers, 0xffffffffu));
  s.mip_levels = width > 0 && height > 0 ? gpu::full_mip_count(width, height) : 0;
  std::uint64_t level_texels = 0;
  for (std::uint32_t l = 0; l < s.mip_levels; ++l)
    level_texels += static_cast<std::uint64_t>(std::max(1u, width >> l)) * std::max(1u, height >> l);
  s.image_bytes = level_texels * 8 * image_layers;
  s.layer_bytes = s.image_bytes * s.split.images;
  s.weight_texels = kLightBlendTables * static_cast<std::uint64_t>(views) * lights * weight_texels_per_pair(components);
  s.weight_bytes = s.weight_texels * 16;
  s.direction_bytes = direction_bytes;
  return s;
}

void check_material_fits(const gpu::Context& ctx, const MaterialGpuSize& size, int components,
                         const std::string& what) {
  const VkPhysicalDeviceLimits& lim = ctx.limits();
  const std::string device = ctx.device_name();
  VKBTF_CHECK(size.width > 0 && size.height > 0, what << ": material has no texels");
  VKBTF_CHECK(components >= 1, what << ": " << components << " components; the renderer takes 1 or more");
  VKBTF_CHECK(size.width <= lim.maxImageDimension2D && size.height <= lim.maxImageDimension2D,
              what << ": material of " << size.width << " x " << size.height << " texels exceeds the device's "
                   << "maxImageDimension2D " << lim.maxImageDimension2D << " (" << device << ")");
  VKBTF_CHECK(size.split.images > 0 && size.image_layers <= lim.maxImageArrayLayers,
              what << ": material needs " << size.layers << " RGBA16F layers (" << layers_per_view(components)
                   << " per view); each image holds at least one layer of every view, more than the device's "
                   << "maxImageArrayLayers " << lim.maxImageArrayLayers << " (" << device << ")");
  VKBTF_CHECK(size.split.images <= VKBTF_RENDER_MAX_LAYER_IMAGES,
              what << ": material needs " << size.layers << " RGBA16F layers (" << layers_per_view(components)
                   << " per view), " << size.split.images << " array images of at most " << size.image_layers
                   << " layers under the device's maxImageArrayLayers " << lim.maxImageArrayLayers << " (" << device
                   << "); the renderer binds at most " << VKBTF_RENDER_MAX_LAYER_IMAGES);
  VKBTF_CHECK(size.weight_texels <= lim.maxTexelBufferElements,
              what << ": material needs " << size.weight_texels << " weight texels, more than the device's "
                   << "maxTexelBufferElements " << lim.maxTexelBufferElements << " (" << device << ")");
  const VkDeviceSize max_alloc = ctx.properties11().maxMemoryAllocationSize;
  VKBTF_CHECK(size.image_bytes <= max_alloc, what << ": each of the material's " << size.split.images
                                                  << " layer images needs " << mib(size.image_bytes)
                                                  << ", more than the device's maxMemoryAllocationSize "
                                                  << mib(max_alloc) << " (" << device << ")");
  VkDeviceSize heap = 0;
  const auto& mem = ctx.memory_properties();
  for (std::uint32_t h = 0; h < mem.memoryHeapCount; ++h)
    if (mem.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) heap = std::max(heap, mem.memoryHeaps[h].size);
  VKBTF_CHECK(size.total_bytes() <= heap,
              what << ": the material needs " << mib(size.total_bytes()) << " of GPU memory (layers "
                   << mib(size.layer_bytes) << ", weights " << mib(size.weight_bytes) << "), more than the device's "
                   << "largest device-local heap of " << mib(heap) << " (" << device << ")");
}

MaterialSource MaterialGpu::source_of(const CompressedBtf& file) {
  MaterialSource s;
  s.kind = MaterialKind::Compressed;
  s.name = file.path().string();
  s.width = static_cast<std::uint32_t>(file.info().width);
  s.height = static_cast<std::uint32_t>(file.info().height);
  s.views = file.info().views;
  s.lights = file.info().lights;
  s.components = file.components();
  s.weights = file.weights();
  s.read_view = [&file](std::size_t v, std::vector<float>& mean, std::vector<float>& eigen) {
    CompressedBtf::ViewBasis basis = file.read_view(v);
    mean = std::move(basis.mean.rgb);
    eigen.clear();
    for (const Image& e : basis.eigen) eigen.insert(eigen.end(), e.rgb.begin(), e.rgb.end());
  };
  return s;
}

MaterialSource MaterialGpu::source_of(const synth::TileSet& file) {
  const synth::TileSetHeader& h = file.header();
  MaterialSource s;
  s.kind = MaterialKind::TileSet;
  s.name = file.path().string();
  s.width = s.height = static_cast<std::uint32_t>(h.atlas_size());
  s.views = h.views;
  s.lights = h.lights;
  s.components = h.components;
  s.weights = h.weights;
  s.tile_size = h.tile_size;
  s.seed32 = static_cast<std::uint32_t>(h.seed) ^ static_cast<std::uint32_t>(h.seed >> 32);
  s.read_view = [&file](std::size_t v, std::vector<float>& mean, std::vector<float>& eigen) {
    synth::AtlasLayers layers = file.read_view(v);
    mean = std::move(layers.mean);
    eigen = std::move(layers.eigen);
  };
  return s;
}

MaterialGpu MaterialGpu::from_tile_set(const gpu::Context& ctx, const synth::TileSet& file) {
  return MaterialGpu(ctx, source_of(file));
}

MaterialGpu MaterialGpu::from_compressed(const gpu::Context& ctx, const CompressedBtf& file) {
  return MaterialGpu(ctx, source_of(file));
}

MaterialGpu::MaterialGpu(const gpu::Context& ctx, const MaterialSource& src)
    : kind_(src.kind), name_(src.name), components_(src.components), tile_size_(src.tile_size), seed32_(src.seed32) {
  const std::size_t V = src.views.size(), L = src.lights.size();
  const int C = src.components;
  VKBTF_CHECK(V > 0 && L > 0, name_ << ": material has no views or no lights");
  if (kind_ == MaterialKind::TileSet)
    VKBTF_CHECK(
        src.tile_size > 0 && src.width == 4u * static_cast<std::uint32_t>(src.tile_size) && src.height == src.width,
        name_ << ": a tile set's layers must be the 4T x 4T Wei atlas (T = " << src.tile_size << ", layers "
              << src.width << " x " << src.height << ")");
  // Direction sets are small: triangulate first so their size counts in the budget. A set that
  // cannot be triangulated (fewer than 3 directions, ...) is an error of this material's file.
  std::uint64_t dir_bytes = 0;
  try {
    DirectionTriangulation view_tri(src.views), light_tri(src.lights);
    dir_bytes =
        direction_set_gpu_bytes(DirectionLookup(view_tri)) + direction_set_gpu_bytes(DirectionLookup(light_tri));
  } catch (const Error& e) {
    throw file_error(name_, e.what());
  }
  size_ =
      material_gpu_size(src.width, src.height, V, L, C, dir_bytes, max_layers_per_image(ctx, src.max_layers_per_image));
  check_material_fits(ctx, size_, C, name_);
  VKBTF_CHECK(src.weights.size() == V * L * static_cast<std::size_t>(C),
              name_ << ": " << src.weights.size() << " weights, expected V·L·C = " << V * L * C);

  // Weights: ceil((C+1)/8) RGBA32UI texels per (view, light), each holding 8 coefficients as
  // halves (two a channel, the lower index in the low 16 bits): 1 (the mean's), then β_1 … β_C,
  // zero-padded; two tables (weight_table_offset): the cosine blend's coefficients divided by the
  // sampled light's cos θ_j (reflectance, the shader multiplies by the true cosine), then the
  // paper's as stored. NaN/Inf were refused when the file was read; a coefficient beyond half's
  // range is refused here.
  const std::uint32_t q = weight_texels_per_pair(C);
  const std::size_t table = V * L * q * 8;
  std::vector<std::uint16_t> halves(static_cast<std::size_t>(size_.weight_texels) * 8, 0);
  for (std::size_t pair = 0; pair < V * L; ++pair) {
    const double inv_cos = 1.0 / light_blend_cosine(src.lights[pair % L]);
    const auto put = [&](int k, float w) {
      const auto scaled = static_cast<float>(w * inv_cos);
      VKBTF_CHECK(std::abs(scaled) <= 65504.0f, name_ << ": weight " << w << " of (view " << pair / L << ", light "
                                                      << pair % L << ") is beyond the range of the GPU's half storage");
      halves[pair * q * 8 + k] = glm::packHalf1x16(scaled);
      halves[table + pair * q * 8 + k] = glm::packHalf1x16(w);
    };
    put(0, 1.0f);
    for (int k = 0; k < C; ++k) put(1 + k, src.weights[pair * C + k]);
  }
  std::vector<std::uint32_t> packed(halves.size() / 2);
  for (std::size_t i = 0; i < packed.size(); ++i)
    packed[i] = std::uint32_t(halves[2 * i]) | (std::uint32_t(halves[2 * i + 1]) << 16);
  weights_ = gpu::create_buffer_with_data(ctx, std::span<const std::uint32_t>(packed),
                                          VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, name_ + " weights");
  weights_view_ = gpu::BufferView(ctx, weights_, VK_FORMAT_R32G32B32A32_UINT, 0, VK_WHOLE_SIZE, name_ + " weights");

  // Layers: view v's layer k is layer v·K + k % K of image k / K (LayerSplit); the padding layers
  // of the last image (K · images − per_view of each view, fewer than the images) hold zeros.
  const std::uint32_t K = size_.split.per_image, images = size_.split.images;
  for (std::uint32_t i = 0; i < images; ++i) {
    gpu::ImageDesc desc;
    desc.width = src.width;
    desc.height = src.height;
    desc.layers = size_.image_layers;
    desc.mip_levels = size_.mip_levels;
    desc.format = kLayerFormat;
    desc.array_view = true;
    desc.debug_name = name_ + " layers" + (images > 1 ? " " + std::to_string(i) : std::string());
    layers_.emplace_back(ctx, desc);
  }
  const std::size_t texels = static_cast<std::size_t>(src.width) * src.height;
  const std::size_t P = texels * 3;
  std::vector<float> mean, eigen, rgba(texels * 4 * K * images);
  for (std::size_t v = 0; v < V; ++v) {
    src.read_view(v, mean, eigen);
    VKBTF_CHECK(mean.size() == P && eigen.size() == P * static_cast<std::size_t>(C),
                name_ << ": view " << v << " has " << mean.size() << " mean and " << eigen.size()
                      << " eigen-texture values, expected " << P << " and " << P * C);
    std::fill(rgba.begin(), rgba.end(), 0.0f);
    const auto scalars = static_cast<std::uint32_t>(3 * (C + 1));
    for (std::uint32_t s = 0; s < scalars; ++s) {
      const std::uint32_t component = s / 3, channel = s % 3;
      const float* from = component == 0 ? mean.data() : eigen.data() + (component - 1) * P;
      float* to = rgba.data() + static_cast<std::size_t>(s / 4) * texels * 4 + s % 4;
      for (std::size_t t = 0; t < texels; ++t) to[t * 4] = from[t * 3 + channel];
    }
    const auto bytes = gpu::encode_rgba(kLayerFormat, rgba);
    const std::size_t chunk = bytes.size() / images;  // K layers
    for (std::uint32_t i = 0; i < images; ++i)
      gpu::upload_image(ctx, layers_[i], bytes.data() + i * chunk, chunk, static_cast<std::uint32_t>(v) * K, K,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  }
  for (gpu::Image2D& image : layers_) gpu::generate_mipmaps(ctx, image);
  views_ = upload_directions(ctx, src.views, name_ + " views");
  lights_ = upload_directions(ctx, src.lights, name_ + " lights");
}

}  // namespace vkbtf::render
