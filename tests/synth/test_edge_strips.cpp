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
