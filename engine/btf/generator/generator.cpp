// ProceduralMaterial (fields, exact evaluation at any direction) and GeneratedBtf (the streamed
// BTF with its CPU backend; the GPU backend is in gpu_generator.cpp).
#include "btf/generator/generator.hpp"
#include "core/parallel_for.hpp"

#include <algorithm>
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
constexpr std::size_t kMaxShadowBytes = std::size_t{2} << 30;  // every light's shadow map, kept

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

ProceduralMaterial::ProceduralMaterial(MaterialParams params) : params_(std::move(params)) {
  VKBTF_CHECK(params_.size >= 1 && params_.size <= kMaxSize,
              "material size " << params_.size << " is out of range (1 … " << kMaxSize << " texels)");
  field_ = make_material_field(params_.name, params_.seed, params_.size);
  VKBTF_CHECK(field_ != nullptr, "unknown material '" << params_.name << "' (expected " << joined_names() << ")");
}
ProceduralMaterial::~ProceduralMaterial() = default;
ProceduralMaterial::ProceduralMaterial(ProceduralMaterial&&) noexcept = default;
ProceduralMaterial& ProceduralMaterial::operator=(ProceduralMaterial&&) noexcept = default;

double ProceduralMaterial::max_height() const { return field_->max_height(); }

Image ProceduralMaterial::evaluate(const Direction& view, const Direction& light) const {
  VKBTF_CHECK(view.theta_deg >= 0 && view.theta_deg <= 90 && light.theta_deg >= 0 && light.theta_deg <= 90,
              "evaluate: direction θ must lie in [0, 90] (view " << view.theta_deg << ", light " << light.theta_deg
                                                                << ")");
  // The lattice only needs the margins of these two directions; every value is computed in
  // absolute texel coordinates, so the result equals GeneratedBtf's bit for bit.
  const GeneratorLayout layout(params_.size, field_->max_height(), view.theta_deg, light.theta_deg);
  const SurfaceLattice lattice = sample_lattice(*field_, layout.lattice_frame(), kThreads);
  const GenPush view_push = layout.for_view(view);
  const std::vector<GenHit> hits = cpu_hit_map(lattice, view_push, kThreads);
  const std::vector<float> shadow = cpu_shadow_map(lattice, layout.for_light(light), kThreads);
  Image image(params_.size, params_.size);
  cpu_shade(hits, shadow, view_push, generator_direction(light), image.rgb.data());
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
  GeneratorBackend backend;
  BtfInfo info;
  GeneratorLayout layout;
  SurfaceLattice lattice;
  std::vector<std::vector<float>> shadow_maps;  // CPU backend: one per light, made on first use
  std::unique_ptr<GpuGenerator> gpu;

  Impl(MaterialParams params, DirectionSet views, DirectionSet lights, GeneratorBackend b)
      : material(std::move(params)), backend(b),
        layout(material.params().size, material.max_height(), max_theta(views), max_theta(lights)) {
    info.width = info.height = material.params().size;
    info.views = std::move(views);
    info.lights = std::move(lights);
    std::ostringstream source;
    source << "generated:" << material.params().name << " seed " << material.params().seed;
    info.source = source.str();
  }
};

GeneratedBtf::GeneratedBtf(MaterialParams params, DirectionSet views, DirectionSet lights, GeneratorBackend backend,
                           gpu::Context* ctx) {
  VKBTF_CHECK(views.size() > 0 && lights.size() > 0, "generator: the view and light direction sets must not be empty");
  VKBTF_CHECK(backend == GeneratorBackend::Cpu || ctx != nullptr, "generator: the GPU backend needs a GPU context");
  impl_ = std::make_unique<Impl>(std::move(params), std::move(views), std::move(lights), backend);
  const double shadow_bytes = double(impl_->layout.grid_points()) * double(impl_->info.lights.size()) * sizeof(float);
  VKBTF_CHECK(shadow_bytes <= double(kMaxShadowBytes),
              "generator: " << impl_->info.width << "² with " << impl_->info.lights.size() << " lights needs "
                            << shadow_bytes / double(1u << 30) << " GiB of shadow maps (at most "
                            << kMaxShadowBytes / (1u << 30) << " GiB); choose a smaller size");
  impl_->lattice = sample_lattice(impl_->material.field(), impl_->layout.lattice_frame(), kThreads);
  if (backend == GeneratorBackend::Gpu)
    impl_->gpu = std::make_unique<GpuGenerator>(*ctx, impl_->lattice, impl_->layout, impl_->info.lights);
}

GeneratedBtf::~GeneratedBtf() = default;

const BtfInfo& GeneratedBtf::info() const { return impl_->info; }
const ProceduralMaterial& GeneratedBtf::material() const { return impl_->material; }
GeneratorBackend GeneratedBtf::backend() const { return impl_->backend; }
bool GeneratedBtf::concurrent_reads() const { return impl_->backend == GeneratorBackend::Cpu; }

std::vector<Image> GeneratedBtf::read_view(std::size_t view) {
  Impl& m = *impl_;
  VKBTF_CHECK(view < m.info.views.size(), m.info.source << ": view " << view << " is out of range ("
                                                        << m.info.views.size() << " views)");
  if (m.gpu) return m.gpu->render_view(m.info.views[view]);

  const auto& lights = m.info.lights;
  const int light_count = static_cast<int>(lights.size());
  if (m.shadow_maps.empty()) {
    m.shadow_maps.resize(lights.size());
    parallel_for(light_count, kThreads, [&](int l) {
      m.shadow_maps[static_cast<std::size_t>(l)] = cpu_shadow_map(m.lattice, m.layout.for_light(lights[l]), 1);
    });
  }
  const GenPush view_push = m.layout.for_view(m.info.views[view]);
  const std::vector<GenHit> hits = cpu_hit_map(m.lattice, view_push, kThreads);
  std::vector<Image> images(lights.size());
  parallel_for(light_count, kThreads, [&](int l) {
    const auto li = static_cast<std::size_t>(l);
    images[li] = Image(m.info.width, m.info.height);
    cpu_shade(hits, m.shadow_maps[li], view_push, generator_direction(lights[li]), images[li].rgb.data());
  });
  return images;
}

}  // namespace vkbtf
