// The material registry, and the materials that exist for tests: `bump` (a glossy spherical cap
// centred in the image, for orientation and highlight tests), `step` and `tall_step` (a plateau of
// height 2 or 4 with a noise albedo, for cast-shadow, penumbra and parallax tests). None is listed
// for the command line.
#include <algorithm>
#include <cmath>

#include "btf/generator/materials.hpp"
#include "btf/generator/noise.hpp"

namespace vkbtf::generator {

namespace {

// Spherical cap of height 3 and base radius max(4, size/4) texels on flat ground.
class Bump final : public MaterialField {
 public:
  explicit Bump(int size)
      : cx_(size / 2.0),
        cy_(-size / 2.0),
        base_radius_(std::max(4.0, size / 4.0)),
        sphere_radius_((base_radius_ * base_radius_ + kTop * kTop) / (2 * kTop)) {}
  [[nodiscard]] double max_height() const override { return kTop; }
  [[nodiscard]] SurfaceSample sample(double x, double y) const override {
    SurfaceSample s;
    s.height = height(x, y);
    s.albedo = glm::dvec3(0.3);
    s.specular = 1.0;
    s.alpha_x = s.alpha_y = 0.08;
    return s;
  }
  [[nodiscard]] double height(double x, double y) const override {
    const double r2 = (x - cx_) * (x - cx_) + (y - cy_) * (y - cy_);
    if (r2 >= base_radius_ * base_radius_) return 0.0;
    return std::clamp(std::sqrt(sphere_radius_ * sphere_radius_ - r2) - (sphere_radius_ - kTop), 0.0, kTop);
  }

 private:
  static constexpr double kTop = 3.0;
  double cx_, cy_, base_radius_, sphere_radius_;
};

// Height `top` left of the image's centre line x = size/2, 0 right of it, with a one-texel ramp;
// a diffuse noise albedo so displacements can be measured.
class Step final : public MaterialField {
 public:
  Step(std::uint32_t seed, int size, double top) : top_(top), seed_(seed), edge_(size / 2.0) {}
  [[nodiscard]] double max_height() const override { return top_; }
  [[nodiscard]] SurfaceSample sample(double x, double y) const override {
    SurfaceSample s;
    s.height = height(x, y);
    s.albedo = glm::dvec3(0.1 + 0.8 * value_noise(x / 2.5, y / 2.5, seed_, 70));
    s.specular = 0.0;
    return s;
  }
  [[nodiscard]] double height(double x, double) const override { return top_ * std::clamp(edge_ - x + 0.5, 0.0, 1.0); }

 private:
  double top_;
  std::uint32_t seed_;
  double edge_;
};

}  // namespace

std::unique_ptr<MaterialField> make_bump(int size) { return std::make_unique<Bump>(size); }
std::unique_ptr<MaterialField> make_step(std::uint32_t seed, int size, double height) {
  return std::make_unique<Step>(seed, size, height);
}

const std::vector<std::string>& public_material_names() {
  static const std::vector<std::string> names = {"knit", "leather", "pebbles", "weave"};
  return names;
}

const std::vector<std::string>& test_material_names() {
  static const std::vector<std::string> names = {"bump", "step", "tall_step"};
  return names;
}

std::unique_ptr<MaterialField> make_material_field(const std::string& name, std::uint32_t seed, int size,
                                                   MaterialOptics optics) {
  if (name == "knit") return make_knit(seed, optics);
  if (name == "leather") return make_leather(seed, optics);
  if (name == "pebbles") return make_pebbles(seed, optics);
  if (name == "weave") return make_weave(seed, optics);
  if (name == "bump") return make_bump(size);
  if (name == "step") return make_step(seed, size, 2.0);
  if (name == "tall_step") return make_step(seed, size, 4.0);
  return nullptr;
}

}  // namespace vkbtf::generator
