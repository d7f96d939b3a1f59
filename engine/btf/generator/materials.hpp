// The procedural material fields: height (texel units), albedo and BRDF parameters as functions
// of a position on the whole plane, seeded and non-periodic. Plane coordinates are texels with
// +x = image right and +y = image up (docs/design.md §2); texel (col, row) has its centre at
// (col + 0.5, -(row + 0.5)).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vkbtf::generator {

// What the shading model needs at one point of the surface.
struct SurfaceSample {
  double height = 0;                    // in [0, max_height()], texel units
  glm::dvec3 albedo{0.5};               // diffuse albedo, linear RGB
  double specular = 0;                  // weight of the glossy (Ward) lobe, white
  glm::dvec2 tangent{1, 0};             // lobe's first axis in the plane (x right, y up); need not be unit
  double alpha_x = 0.3, alpha_y = 0.3;  // lobe roughness along the tangent and across it
};

// The constants a material is made with (docs/generator.md, "Optics"). `Sample`, the default: the
// material as a measured sample of it looks (moderate, broad highlights; no darkening painted into
// its crevices, which its own shadows and bounce light give; gaps that show threads below, not a
// black void). `Stress`: the first constants (sharp, strong highlights, darkening painted into the
// crevices, near-black gaps), which the direct lighting model keeps bit for bit.
enum class MaterialOptics { Sample, Stress };

class MaterialField {
 public:
  virtual ~MaterialField() = default;
  // An upper bound of height() over the whole plane (heights are never below 0).
  [[nodiscard]] virtual double max_height() const = 0;
  [[nodiscard]] virtual SurfaceSample sample(double x, double y) const = 0;
  [[nodiscard]] virtual double height(double x, double y) const { return sample(x, y).height; }
};

// The materials of `vkbtf generate`, in the order the CLI lists them.
[[nodiscard]] const std::vector<std::string>& public_material_names();
// Materials for tests only (not listed by the CLI): "bump" (one spherical cap, glossy, centred in
// the image), "step" and "tall_step" (a plateau of height 2 or 4 left of the image's centre
// column, noise albedo).
[[nodiscard]] const std::vector<std::string>& test_material_names();

// nullptr when the name is unknown. `size` matters only to the test materials (they centre on it),
// `optics` only to the public ones.
[[nodiscard]] std::unique_ptr<MaterialField> make_material_field(const std::string& name, std::uint32_t seed, int size,
                                                                 MaterialOptics optics = MaterialOptics::Sample);

// The individual materials (materials_*.cpp).
std::unique_ptr<MaterialField> make_knit(std::uint32_t seed, MaterialOptics optics);
std::unique_ptr<MaterialField> make_weave(std::uint32_t seed, MaterialOptics optics);
std::unique_ptr<MaterialField> make_leather(std::uint32_t seed, MaterialOptics optics);
std::unique_ptr<MaterialField> make_pebbles(std::uint32_t seed, MaterialOptics optics);
std::unique_ptr<MaterialField> make_bump(int size);
std::unique_ptr<MaterialField> make_step(std::uint32_t seed, int size, double height);

}  // namespace vkbtf::generator
