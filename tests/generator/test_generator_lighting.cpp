// The two lighting models of the generator: the measured one (a lamp disc with penumbrae that
// widen with the occluder's height, one diffuse bounce, a dim surround) lights every shadow and
// keeps each material's structure; the direct one (a point lamp, no indirect light) keeps today's
// hard black shadows; the bounce is a convex combination of what a point's rays see.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "btf/generator/generator.hpp"
#include "btf/generator/layout.hpp"
#include "btf/generator/realism.hpp"
#include "core/error.hpp"
#include "generator_test_util.hpp"

using namespace vkbtf;
using namespace vkbtf::generator;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The bonn81 lights at θ 60°–75° (the near-black figure's range).
DirectionSet grazing_lights() {
  std::vector<Direction> dirs;
  for (const auto& d : bonn81())
    if (NearBlackStats::counts(d)) dirs.push_back(d);
  return DirectionSet("bonn81 θ 60–75", dirs);
}

// Mean magnitude of the luminance gradient (central differences) over the image's interior.
double mean_gradient(const Image& im) {
  const std::vector<double> y = test::luminance(im);
  const int w = im.width, h = im.height;
  double s = 0;
  int n = 0;
  for (int r = 1; r + 1 < h; ++r)
    for (int c = 1; c + 1 < w; ++c) {
      const double gx = 0.5 * (y[std::size_t(r) * w + c + 1] - y[std::size_t(r) * w + c - 1]);
      const double gy = 0.5 * (y[std::size_t(r + 1) * w + c] - y[std::size_t(r - 1) * w + c]);
      s += std::hypot(gx, gy), ++n;
    }
  return s / n;
}

// The light's visibility along row `row` of the direct grid of a step material (light from the
// left at θ), from column `from` to the grid's end: the lamp model's own shadow map.
std::vector<float> step_visibility_row(const std::string& name, double theta, GeneratorLighting lighting, int row) {
  const ProceduralMaterial m({name, 3, 48});
  const GeneratorLayout layout(48, m.max_height(), 0.0, theta, lighting);
  const SurfaceLattice lattice = sample_lattice(m.field(), layout.lattice_frame(), 2);
  const std::vector<glm::vec4> direct = cpu_direct_map(lattice, layout.for_light({theta, 180}), 2);
  const glm::ivec4 g = layout.grid_frame();
  std::vector<float> vis;
  for (int col = 0; col < g.z; ++col) vis.push_back(direct[std::size_t(row - g.y) * g.z + col].w);
  return vis;
}

// The width of a shadow edge in texels: Σ 4·v·(1 − v) over the row (each fully partial texel counts one).
double edge_width(const std::vector<float>& vis) {
  double w = 0;
  for (const float v : vis) w += 4.0 * v * (1.0 - v);
  return w;
}
}  // namespace

TEST_CASE("generator lighting: names parse, anything else is refused by name", "[generator]") {
  CHECK(lighting_by_name("measured") == GeneratorLighting::Measured);
  CHECK(lighting_by_name("direct") == GeneratorLighting::Direct);
  CHECK(std::string(lighting_name(GeneratorLighting::Direct)) == "direct");
  CHECK(MaterialParams{}.lighting == GeneratorLighting::Measured);
  try {
    (void)lighting_by_name("ambient");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("ambient") && Catch::Contains("measured") && Catch::Contains("direct"));
  }
  CHECK_THROWS_AS(ProceduralMaterial({"knit", 1, 8, GeneratorLighting::Measured, 0.8}), Error);
  CHECK_THROWS_AS(ProceduralMaterial({"knit", 1, 8, GeneratorLighting::Measured, -0.1}), Error);
  CHECK_THROWS_AS(ProceduralMaterial({"knit", 1, 8, GeneratorLighting::Measured, std::nan("")}), Error);
}

TEST_CASE("generator lighting: direct keeps pitch-black umbrae, measured lights them", "[generator]") {
  const Image albedo = ProceduralMaterial({"step", 5, 48}).albedo_map();
  const Image direct = ProceduralMaterial({"step", 5, 48, GeneratorLighting::Direct}).evaluate({0, 0}, {75, 180});
  const Image measured = ProceduralMaterial({"step", 5, 48}).evaluate({0, 0}, {75, 180});
  const double cos_theta = std::cos(75 * kPi / 180);
  // Light from the left: the ground right of the plateau (last full-height centre 23.5) up to
  // 23.5 + h·tanθ − 1.5 = 29.5 is in the umbra.
  for (int row = 0; row < 48; ++row)
    for (int col = 25; col <= 28; ++col) {
      REQUIRE(direct.at(col, row)[0] == 0.0f);
      const double lit = albedo.at(col, row)[0] * cos_theta / kPi;
      REQUIRE(measured.at(col, row)[0] > 0.02 * lit);  // the surround and the lit plateau light it
      REQUIRE(measured.at(col, row)[0] < 0.5 * lit);   // still a shadow
    }
}

TEST_CASE("generator lighting: a flat unoccluded plane gets only the surround from the bounce", "[generator]") {
  // The corners of the 32² bump image are ≥ 14 texels from the cap, beyond every bounce ray's reach.
  for (const Direction light : {Direction{0, 0}, Direction{40, 135}}) {
    const Image direct = ProceduralMaterial({"bump", 1, 32, GeneratorLighting::Direct}).evaluate({0, 0}, light);
    const Image measured = ProceduralMaterial({"bump", 1, 32}).evaluate({0, 0}, light);
    const double surround = 0.3 * kSurroundIrradiance / kPi;  // albedo 0.3
    for (const auto& [col, row] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 1}, std::pair{2, 2}}) {
      CHECK(measured.at(col, row)[1] - direct.at(col, row)[1] == Approx(surround).epsilon(1e-4));
    }
    if (light.theta_deg == 0) CHECK(measured.at(0, 0)[1] / direct.at(0, 0)[1] - 1 <= 0.05);  // ≤ 5 % of direct
  }
}

TEST_CASE("generator lighting: indirect irradiance is a convex mix of what the rays see", "[generator]") {
  for (const auto& name : generator_material_names()) {
    INFO(name);
    const ProceduralMaterial m({name, 4, 32});
    const GeneratorLayout layout(32, m.max_height(), 0.0, 75.0, GeneratorLighting::Measured);
    const SurfaceLattice lattice = sample_lattice(m.field(), layout.lattice_frame(), 2);
    float max_albedo = 0;
    for (std::size_t i = 0; i < lattice.heights.size(); ++i)
      for (int c = 0; c < 3; ++c) max_albedo = std::max(max_albedo, lattice.attributes[3 * i][c]);
    const std::vector<glm::vec4> table = cpu_bounce_table(lattice, layout.base(), 2);
    REQUIRE(table.size() == layout.receiver_points() * std::size_t(kBounceRays));
    std::size_t hits = 0;
    for (const auto& ray : table) hits += ray.z > 0.5f;
    CHECK(hits > table.size() / 50);  // relief is seen
    CHECK(hits < table.size());       // and sky
    for (const Direction light : {Direction{0, 0}, Direction{75, 30}}) {
      const GenPush push = layout.for_light(light);
      const auto direct = cpu_direct_map(lattice, push, 2);
      const auto indirect = cpu_indirect_map(table, direct, push, 2);
      for (const auto& e : indirect) {
        REQUIRE(e.w >= 0.0f);
        REQUIRE(e.w <= 1.0f);
        for (int c = 0; c < 3; ++c) {
          REQUIRE(e[c] >= kSurroundIrradiance * e.w * (1 - 1e-5f));
          REQUIRE(e[c] <= (1 - e.w) * max_albedo + kSurroundIrradiance * e.w + 1e-5f);
        }
      }
    }
  }
}

TEST_CASE("generator lighting: penumbrae widen with the occluder's height", "[generator]") {
  // Light from the left at θ = 75 over a plateau of height 2 (step) and 4 (tall_step): the edge
  // of the shadow on the ground lies twice as far from the occluder for the tall one, so its
  // penumbra is twice as wide; the point lamp of the direct model gives one width for both.
  const double theta = 75;
  const double low = edge_width(step_visibility_row("step", theta, GeneratorLighting::Measured, 10));
  const double high = edge_width(step_visibility_row("tall_step", theta, GeneratorLighting::Measured, 10));
  INFO("penumbra width: step " << low << ", tall step " << high);
  // Theory (the ramp of the step's edge aside): ≈ 0.77 and 1.57 texels.
  CHECK(low > 0.5);
  CHECK(high / low > 1.4);
  CHECK(high - low > 0.4);
  // The point lamp's edge is sharper than a texel at either height.
  const double point_low = edge_width(step_visibility_row("step", theta, GeneratorLighting::Direct, 10));
  const double point_high = edge_width(step_visibility_row("tall_step", theta, GeneratorLighting::Direct, 10));
  INFO("point lamp: step " << point_low << ", tall step " << point_high);
  CHECK(point_low < 0.6);
  CHECK(point_high < 0.6);
}

namespace {
struct NearBlack {
  NearBlackStats measured, direct;
};
// Near-black shares of a material at 64², view 0°, the bonn81 lights at θ 60°–75°, both models.
NearBlack near_black_at_grazing_lights(const std::string& name) {
  const DirectionSet lights = grazing_lights();
  REQUIRE(lights.size() == 44);
  NearBlack nb;
  GeneratedBtf m({name, 1, 64}, DirectionSet("top", {{0, 0}}), lights, gpu::ComputeBackend::Cpu);
  GeneratedBtf d({name, 1, 64, GeneratorLighting::Direct}, DirectionSet("top", {{0, 0}}), lights,
                 gpu::ComputeBackend::Cpu);
  for (const Image& im : m.read_view(0)) nb.measured.add(im);
  for (const Image& im : d.read_view(0)) nb.direct.add(im);
  return nb;
}
}  // namespace

TEST_CASE("generator lighting: measured light leaves a fraction of the direct model's near-black texels",
          "[generator]") {
  for (const auto& name : generator_material_names()) {
    INFO(name);
    const NearBlack nb = near_black_at_grazing_lights(name);
    INFO("near-black share: measured mean " << nb.measured.mean() << " max " << nb.measured.max() << ", direct mean "
                                            << nb.direct.mean() << " max " << nb.direct.max());
    CHECK(nb.direct.mean() > 0.15);  // the pitch-black shadows of a point lamp, on the stress optics
    CHECK(nb.measured.mean() < nb.direct.mean() / 6.0);
    // The target: at most 5 % of the texels near black in every image.
    CHECK(nb.measured.max() <= 0.05);
  }
}

TEST_CASE("generator lighting: the materials keep their structure under a light at the normal", "[generator]") {
  for (const auto& name : generator_material_names()) {
    INFO(name);
    const Image measured = ProceduralMaterial({name, 1, 64}).evaluate({0, 0}, {0, 0});
    const Image direct = ProceduralMaterial({name, 1, 64, GeneratorLighting::Direct}).evaluate({0, 0}, {0, 0});
    const double ratio = mean_gradient(measured) / mean_gradient(direct);
    WARN(name << " mean gradient measured / direct " << ratio);
    // The weave's gradient under a normal light is mostly its thread highlights (k_s 0.3, α 0.07 ×
    // 0.4 on both families in the stress optics); the sample optics keep them on the glossy weft
    // only, at 0.20 and α 0.14 × 0.22 (docs/generator.md, "Optics"), which keeps 0.79 of it.
    CHECK(ratio >= 0.75);
    CHECK(ratio <= 1.25);
  }
}

TEST_CASE("generator lighting: the camera blur is a normalised Gaussian of the unblurred image", "[generator]") {
  const ProceduralMaterial sharp({"leather", 2, 24});
  const ProceduralMaterial blurred({"leather", 2, 24, GeneratorLighting::Measured, 0.6});
  const Image a = sharp.evaluate({30, 60}, {45, 200}), b = blurred.evaluate({30, 60}, {45, 200});
  double sum_a = 0, sum_b = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum_a += a.rgb[i], sum_b += b.rgb[i];
  CHECK(sum_b == Approx(sum_a).epsilon(0.02));  // edge clamping moves a little energy
  CHECK(mean_gradient(b) < 0.8 * mean_gradient(a));
  // An interior texel: the separable weights of σ = 0.6 (radius 2) applied by hand.
  double w[5], total = 0;
  for (int i = -2; i <= 2; ++i) total += w[i + 2] = std::exp(-0.5 * i * i / 0.36);
  double want = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) want += w[dx + 2] * w[dy + 2] / (total * total) * a.at(10 + dx, 12 + dy)[0];
  CHECK(b.at(10, 12)[0] == Approx(want).epsilon(1e-5));
}
