// The four generator materials: validation of parameters, value ranges, determinism, that no
// exemplar tiles by itself, and that the materials differ clearly.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>

#include "btf/generator/generator.hpp"
#include "btf/generator/materials.hpp"
#include "core/error.hpp"
#include "generator/generator_test_util.hpp"

using namespace vkbtf;

TEST_CASE("generator: material names and parameter validation", "[generator]") {
  REQUIRE(generator_material_names() == std::vector<std::string>{"knit", "leather", "pebbles", "weave"});
  try {
    ProceduralMaterial bad({"velvet", 1, 16});
    FAIL("an unknown material was accepted");
  } catch (const Error& e) {
    const std::string what = e.what();
    CHECK(what.find("velvet") != std::string::npos);
    for (const auto& name : generator_material_names()) CHECK(what.find(name) != std::string::npos);
  }
  CHECK_THROWS_AS(ProceduralMaterial({"knit", 1, 0}), Error);
  CHECK_THROWS_AS(ProceduralMaterial({"knit", 1, 5000}), Error);
  CHECK_THROWS_AS(GeneratedBtf({"knit", 1, 8}, DirectionSet("none", {}), test13(), gpu::ComputeBackend::Cpu), Error);
  CHECK_THROWS_AS(GeneratedBtf({"knit", 1, 8}, test13(), test13(), gpu::ComputeBackend::Gpu, nullptr), Error);
  // 4096² under 81 lights would keep ~5.4 GiB of shadow maps: refused before anything is built.
  CHECK_THROWS_AS(GeneratedBtf({"knit", 1, 4096}, bonn81(), bonn81(), gpu::ComputeBackend::Cpu), Error);
  GeneratedBtf btf({"knit", 1, 8}, test13(), test13(), gpu::ComputeBackend::Cpu);
  CHECK_THROWS_AS(btf.read_view(13), Error);
}

TEST_CASE("generator: heights stay in [0, max_height] with relief, values are finite and non-negative", "[generator]") {
  for (const auto& name : generator_material_names()) {
    INFO(name);
    const ProceduralMaterial m({name, 3, 32});
    const auto h = m.height_map();
    const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
    CHECK(*lo >= 0.0f);
    CHECK(*hi <= m.max_height());
    CHECK(*hi - *lo > 1.0f);  // at least a texel of relief
    for (const auto& [view, light] :
         std::vector<std::pair<Direction, Direction>>{{{0, 0}, {0, 0}}, {{90, 10}, {45, 200}}, {{30, 60}, {90, 300}}}) {
      const Image im = m.evaluate(view, light);
      for (float v : im.rgb) {
        REQUIRE(std::isfinite(v));
        REQUIRE(v >= 0.0f);
      }
    }
  }
}

TEST_CASE("generator: the same seed gives bit-identical images, another seed different ones", "[generator]") {
  for (const auto& name : generator_material_names()) {
    INFO(name);
    const Direction view{30, 60}, light{60, 210};
    const Image a = ProceduralMaterial({name, 7, 24}).evaluate(view, light);
    const Image b = ProceduralMaterial({name, 7, 24}).evaluate(view, light);
    const Image c = ProceduralMaterial({name, 8, 24}).evaluate(view, light);
    CHECK(vkbtf::test::bit_identical(a, b));
    double mean = 0;
    for (float v : a.rgb) mean += v;
    mean /= double(a.rgb.size());
    CHECK(vkbtf::test::mean_abs_difference(a, c) > 0.2 * mean);
  }
}

namespace {
struct Character {
  double log_red_green, log_blue_green;  // chromaticity of the mean colour
  double contrast;                       // std / mean of luminance
  double self_similarity;                // max correlation with itself under shifts of 3 … 24 texels
};

Character character_of(const Image& im) {
  const auto y = vkbtf::test::luminance(im);
  double rgb[3] = {0, 0, 0};
  for (std::size_t i = 0; i < im.texels(); ++i)
    for (int c = 0; c < 3; ++c) rgb[c] += im.rgb[3 * i + c];
  double mean = 0, var = 0;
  for (double v : y) mean += v / double(y.size());
  for (double v : y) var += (v - mean) * (v - mean) / double(y.size());
  return {std::log(rgb[0] / rgb[1]), std::log(rgb[2] / rgb[1]), std::sqrt(var) / mean,
          vkbtf::test::max_shifted_correlation(y, im.width, im.height, 3, 24)};
}
}  // namespace

TEST_CASE("generator: no exemplar tiles by itself, and the materials differ clearly", "[generator]") {
  const int n = 64;
  std::vector<Character> characters;
  for (const auto& name : generator_material_names()) {
    INFO(name);
    const Image im = ProceduralMaterial({name, 1, n}).evaluate({0, 0}, {45, 30});
    characters.push_back(character_of(im));
    // A periodic field would correlate ~1 with itself shifted by its period. The stochastic
    // materials barely correlate at all; knit and weave are structured (loops, threads) but
    // jittered, so their best shift stays well below 1.
    const bool structured = name == "knit" || name == "weave";
    CHECK(characters.back().self_similarity < (structured ? 0.85 : 0.4));

    // The measure does see a period: the image's 12×12 corner repeated scores ~1.
    Image tiled(n, n);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int c = 0; c < 3; ++c) tiled.at(x, y)[c] = im.at(x % 12, y % 12)[c];
    const auto ty = vkbtf::test::luminance(tiled);
    CHECK(vkbtf::test::max_shifted_correlation(ty, n, n, 3, 24) > 0.99);
  }
  // Every pair differs by more than 0.2 in at least one of colour, contrast and structure.
  for (std::size_t a = 0; a < characters.size(); ++a)
    for (std::size_t b = a + 1; b < characters.size(); ++b) {
      const Character &p = characters[a], &q = characters[b];
      const double distance =
          std::max({std::fabs(p.log_red_green - q.log_red_green), std::fabs(p.log_blue_green - q.log_blue_green),
                    std::fabs(p.contrast - q.contrast), std::fabs(p.self_similarity - q.self_similarity)});
      INFO(generator_material_names()[a] << " vs " << generator_material_names()[b] << ": " << distance);
      CHECK(distance > 0.2);
    }
}
