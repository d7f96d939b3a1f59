// ProceduralMaterial (fields, exact evaluation at any direction) and GeneratedBtf (the streamed
// BTF with its CPU backend; the GPU backend is in gpu_generator.cpp).
#include "btf/generator/generator.hpp"
#include "core/parallel_for.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "btf/generator/gpu_generator.hpp"
#include "btf/generator/layout.hpp"
#include "btf/generator/materials.hpp"
#include "core/error.hpp"

namespace vkbtf {

using namespace generator;

namespace {
constexpr int kThreads = 2;
constexpr int kMaxSize = 4096;
constexpr std::size_t kMaxShadowBytes = std::size_t{2} << 30;  // every light's direct (and indirect) maps, kept

double max_theta(const DirectionSet& set) {
  double m = 0;
  for (const auto& d : set) m = std::max(m, d.theta_deg);
  return m;
}

std::string joined_names() {
  std::string s;
  for (const auto& n : public_material_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

const std::vector<std::string>& generator_material_names() { return public_material_names(); }

const char* lighting_name(GeneratorLighting lighting) {
  return lighting == GeneratorLighting::Direct ? "direct" : "measured";
}

GeneratorLighting lighting_by_name(const std::string& name) {
  if (name == "measured") return GeneratorLighting::Measured;
  if (name == "direct") return GeneratorLighting::Direct;
  throw Error("unknown lighting '" + name + "' (expected measured, direct)");
}

namespace {

// A Gaussian point spread of σ texels in the image plane, separable, clamped at the image edge
// (the same on both backends: it runs on the host after either).
void apply_camera_blur(Image& image, double sigma) {
  if (sigma <= 0) return;
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  std::vector<float> weights(static_cast<std::size_t>(2 * radius + 1));
  double total = 0;
  for (int i = -radius; i <= radius; ++i) total += std::exp(-0.5 * i * i / (sigma * sigma));
  for (int i = -radius; i <= radius; ++i)
    weights[static_cast<std::size_t>(i + radius)] =
        static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)) / total);
  const int w = image.width, h = image.height;
  std::vector<float> tmp(image.rgb.size());
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<float>& src = pass == 0 ? image.rgb : tmp;
    std::vector<float>& dst = pass == 0 ? tmp : image.rgb;
    for (int row = 0; row < h; ++row)
      for (int col = 0; col < w; ++col)
        for (int c = 0; c < 3; ++c) {
          float sum = 0;
          for (int i = -radius; i <= radius; ++i) {
            const int x = pass == 0 ? std::clamp(col + i, 0, w - 1) : col;
            const int y = pass == 0 ? row : std::clamp(row + i, 0, h - 1);
            sum += weights[static_cast<std::size_t>(i + radius)] * src[3 * (static_cast<std::size_t>(y) * w + x) + c];
          }
          dst[3 * (static_cast<std::size_t>(row) * w + col) + c] = sum;
        }
  }
}

}  // namespace

ProceduralMaterial::ProceduralMaterial(MaterialParams params) : params_(std::move(params)) {
  VKBTF_CHECK(params_.size >= 1 && params_.size <= kMaxSize,
              "material size " << params_.size << " is out of range (1 … " << kMaxSize << " texels)");
  field_ = make_material_field(
      params_.name, params_.seed, params_.size,
      params_.lighting == GeneratorLighting::Direct ? MaterialOptics::Stress : MaterialOptics::Sample);
  VKBTF_CHECK(field_ != nullptr, "unknown material '" << params_.name << "' (expected " << joined_names() << ")");
  VKBTF_CHECK(
      std::isfinite(params_.camera_blur) && params_.camera_blur >= 0 && params_.camera_blur <= kMaxCameraBlurSigma,
      "camera blur σ " << params_.camera_blur << " is out of range (0 … " << kMaxCameraBlurSigma << " texels)");
}
ProceduralMaterial::~ProceduralMaterial() = default;
ProceduralMaterial::ProceduralMaterial(ProceduralMaterial&&) noexcept = default;
ProceduralMaterial& ProceduralMaterial::operator=(ProceduralMaterial&&) noexcept = default;

double ProceduralMaterial::max_height() const { return field_->max_height(); }

Image ProceduralMaterial::evaluate(const Direction& view, const Direction& light) const {
  VKBTF_CHECK(
      view.theta_deg >= 0 && view.theta_deg <= 90 && light.theta_deg >= 0 && light.theta_deg <= 90,
      "evaluate: direction θ must lie in [0, 90] (view " << view.theta_deg << ", light " << light.theta_deg << ")");
  // The lattice only needs the margins of these two directions; every value is computed in
  // absolute texel coordinates, so the result equals GeneratedBtf's bit for bit.
  const GeneratorLayout layout(params_.size, field_->max_height(), view.theta_deg, light.theta_deg, params_.lighting);
  const SurfaceLattice lattice = sample_lattice(*field_, layout.lattice_frame(), kThreads);
  const GenPush view_push = layout.for_view(view);
  const GenPush light_push = layout.for_light(light);
  const std::vector<GenHit> hits = cpu_hit_map(lattice, view_push, kThreads);
  const std::vector<glm::vec4> direct = cpu_direct_map(lattice, light_push, kThreads);
  std::vector<glm::vec4> indirect;
  if (layout.indirect())
    indirect = cpu_indirect_map(cpu_bounce_table(lattice, light_push, kThreads), direct, light_push, kThreads);
  Image image(params_.size, params_.size);
  cpu_shade(hits, direct, indirect, view_push, generator_direction(light), image.rgb.data());
  apply_camera_blur(image, params_.camera_blur);
  return image;
}

std::vector<float> ProceduralMaterial::height_map() const {
  const SurfaceLattice lattice = sample_lattice(*field_, glm::ivec4(0, 0, params_.size, params_.size), kThreads);
  return lattice.heights;
}

Image ProceduralMaterial::albedo_map() const {
  const SurfaceLattice lattice = sample_lattice(*field_, glm::ivec4(0, 0, params_.size, params_.size), kThreads);
  Image image(params_.size, params_.size);
  for (std::size_t i = 0; i < image.texels(); ++i)
    for (int c = 0; c < 3; ++c) image.rgb[3 * i + c] = lattice.attributes[3 * i][c];
  return image;
}

struct GeneratedBtf::Impl {
  ProceduralMaterial material;
  gpu::ComputeBackend backend;
  BtfInfo info;
  GeneratorLayout layout;
  SurfaceLattice lattice;
  std::vector<glm::vec4> bounce_table;                             // light-independent, both backends
  std::vector<std::vector<glm::vec4>> direct_maps, indirect_maps;  // CPU backend: per light, made on first use
  std::unique_ptr<GpuGenerator> gpu;

  Impl(MaterialParams params, DirectionSet views, DirectionSet lights, gpu::ComputeBackend b)
      : material(std::move(params)),
        backend(b),
        layout(material.params().size, material.max_height(), max_theta(views), max_theta(lights),
               material.params().lighting) {
    info.width = info.height = material.params().size;
    info.views = std::move(views);
    info.lights = std::move(lights);
    std::ostringstream source;
    source << "generated:" << material.params().name << " seed " << material.params().seed;
    info.source = source.str();
  }
};

GeneratedBtf::GeneratedBtf(MaterialParams params, DirectionSet views, DirectionSet lights, gpu::ComputeBackend backend,
                           gpu::Context* ctx) {
  VKBTF_CHECK(views.size() > 0 && lights.size() > 0, "generator: the view and light direction sets must not be empty");
  if (backend == gpu::ComputeBackend::Auto) backend = gpu::choose_backend(backend, ctx).backend;
  VKBTF_CHECK(backend == gpu::ComputeBackend::Cpu || ctx != nullptr, "generator: the GPU backend needs a GPU context");
  impl_ = std::make_unique<Impl>(std::move(params), std::move(views), std::move(lights), backend);
  // Every light's maps and the light-independent bounce table stay in memory for the whole BTF.
  const double shadow_bytes = impl_->layout.bytes_per_light() * double(impl_->info.lights.size()) +
                              double(impl_->layout.receiver_points()) * impl_->layout.bounce_rays() * sizeof(glm::vec4);
  VKBTF_CHECK(shadow_bytes <= double(kMaxShadowBytes),
              "generator: " << impl_->info.width << "² with " << impl_->info.lights.size() << " lights needs "
                            << shadow_bytes / double(1u << 30) << " GiB of light maps (at most "
                            << kMaxShadowBytes / (1u << 30) << " GiB); choose a smaller size");
  impl_->lattice = sample_lattice(impl_->material.field(), impl_->layout.lattice_frame(), kThreads);
  impl_->bounce_table = cpu_bounce_table(impl_->lattice, impl_->layout.base(), kThreads);
  if (backend == gpu::ComputeBackend::Gpu)
    impl_->gpu =
        std::make_unique<GpuGenerator>(*ctx, impl_->lattice, impl_->bounce_table, impl_->layout, impl_->info.lights);
}

GeneratedBtf::~GeneratedBtf() = default;

const BtfInfo& GeneratedBtf::info() const { return impl_->info; }
const ProceduralMaterial& GeneratedBtf::material() const { return impl_->material; }
gpu::ComputeBackend GeneratedBtf::backend() const { return impl_->backend; }
bool GeneratedBtf::concurrent_reads() const { return impl_->backend == gpu::ComputeBackend::Cpu; }

std::vector<Image> GeneratedBtf::read_view(std::size_t view) {
  Impl& m = *impl_;
  VKBTF_CHECK(view < m.info.views.size(),
              m.info.source << ": view " << view << " is out of range (" << m.info.views.size() << " views)");
  const double blur = m.material.params().camera_blur;
  if (m.gpu) {
    std::vector<Image> images = m.gpu->render_view(m.info.views[view]);
    for (Image& image : images) apply_camera_blur(image, blur);
    return images;
  }

  const auto& lights = m.info.lights;
  const int light_count = static_cast<int>(lights.size());
  if (m.direct_maps.empty()) {
    m.direct_maps.resize(lights.size());
    m.indirect_maps.resize(lights.size());
    parallel_for(light_count, kThreads, [&](int l) {
      const auto li = static_cast<std::size_t>(l);
      const GenPush light_push = m.layout.for_light(lights[li]);
      m.direct_maps[li] = cpu_direct_map(m.lattice, light_push, 1);
      if (m.layout.indirect()) m.indirect_maps[li] = cpu_indirect_map(m.bounce_table, m.direct_maps[li], light_push, 1);
    });
  }
  const GenPush view_push = m.layout.for_view(m.info.views[view]);
  const std::vector<GenHit> hits = cpu_hit_map(m.lattice, view_push, kThreads);
  std::vector<Image> images(lights.size());
  parallel_for(light_count, kThreads, [&](int l) {
    const auto li = static_cast<std::size_t>(l);
    images[li] = Image(m.info.width, m.info.height);
    cpu_shade(hits, m.direct_maps[li], m.indirect_maps[li], view_push, generator_direction(lights[li]),
              images[li].rgb.data());
    apply_camera_blur(images[li], blur);
  });
  return images;
}

}  // namespace vkbtf
