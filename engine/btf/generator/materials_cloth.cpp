// Structured but irregular materials: `knit` (stockinette V-loops with jittered stitches, yarn of
// varying thickness and colour per course, fuzzy and diffuse) and `weave` (plain weave of wobbling,
// jittered warp and weft threads, glossy along the thread: an anisotropic lobe).
#include <algorithm>
#include <array>
#include <cmath>

#include "btf/generator/materials.hpp"
#include "btf/generator/noise.hpp"

namespace vkbtf::generator {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The knit's colours: the ground between the loops, and the yarn's painted darkening towards its
// edges and where it dips, albedo × (floor + (1 − floor) · cross-section · dip).
struct KnitTones {
  glm::dvec3 ground;
  double yarn_floor, yarn_rise;
};
constexpr KnitTones kKnitStress{{0.12, 0.03, 0.03}, 0.45, 0.55};
constexpr KnitTones kKnitSample{{0.30, 0.08, 0.06}, 0.75, 0.25};  // the ground is yarn of the loops behind

class Knit final : public MaterialField {
 public:
  Knit(std::uint32_t seed, MaterialOptics optics)
      : seed_(seed), tones_(optics == MaterialOptics::Stress ? kKnitStress : kKnitSample) {}
  [[nodiscard]] double max_height() const override { return 4.0; }

  [[nodiscard]] SurfaceSample sample(double x, double y) const override {
    const double fuzz = fractal_noise(x / 1.6, y / 1.6, 2, seed_, 30);
    SurfaceSample s;
    s.height = 0.3 + 0.15 * fuzz;
    s.albedo = tones_.ground * (0.7 + 0.6 * fuzz);
    s.specular = 0.02;
    s.alpha_x = s.alpha_y = 0.6;
    const auto ix = static_cast<std::int64_t>(std::floor(x / kWale));
    const auto iy = static_cast<std::int64_t>(std::floor(y / kCourse));
    for (std::int64_t j = iy - 1; j <= iy + 1; ++j)
      for (std::int64_t i = ix - 1; i <= ix + 1; ++i) {
        const double cx = (static_cast<double>(i) + 0.2 * (hash01(i, j, seed_, 31) - 0.5)) * kWale;
        const double cy = (static_cast<double>(j) + 0.16 * (hash01(i, j, seed_, 32) - 0.5)) * kCourse;
        const double radius = 0.25 * kWale * (0.85 + 0.3 * hash01(i, j, seed_, 33));
        const double yarn_height = 3.0 * (0.9 + 0.2 * hash01(i, j, seed_, 34));
        for (int side = -1; side <= 1; side += 2) {
          // One leg of the V: from the stitch's upper outer corner down to its centre bottom.
          const glm::dvec2 a(cx + side * 0.45 * kWale, cy + 0.62 * kCourse);
          const glm::dvec2 b(cx + side * 0.06 * kWale, cy - 0.5 * kCourse);
          const glm::dvec2 ab = b - a, ap = glm::dvec2(x, y) - a;
          const double len = std::sqrt(ab.x * ab.x + ab.y * ab.y);
          const double t = std::clamp((ap.x * ab.x + ap.y * ab.y) / (len * len), 0.0, 1.0);
          const glm::dvec2 off = ap - ab * t;
          const double d = std::sqrt(off.x * off.x + off.y * off.y);
          if (d >= radius) continue;
          const double across = (ab.x * ap.y - ab.y * ap.x) / len / radius;  // signed, in [-1, 1]
          const double cross_section = std::sqrt(1 - (d / radius) * (d / radius));
          const double along = 0.3 + 0.7 * std::sin(kPi * t);  // dips where it passes under
          const double twist = 0.9 + 0.1 * std::cos(2 * kPi * (t * len / 2.2 + 0.5 * across));
          const double h = 0.3 + 0.15 * fuzz + yarn_height * cross_section * along * twist;
          if (h <= s.height) continue;
          s.height = h;
          const double course_tone = 0.85 + 0.3 * hash01(0, j, seed_, 35);
          const double stitch_tone = 0.92 + 0.16 * hash01(i, j, seed_, 36);
          const double heather = 0.8 + 0.4 * value_noise(x * 1.3, y * 1.3, seed_, 37);
          s.albedo = glm::dvec3(0.62, 0.16, 0.12) * (course_tone * stitch_tone * heather *
                                                     (tones_.yarn_floor + tones_.yarn_rise * cross_section * along));
          s.specular = 0.04;
          s.tangent = ab;
          s.alpha_x = 0.25, s.alpha_y = 0.6;
        }
      }
    s.height = std::clamp(s.height, 0.0, max_height());
    return s;
  }

 private:
  static constexpr double kWale = 7.0;    // stitch width, texels
  static constexpr double kCourse = 6.0;  // stitch height, texels
  std::uint32_t seed_;
  KnitTones tones_;
};

// One family of parallel threads (warp: vertical, weft: horizontal) with jittered, wobbling centres.
class ThreadFamily {
 public:
  ThreadFamily(std::uint32_t seed, std::uint32_t salt) : seed_(seed), salt_(salt) {}
  // Centre of thread k (across coordinate) at position `along` on it.
  [[nodiscard]] double centre(std::int64_t k, double along) const {
    return static_cast<double>(k) * kPitch + 0.9 * (hash01(k, 0, seed_, salt_) - 0.5) +
           4.0 * (value_noise(static_cast<double>(k) / 7.0, 0.5, seed_, salt_ + 3) - 0.5) +
           1.2 * (value_noise(static_cast<double>(k) * 3.7, along / 23.0, seed_, salt_ + 1) - 0.5);
  }
  [[nodiscard]] double half_width(std::int64_t k) const {
    return kPitch * (0.40 + 0.08 * hash01(k, 1, seed_, salt_ + 2));
  }
  // The thread k with centre(k) <= across < centre(k + 1), and the fraction of the way to k + 1.
  void bracket(double across, double along, std::int64_t& k, double& frac) const {
    k = static_cast<std::int64_t>(std::floor(across / kPitch)) - 1;
    while (centre(k + 1, along) <= across) ++k;
    while (centre(k, along) > across) --k;
    const double c0 = centre(k, along), c1 = centre(k + 1, along);
    frac = (across - c0) / (c1 - c0);
  }
  static constexpr double kPitch = 6.0;  // thread spacing, texels

 private:
  std::uint32_t seed_, salt_;
};

// The weave's optics: what the gaps show, the two thread families' colours and glossy lobes.
struct WeaveOptics {
  glm::dvec3 gap, warp, weft;
  double warp_specular, weft_specular, alpha_along, alpha_across;
};
constexpr WeaveOptics kWeaveStress{{0.03, 0.03, 0.04}, {0.06, 0.10, 0.32}, {0.72, 0.64, 0.48}, 0.3, 0.3, 0.07, 0.4};
// Sample: a denim-like cloth. The gaps show the threads below; a mid indigo warp of little gloss
// (a dyed, matte yarn: its highlights on a dark base are what a few PCA components follow worst
// in sRGB); an off-white glossy weft that carries the structure's highlights; a satin-like
// rather than mirror-like lobe (docs/generator.md, "Optics").
constexpr WeaveOptics kWeaveSample{{0.40, 0.40, 0.45}, {0.22, 0.31, 0.60}, {0.97, 0.86, 0.65}, 0.08, 0.20, 0.14, 0.22};

class Weave final : public MaterialField {
 public:
  Weave(std::uint32_t seed, MaterialOptics optics)
      : seed_(seed),
        optics_(optics == MaterialOptics::Stress ? kWeaveStress : kWeaveSample),
        warp_(seed, 40),
        weft_(seed, 50) {}
  [[nodiscard]] double max_height() const override { return 3.0; }

  [[nodiscard]] SurfaceSample sample(double x, double y) const override {
    SurfaceSample s;
    s.height = 0.2;
    s.albedo = optics_.gap;
    s.specular = 0.0;
    std::int64_t wi = 0, wj = 0;
    double fi = 0, fj = 0;
    warp_.bracket(x, y, wi, fi);  // warp threads wi, wi+1 around x
    weft_.bracket(y, x, wj, fj);  // weft threads wj, wj+1 around y
    for (int warp_side = 0; warp_side < 2; ++warp_side) {
      for (int di = 0; di < 2; ++di) {
        // warp_side 0: warp thread wi + di, undulating over/under the wefts wj, wj+1;
        // warp_side 1: weft thread wj + di, undulating over/under the warps wi, wi+1.
        const bool is_warp = warp_side == 0;
        const std::int64_t k = (is_warp ? wi : wj) + di;
        const ThreadFamily& family = is_warp ? warp_ : weft_;
        const double across = is_warp ? x : y, along = is_warp ? y : x;
        const double d = across - family.centre(k, along);
        const double w = family.half_width(k);
        if (std::fabs(d) >= w) continue;
        const std::int64_t crossing = is_warp ? wj : wi;  // the crossing at frac 0 of this span
        const double frac = is_warp ? fj : fi;
        const std::int64_t i = is_warp ? k : crossing, j = is_warp ? crossing : k;
        const bool warp_over = ((i + j) & 1) == 0;
        const double sign = (warp_over == is_warp) ? 1.0 : -1.0;
        const double level = sign * std::cos(kPi * frac);
        const double profile = std::sqrt(1 - (d / w) * (d / w));
        const double fibre =
            value_noise(d * 1.5 + 11.0 * static_cast<double>(k), along / 5.0, seed_, is_warp ? 60 : 61);
        const double h = 1.25 + 0.65 * level + 0.95 * profile + 0.08 * fibre;
        if (h <= s.height) continue;
        s.height = h;
        const double tone = 0.8 + 0.4 * hash01(k, 2, seed_, is_warp ? 62 : 63);
        const glm::dvec3 base = is_warp ? optics_.warp : optics_.weft;
        s.albedo = base * (tone * (0.85 + 0.3 * fibre) * (0.8 + 0.1 * (level + 1)));
        s.specular = is_warp ? optics_.warp_specular : optics_.weft_specular;
        s.tangent = is_warp ? glm::dvec2(0, 1) : glm::dvec2(1, 0);
        s.alpha_x = optics_.alpha_along, s.alpha_y = optics_.alpha_across;
      }
    }
    s.height = std::clamp(s.height, 0.0, max_height());
    return s;
  }

 private:
  std::uint32_t seed_;
  WeaveOptics optics_;
  ThreadFamily warp_, weft_;
};
}  // namespace

std::unique_ptr<MaterialField> make_knit(std::uint32_t seed, MaterialOptics optics) {
  return std::make_unique<Knit>(seed, optics);
}
std::unique_ptr<MaterialField> make_weave(std::uint32_t seed, MaterialOptics optics) {
  return std::make_unique<Weave>(seed, optics);
}

}  // namespace vkbtf::generator
