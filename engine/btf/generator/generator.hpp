// The procedural BTF generator (`vkbtf generate`'s engine): seeded, non-periodic material fields
// (height, albedo, BRDF) rendered like a measured BTF, i.e. rectified orthographic images of the
// reference plane with parallax from the view and cast shadows towards the light. See
// docs/generator.md for the model and the conventions.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "btf/dataset.hpp"
#include "btf/directions.hpp"
#include "core/image.hpp"
#include "gpu/compute_backend.hpp"

namespace vkbtf {

namespace gpu {
class Context;
}
namespace generator {
class MaterialField;
}

// The materials `vkbtf generate` offers: knit, leather, pebbles, weave.
[[nodiscard]] const std::vector<std::string>& generator_material_names();

// How the generated sample is lit and made (docs/generator.md). Measured: a lamp disc of finite
// size (penumbrae) and one diffuse bounce plus a dim surround, as a measurement dome lights a
// sample, on the materials' sample optics. Direct: the first generator bit for bit, for stress
// tests: a point lamp, no indirect light (hard, pitch-black shadows), the materials' stress optics
// (sharp, strong highlights and near-black gaps).
enum class GeneratorLighting { Measured, Direct };
// "measured", "direct"; and the parse: vkbtf::Error naming the valid values for any other name.
[[nodiscard]] const char* lighting_name(GeneratorLighting lighting);
[[nodiscard]] GeneratorLighting lighting_by_name(const std::string& name);

inline constexpr double kMaxCameraBlurSigma = 0.7;  // texels

struct MaterialParams {
  std::string name;  // one of generator_material_names() (tests may also use "bump", "step", "tall_step")
  std::uint32_t seed = 1;
  int size = 64;  // image width and height in texels, 1 … 4096
  GeneratorLighting lighting = GeneratorLighting::Measured;
  double camera_blur = 0;  // σ of a Gaussian point spread in the image plane, texels, 0 … 0.7 (0: none)
};

// One material: the field on the whole plane and its exact rendering at any direction pair.
class ProceduralMaterial {
 public:
  // vkbtf::Error for an unknown name (listing the valid ones), a size or camera blur out of range.
  explicit ProceduralMaterial(MaterialParams params);
  ~ProceduralMaterial();
  ProceduralMaterial(ProceduralMaterial&&) noexcept;
  ProceduralMaterial& operator=(ProceduralMaterial&&) noexcept;

  [[nodiscard]] const MaterialParams& params() const { return params_; }
  [[nodiscard]] double max_height() const;  // bound of the height field, texels
  [[nodiscard]] const generator::MaterialField& field() const { return *field_; }

  // The BTF image for one view and one light direction (θ ≤ 90; geometry clamps θ to 88°).
  // Linear RGB radiance per unit normal-incidence irradiance; the same values GeneratedBtf gives.
  [[nodiscard]] Image evaluate(const Direction& view, const Direction& light) const;

  // The height field (texel units) and the albedo at the image's texel centres, row 0 at the top.
  [[nodiscard]] std::vector<float> height_map() const;
  [[nodiscard]] Image albedo_map() const;

 private:
  MaterialParams params_;
  std::unique_ptr<generator::MaterialField> field_;
};

// A generated BTF streamed one view at a time. The CPU backend uses 2 threads; the GPU backend
// needs a context (the direct and indirect maps of every light stay on the GPU; one submit
// renders a view). Every light's maps and the bounce table are kept (≤ 2 GiB, else
// vkbtf::Error). read_view is not thread-safe; ProceduralMaterial::evaluate is. concurrent_reads()
// is true for the CPU backend only (the GPU backend submits to a device its consumer may share).
// `backend` is the engine's one choice (gpu/compute_backend.hpp): auto takes the GPU backend when
// `ctx` is a hardware GPU, else the CPU backend (gpu::choose_backend; the generator opens no device).
class GeneratedBtf : public BtfSource {
 public:
  GeneratedBtf(MaterialParams params, DirectionSet views, DirectionSet lights, gpu::ComputeBackend backend,
               gpu::Context* ctx = nullptr);
  ~GeneratedBtf() override;
  GeneratedBtf(const GeneratedBtf&) = delete;
  GeneratedBtf& operator=(const GeneratedBtf&) = delete;

  [[nodiscard]] const BtfInfo& info() const override;
  [[nodiscard]] std::vector<Image> read_view(std::size_t view) override;
  [[nodiscard]] const ProceduralMaterial& material() const;
  [[nodiscard]] gpu::ComputeBackend backend() const;
  [[nodiscard]] bool concurrent_reads() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vkbtf
