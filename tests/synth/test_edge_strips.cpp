// Representative diamonds: the edge-strip gradient of a candidate set against a direct sum, and
// a filtered search scores only admitted sets (or the plain stream when none is admitted).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "synth/edge_strips.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

namespace {

// Noise whose amplitude grows to the right: strips on the left are smooth, on the right busy.
FeatureImage ramp_noise(int size, int dims, unsigned seed) {
  FeatureImage f{size, size, dims, std::vector<float>(static_cast<std::size_t>(size) * size * dims)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int d = 0; d < dims; ++d)
        f.values[(static_cast<std::size_t>(y) * size + x) * dims + d] = 1.0f + (0.05f + x / float(size)) * uni(rng);
  return f;
}

double gradient(const FeatureImage& f, int x, int y) {
  double s = 0;
  for (int d = 0; d < f.dims; ++d) {
    const double gx = f.at(x + 1, y)[d] - f.at(x, y)[d], gy = f.at(x, y + 1)[d] - f.at(x, y)[d];
    s += gx * gx + gy * gy;
  }
  return std::sqrt(s);
}

}  // namespace

TEST_CASE("synth edge strips: the strip gradient of a set equals a direct sum over its four strips", "[synth]") {
  const int size = 64, T = 16;
  const FeatureImage f = ramp_noise(size, 3, 2);
  const TileGeometry g(T, 2, size, size);
  const EdgeStripFilter filter(f, g, 0.05);
  double all = 0;
  for (int y = 0; y + 1 < size; ++y)
    for (int x = 0; x + 1 < size; ++x) all += gradient(f, x, y);
  const double mean = all / ((size - 1.0) * (size - 1.0));
  for (int i = 0; i < 5; ++i) {
    const CandidateSet c = draw_candidate(g, 4, i);
    double sum = 0, n = 0;
    for (const Texel& h : c.horizontal)
      for (int y = h.y - 2; y < h.y + 2; ++y)
        for (int x = h.x - T / 2; x < h.x + T / 2; ++x)
          if (x < size - 1 && y < size - 1) sum += gradient(f, x, y), ++n;
    for (const Texel& v : c.vertical)
      for (int y = v.y - T / 2; y < v.y + T / 2; ++y)
        for (int x = v.x - 2; x < v.x + 2; ++x)
          if (x < size - 1 && y < size - 1) sum += gradient(f, x, y), ++n;
    CHECK(filter.relative_strip_gradient(c) == Approx(sum / n / mean).epsilon(1e-9));
    CHECK(filter.admits(c) == (std::abs(sum / n / mean - 1) <= 0.05));
  }
  CHECK_THROWS_WITH(EdgeStripFilter(f, g, 0.0), Catch::Contains("must be greater than 0"));
}

TEST_CASE("synth edge strips: a filtered search scores only admitted sets", "[synth]") {
  const int size = 64;
  const FeatureImage f = ramp_noise(size, 3, 5);
  const TileGeometry g(16, 2, size, size);
  CpuOverlapScorer scorer(f, g, 1);
  const EdgeStripFilter filter(f, g, 0.05);
  const SearchResult r = search_diamonds(g, scorer, {0.1, 12, 6}, &filter);
  CHECK(r.tries == 12);
  CHECK(r.drawn > 12);  // the ramp makes many sets unrepresentative
  CHECK(filter.admits(r.diamonds));
  CHECK(r.diamonds == draw_candidate(g, 6, r.kept_index));
  // An impossible tolerance admits nothing: the plain stream is scored instead.
  const EdgeStripFilter none(f, g, 1e-12);
  const SearchResult plain = search_diamonds(g, scorer, {0.1, 12, 6}, &none);
  const SearchResult unfiltered = search_diamonds(g, scorer, {0.1, 12, 6});
  CHECK(plain.tries == 12);
  CHECK(plain.drawn == 12);
  CHECK(plain.diamonds == unfiltered.diamonds);
}

TEST_CASE("synth edge strips: direction images are held to their own mean gradient at every pair", "[synth]") {
  const int size = 64, T = 16;
  const FeatureImage a = ramp_noise(size, 3, 2), b = ramp_noise(size, 3, 9);
  const TileGeometry g(T, 2, size, size);
  // A 3-channel feature image read as an RGB image has the same gradient, so each image's own
  // relative strip gradient is that of a filter built on it.
  const EdgeStripFilter on_a(a, g, 1.0), on_b(b, g, 1.0);
  EdgeStripFilter filter(a, g, 10.0);
  // Scaling an image does not change its relative strip gradient.
  std::vector<float> b_twice(b.values.size());
  for (std::size_t i = 0; i < b_twice.size(); ++i) b_twice[i] = 2.0f * b.values[i];
  filter.add_direction_images({ImageView{size, size, 3, a.values}, ImageView{size, size, 3, b_twice}}, 0.08);
  int admitted = 0, refused = 0;
  for (int i = 0; i < 40; ++i) {
    const CandidateSet c = draw_candidate(g, 4, i);
    const double worst =
        std::max(std::abs(on_a.relative_strip_gradient(c) - 1), std::abs(on_b.relative_strip_gradient(c) - 1));
    CHECK(filter.worst_direction_deviation(c) == Approx(worst).epsilon(1e-6));
    CHECK(filter.admits(c) == (worst <= 0.08));
    (worst <= 0.08 ? admitted : refused) += 1;
  }
  CHECK(admitted > 0);
  CHECK(refused > 0);
  CHECK(EdgeStripFilter(a, g, 1.0).worst_direction_deviation(draw_candidate(g, 4, 0)) == 0);
  CHECK_THROWS_WITH(
      filter.add_direction_images(
          {ImageView{size / 2, size / 2, 3, std::span<const float>(a.values).first(size * size * 3 / 4)}}, 0.1),
      Catch::Contains("does not match"));
}
