// A BTF material on the GPU for the renderer (docs/design.md §6): the size it will take, checked against
// the device's limits before anything is uploaded; the per-view mean + C eigen-textures packed into
// ceil(3(C+1)/4) RGBA16F layers, split over as many mip-mapped 2D array images as the device's
// maxImageArrayLayers asks for (LayerSplit); the weights in an RGBA32UI texel buffer; both direction
// sets' triangulation texels and lookup cubemaps. A tile set (a Wei atlas per view in the same
// layers, plus tile size and hash seed) uses the same layout.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "btf/directions.hpp"
#include "gpu/buffer.hpp"
#include "gpu/image.hpp"
#include "render/direction_lookup.hpp"

namespace vkbtf {
class CompressedBtf;
namespace gpu {
class Context;
}
namespace synth {
class TileSet;
}
}  // namespace vkbtf

namespace vkbtf::render {

enum class MaterialKind { Compressed, TileSet };

// RGBA16F layers holding one view's 3(C + 1) scalars (mean RGB, then eigen-texture k's RGB, in
// order; scalar s sits in layer s / 4, channel s % 4).
[[nodiscard]] std::uint32_t layers_per_view(int components);
// RGBA32UI texels holding the coefficients of one (view, light) as halves, 8 a texel: 1 for the
// mean, then the C weights: ceil((C + 1) / 8). Texel t holds components 8t … 8t+7; its .xy are
// the coefficient group 2t (components 8t … 8t+3, whose RGB scalars fill layers 6t … 6t+2 of the
// view), .zw the group 2t+1.
[[nodiscard]] std::uint32_t weight_texels_per_pair(int components);

// The weight buffer holds one table per light blend (LightBlend): the cosine blend's first (every
// coefficient of a (view, light j) pair divided by light_blend_cosine(j), so blending gives the
// reflectance BTF / cos θ, which the shader multiplies by the true cosine), then the paper's (the
// stored coefficients). Each table is V · L · weight_texels_per_pair(C) texels.
inline constexpr std::uint64_t kLightBlendTables = 2;
// cos θ_j of a sampled light, at least kMinLightBlendCosine (cos 88°: a light sampled at the
// horizon would divide by 0; such a light delivers almost nothing either way).
inline constexpr double kMinLightBlendCosine = 0.0348994967025;
[[nodiscard]] double light_blend_cosine(const Direction& light);

// How a material's layers are spread over array images (docs/design.md §6): image i holds, for
// every view v, the view's layers i·K … i·K + K − 1 at its layers v·K … v·K + K − 1, so a view's
// layer k is layer v·K + k % K of image k / K. The image index depends on k alone, not on the view,
// so it is the same for every fragment of a draw (dynamically uniform). K is the fewest layers that
// spread a view's layers evenly over the fewest images holding at most `max_layers` layers each;
// a material that fits one image keeps K = layers per view (one image, the layout of old).
struct LayerSplit {
  std::uint32_t per_image = 0;  // K: layers of each view in one image (0: not even one layer fits)
  std::uint32_t images = 0;     // ceil(layers per view / K)
};
[[nodiscard]] LayerSplit split_layers(std::size_t views, std::uint32_t per_view, std::uint32_t max_layers);

// What a material needs on the GPU, computed before any upload.
struct MaterialGpuSize {
  std::uint32_t width = 0, height = 0;  // layer size in texels
  std::uint32_t layers = 0;             // V · layers_per_view(C): the layers that hold data
  LayerSplit split;                     // over how many images (split_layers)
  std::uint32_t image_layers = 0;       // layers of each image: V · split.per_image
  std::uint32_t mip_levels = 0;         // full chain
  std::uint64_t image_bytes = 0;        // one array image, every level
  std::uint64_t layer_bytes = 0;        // every image, every level
  std::uint64_t weight_texels = 0;      // kLightBlendTables · V · L · ceil((C + 1) / 8)
  std::uint64_t weight_bytes = 0;
  std::uint64_t direction_bytes = 0;  // both triangulations and lookup cubemaps
  [[nodiscard]] std::uint64_t total_bytes() const { return layer_bytes + weight_bytes + direction_bytes; }
};

// `max_layers_per_image`: the layers one array image may hold (the device's maxImageArrayLayers;
// 0 = no split, every layer in one image, for sizes computed without a device).
[[nodiscard]] MaterialGpuSize material_gpu_size(std::uint32_t width, std::uint32_t height, std::size_t views,
                                                std::size_t lights, int components, std::uint64_t direction_bytes = 0,
                                                std::uint32_t max_layers_per_image = 0);

// The layers one image may hold on this device: maxImageArrayLayers, or `override_limit` when it
// is smaller and not 0 (tests exercise the split on small materials).
[[nodiscard]] std::uint32_t max_layers_per_image(const gpu::Context& ctx, std::uint32_t override_limit = 0);

// vkbtf::Error "WHAT: ..." when the material cannot live on this device: a layer size beyond
// maxImageDimension2D, more views than one image's layers, more images than the shader's array
// (VKBTF_RENDER_MAX_LAYER_IMAGES), more weight texels than maxTexelBufferElements, one image
// beyond maxMemoryAllocationSize, the total beyond the largest device-local heap, or C below 1.
// Each names what the material needs and what the device has.
void check_material_fits(const gpu::Context& ctx, const MaterialGpuSize& size, int components, const std::string& what);

// One direction set's locate data on the GPU (layout of docs/rendering-geometry.md; the cubemap
// as a 6-layer R32UI 2D array, faces +X, −X, +Y, −Y, +Z, −Z).
struct DirectionSetGpu {
  DirectionSet set;
  std::unique_ptr<DirectionTriangulation> triangulation;
  std::unique_ptr<DirectionLookup> lookup;
  gpu::Buffer geometry;
  gpu::BufferView geometry_view;
  gpu::Image2D cubemap;
};
[[nodiscard]] std::uint64_t direction_set_gpu_bytes(const DirectionLookup& lookup);

// The description of a material to upload, independent of where it comes from.
struct MaterialSource {
  MaterialKind kind = MaterialKind::Compressed;
  std::string name;  // for errors and debug names (the file path)
  std::uint32_t width = 0, height = 0;
  DirectionSet views, lights;
  int components = 0;
  std::vector<float> weights;  // β[view][light][k], (view·L + light)·C + k
  // Fills view v's mean (W·H·3) and its C eigen-textures (C·W·H·3, texture k at k·W·H·3).
  std::function<void(std::size_t view, std::vector<float>& mean, std::vector<float>& eigen)> read_view;
  int tile_size = 0;                       // tile set: T (the layers are the 4T × 4T Wei atlas)
  std::uint32_t seed32 = 0;                // tile set: low ^ high 32 bits of the tiling seed
  std::uint32_t max_layers_per_image = 0;  // 0: the device's maxImageArrayLayers; smaller: split sooner (tests)
};

class MaterialGpu {
 public:
  // Computes the size, checks it (check_material_fits) and uploads, one view at a time.
  MaterialGpu(const gpu::Context& ctx, const MaterialSource& source);
  // A compressed BTF file (MaterialKind::Compressed).
  [[nodiscard]] static MaterialGpu from_compressed(const gpu::Context& ctx, const CompressedBtf& file);
  [[nodiscard]] static MaterialSource source_of(const CompressedBtf& file);
  // A tile-set file (MaterialKind::TileSet): each view's 4T × 4T Wei atlas layers, T, and the
  // file's tiling seed.
  [[nodiscard]] static MaterialGpu from_tile_set(const gpu::Context& ctx, const synth::TileSet& file);
  [[nodiscard]] static MaterialSource source_of(const synth::TileSet& file);

  MaterialGpu(MaterialGpu&&) noexcept = default;
  MaterialGpu& operator=(MaterialGpu&&) noexcept = default;

  [[nodiscard]] MaterialKind kind() const { return kind_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const MaterialGpuSize& size() const { return size_; }
  [[nodiscard]] std::size_t view_count() const { return views_.set.size(); }
  [[nodiscard]] std::size_t light_count() const { return lights_.set.size(); }
  [[nodiscard]] int components() const { return components_; }
  [[nodiscard]] int tile_size() const { return tile_size_; }
  [[nodiscard]] std::uint32_t seed32() const { return seed32_; }

  // Image i of size().split.images (LayerSplit).
  [[nodiscard]] const gpu::Image2D& layers(std::size_t image = 0) const { return layers_.at(image); }
  [[nodiscard]] std::size_t layer_image_count() const { return layers_.size(); }
  [[nodiscard]] const gpu::BufferView& weights() const { return weights_view_; }
  [[nodiscard]] const DirectionSetGpu& view_directions() const { return views_; }
  [[nodiscard]] const DirectionSetGpu& light_directions() const { return lights_; }

 private:
  MaterialKind kind_ = MaterialKind::Compressed;
  std::string name_;
  MaterialGpuSize size_;
  int components_ = 0;
  int tile_size_ = 0;
  std::uint32_t seed32_ = 0;
  std::vector<gpu::Image2D> layers_;
  gpu::Buffer weights_;
  gpu::BufferView weights_view_;
  DirectionSetGpu views_;
  DirectionSetGpu lights_;
};

}  // namespace vkbtf::render
