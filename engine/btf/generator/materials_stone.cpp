// Stochastic materials: `pebbles` (rounded stones of varied colour in low sandy grout, glossy)
// and `leather` (cellular pebble grain with creases on a slow undulation, moderately glossy).
#include <algorithm>
#include <cmath>

#include "btf/generator/materials.hpp"
#include "btf/generator/noise.hpp"

namespace vkbtf::generator {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The stones' speckle (albedo × (base + range · noise)) and glossy lobe (weight base + range ·
// hash, roughness likewise).
struct StoneOptics {
  double speckle_base, speckle_range, specular_base, specular_range, alpha_base, alpha_range;
};
constexpr StoneOptics kPolished{0.82, 0.36, 0.18, 0.1, 0.12, 0.08};  // Stress: polished stones
constexpr StoneOptics kHoned{0.3, 1.4, 0.05, 0.03, 0.28, 0.1};       // Sample: speckled, honed

class Pebbles final : public MaterialField {
 public:
  Pebbles(std::uint32_t seed, MaterialOptics optics)
      : seed_(seed), optics_(optics == MaterialOptics::Stress ? kPolished : kHoned) {}
  [[nodiscard]] double max_height() const override { return 5.0; }

  [[nodiscard]] SurfaceSample sample(double x, double y) const override {
    SurfaceSample s;
    const double grout = 0.35 + 0.35 * fractal_noise(x / 3.0, y / 3.0, 3, seed_, 10);
    s.height = grout;
    bool on_stone = false;
    std::int64_t stone_x = 0, stone_y = 0;
    const auto ix = static_cast<std::int64_t>(std::floor(x / kCell));
    const auto iy = static_cast<std::int64_t>(std::floor(y / kCell));
    for (std::int64_t cy = iy - 1; cy <= iy + 1; ++cy)
      for (std::int64_t cx = ix - 1; cx <= ix + 1; ++cx) {
        const double px = (static_cast<double>(cx) + 0.2 + 0.6 * hash01(cx, cy, seed_, 1)) * kCell;
        const double py = (static_cast<double>(cy) + 0.2 + 0.6 * hash01(cx, cy, seed_, 2)) * kCell;
        const double rx = kCell * (0.36 + 0.2 * hash01(cx, cy, seed_, 3));
        const double ry = kCell * (0.36 + 0.2 * hash01(cx, cy, seed_, 4));
        const double angle = 2 * kPi * hash01(cx, cy, seed_, 5);
        const double dx = x - px, dy = y - py;
        const double a = std::cos(angle) * dx + std::sin(angle) * dy;
        const double b = -std::sin(angle) * dx + std::cos(angle) * dy;
        const double rho2 = (a / rx) * (a / rx) + (b / ry) * (b / ry);
        if (rho2 >= 1) continue;
        const double top = 2.4 + 2.0 * hash01(cx, cy, seed_, 6);
        const double h = top * std::pow(1 - rho2, 0.6) + 0.12 * value_noise(x / 1.7, y / 1.7, seed_, 7);
        if (h > s.height) s.height = h, on_stone = true, stone_x = cx, stone_y = cy;
      }
    s.height = std::clamp(s.height, 0.0, max_height());
    if (on_stone) {
      static constexpr double kPalette[6][3] = {{0.46, 0.45, 0.43}, {0.45, 0.33, 0.22}, {0.62, 0.50, 0.32},
                                                {0.22, 0.24, 0.27}, {0.52, 0.30, 0.24}, {0.72, 0.70, 0.64}};
      const auto* c = kPalette[hash_point(stone_x, stone_y, seed_, 8) % 6];
      const double brightness = 0.8 + 0.4 * hash01(stone_x, stone_y, seed_, 9);
      const double speckle = optics_.speckle_base + optics_.speckle_range * value_noise(x / 0.9, y / 0.9, seed_, 11);
      s.albedo = glm::dvec3(c[0], c[1], c[2]) * (brightness * speckle);
      s.specular = optics_.specular_base + optics_.specular_range * hash01(stone_x, stone_y, seed_, 12);
      s.alpha_x = s.alpha_y = optics_.alpha_base + optics_.alpha_range * hash01(stone_x, stone_y, seed_, 13);
    } else {
      s.albedo = glm::dvec3(0.50, 0.45, 0.36) * (0.8 + 0.4 * value_noise(x / 1.2, y / 1.2, seed_, 14));
      s.specular = 0.01;
      s.alpha_x = s.alpha_y = 0.6;
    }
    return s;
  }

 private:
  static constexpr double kCell = 9.0;  // mean stone spacing, texels
  std::uint32_t seed_;
  StoneOptics optics_;
};

class Leather final : public MaterialField {
 public:
  // The creases' painted darkening: albedo × (floor + (1 − floor) · grain); Stress floor 0.55, Sample 0.7.
  Leather(std::uint32_t seed, MaterialOptics optics)
      : seed_(seed),
        crease_floor_(optics == MaterialOptics::Stress ? 0.55 : 0.7),
        crease_rise_(optics == MaterialOptics::Stress ? 0.45 : 0.3) {}
  [[nodiscard]] double max_height() const override { return 2.4; }

  [[nodiscard]] SurfaceSample sample(double x, double y) const override {
    SurfaceSample s;
    const CellularResult c = cellular(x / kCell, y / kCell, seed_, 20);
    const double edge = (c.f2 - c.f1) * kCell;       // ~ twice the distance to the nearest crease
    const double grain = 1 - std::exp(-edge / 1.1);  // 0 in a crease, ~1 on a grain's crown
    const double large = fractal_noise(x / 14.0, y / 14.0, 3, seed_, 21);
    const double fine = value_noise(x / 0.8, y / 0.8, seed_, 22);
    s.height = std::clamp(0.2 + 1.1 * grain + 0.8 * large + 0.12 * fine, 0.0, max_height());
    const double tone = (0.75 + 0.5 * fractal_noise(x / 6.0, y / 6.0, 2, seed_, 23)) *
                        (0.9 + 0.2 * hash01(c.cell_x, c.cell_y, seed_, 24));
    s.albedo = glm::dvec3(0.30, 0.16, 0.08) * (tone * (crease_floor_ + crease_rise_ * grain));
    s.specular = 0.10 * (0.3 + 0.7 * grain);
    s.alpha_x = s.alpha_y = 0.2;
    return s;
  }

 private:
  static constexpr double kCell = 4.5;  // mean grain size, texels
  std::uint32_t seed_;
  double crease_floor_, crease_rise_;
};
}  // namespace

std::unique_ptr<MaterialField> make_pebbles(std::uint32_t seed, MaterialOptics optics) {
  return std::make_unique<Pebbles>(seed, optics);
}
std::unique_ptr<MaterialField> make_leather(std::uint32_t seed, MaterialOptics optics) {
  return std::make_unique<Leather>(seed, optics);
}

}  // namespace vkbtf::generator
