// Quality measures on constructed images with known answers, and an end-to-end tiling of a
// smooth stochastic exemplar through the whole CPU synthesis.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "synth/quality.hpp"
#include "synth/synthesis_pictures.hpp"
#include "synth/tile_set.hpp"
#include "synth/tiling.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

TEST_CASE("synth quality: boundary-gradient ratio of a ramp with a step", "[synth]") {
  const int W = 20, H = 6;
  std::vector<float> ramp(W * H), step(W * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      ramp[y * W + x] = 0.5f * x;
      step[y * W + x] = 0.5f * x + (x >= 10 ? 3.0f : 0.0f);
    }
  const auto mask = tile_edge_mask(W, H, 10, 2);  // columns 8..11, no interior row edge
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) CHECK(mask[y * W + x] == (x >= 8 && x <= 11));
  CHECK(boundary_gradient_ratio({W, H, 1, ramp}, mask) == Approx(1.0).epsilon(1e-12));
  // Gradient 3.5 on column 9, 0.5 elsewhere: (0.5 + 3.5 + 0.5 + 0.5) / 4 over 0.5.
  CHECK(boundary_gradient_ratio({W, H, 1, step}, mask) == Approx(2.5).epsilon(1e-12));
  CHECK(gradient_magnitude({W, H, 1, step}, 9, 0) == Approx(3.5));
  const std::vector<unsigned char> all(W * H, 1);
  CHECK_THROWS_WITH(boundary_gradient_ratio({W, H, 1, ramp}, all), Catch::Contains("leaves 0"));
  // Where the ratio is undefined the _if_defined form says why instead of throwing.
  std::string why;
  CHECK(boundary_gradient_ratio_if_defined({W, H, 1, step}, mask, why) == Approx(2.5).epsilon(1e-12));
  CHECK(why.empty());
  CHECK_FALSE(boundary_gradient_ratio_if_defined({W, H, 1, ramp}, all, why).has_value());
  CHECK(why == "the mask covers " + std::to_string((W - 1) * (H - 1)) + " and leaves 0 texels with a gradient");
  const std::vector<unsigned char> none(W * H, 0);
  CHECK_FALSE(boundary_gradient_ratio_if_defined({W, H, 1, ramp}, none, why).has_value());
  CHECK(why.find("covers 0 and leaves") != std::string::npos);
  const std::vector<float> flat_outside = [&] {
    std::vector<float> v(W * H, 1.0f);
    for (int y = 0; y < H; ++y) v[y * W + 9] = 2.0f;  // a gradient only inside the mask
    return v;
  }();
  CHECK_FALSE(boundary_gradient_ratio_if_defined({W, H, 1, flat_outside}, mask, why).has_value());
  CHECK(why == "the texels outside the mask have no gradient");
  CHECK_THROWS_WITH(boundary_gradient_ratio({W, H, 1, flat_outside}, mask), Catch::Contains("no gradient"));
  const auto rows = tile_edge_mask(8, 12, 4, 1);  // column edge at 4, row edges at 4 and 8
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 8; ++x) CHECK(rows[y * 8 + x] == (x == 3 || x == 4 || y == 3 || y == 4 || y == 7 || y == 8));
}

TEST_CASE("synth quality: dilation is a Chebyshev ball", "[synth]") {
  std::vector<unsigned char> mask(9 * 7, 0);
  mask[3 * 9 + 4] = 1;
  const auto d = dilate(mask, 9, 7, 2);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) CHECK(d[y * 9 + x] == (std::abs(x - 4) <= 2 && std::abs(y - 3) <= 2));
  mask.assign(mask.size(), 0);
  mask[0] = 1;
  const auto corner = dilate(mask, 9, 7, 1);
  CHECK(std::count(corner.begin(), corner.end(), 1) == 4);
}

TEST_CASE("synth quality: autocorrelation of periodic, alternating and noise images", "[synth]") {
  const int T = 8, W = 40, H = 32;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  std::vector<float> tile(T * T * 3);
  for (auto& v : tile) v = uni(rng);
  std::vector<float> repeated(W * H * 3), alternating(W * H), noise(W * H * 3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      for (int c = 0; c < 3; ++c) repeated[(y * W + x) * 3 + c] = tile[((y % T) * T + x % T) * 3 + c];
      alternating[y * W + x] = (x + y) % 2 ? 1.0f : -1.0f;
    }
  for (auto& v : noise) v = uni(rng);
  CHECK(autocorrelation_at_lag({W, H, 3, repeated}, T) == Approx(1.0).epsilon(1e-12));
  CHECK(autocorrelation({W, H, 1, alternating}, 1, 0) == Approx(-1.0).epsilon(1e-12));
  CHECK(autocorrelation({W, H, 1, alternating}, 1, 1) == Approx(1.0).epsilon(1e-12));
  CHECK(std::abs(autocorrelation_at_lag({W, H, 3, noise}, T)) < 0.05);
  CHECK(autocorrelation_at_lag({W, H, 3, repeated}, T / 2) < 0.9);
  CHECK_THROWS_WITH(autocorrelation({W, H, 3, noise}, W, 0), Catch::Contains("does not fit"));
}

TEST_CASE("synth quality: histogram distance", "[synth]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  std::vector<float> a(30 * 20 * 2);
  for (auto& v : a) v = uni(rng);
  std::vector<float> shuffled = a;
  // Permute whole texels (pairs of channels).
  for (std::size_t i = shuffled.size() / 2 - 1; i > 0; --i) {
    const std::size_t j = rng() % (i + 1);
    std::swap(shuffled[2 * i], shuffled[2 * j]);
    std::swap(shuffled[2 * i + 1], shuffled[2 * j + 1]);
  }
  CHECK(histogram_distance({30, 20, 2, a}, {30, 20, 2, a}) == 0);
  CHECK(histogram_distance({30, 20, 2, a}, {20, 30, 2, shuffled}) == Approx(0).margin(1e-12));
  std::vector<float> shifted = a;
  for (auto& v : shifted) v += 2.0f;
  CHECK(histogram_distance({30, 20, 2, a}, {30, 20, 2, shifted}) == Approx(1.0).epsilon(1e-12));
  const std::vector<float> zeros(4, 0.0f), half{0.0f, 0.0f, 1.0f, 1.0f};
  CHECK(histogram_distance({2, 2, 1, zeros}, {2, 2, 1, half}, 2) == Approx(0.5).epsilon(1e-12));
  CHECK_THROWS_WITH(histogram_distance({2, 2, 1, zeros}, {2, 1, 2, half}), Catch::Contains("1 channels against 2"));
}

TEST_CASE("synth quality: each tile edge's ratio, worst first, and the marks of the worst", "[synth]") {
  // A row of three 8² tiles over a ramp of gradient 0.5 along the row, with a step of 2 across
  // the edge x = 16: that edge's strip (columns 14..17, radius 2) holds one column of gradient
  // 2.5 among four (forward differences: the step sits on column 15), so its ratio is
  // (3 · 0.5 + 2.5) / 4 / 0.5 = 2 exactly; the edge x = 8 sees the ramp alone (ratio 1). The
  // same transposed: a column of three tiles, edges y = 8 (ratio 1) and y = 16 (ratio 2).
  const int T = 8, L = 3 * T;
  std::vector<float> along_x(L * T), along_y(T * L);
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < L; ++x) {
      const float v = 0.5f * float(x) + (x >= 16 ? 2.0f : 0.0f);
      along_x[y * L + x] = v;
      along_y[x * T + y] = v;
    }
  const std::vector<TileEdgeFigure> columns = tile_edge_figures({L, T, 1, along_x}, T, 2);
  REQUIRE(columns.size() == 2);
  CHECK((columns[0].vertical && columns[0].x == 16 && columns[0].y == 0));
  CHECK(columns[0].gradient_ratio == Approx(2.0).epsilon(1e-12));
  CHECK((columns[1].vertical && columns[1].x == 8 && columns[1].y == 0));
  CHECK(columns[1].gradient_ratio == Approx(1.0).epsilon(1e-12));
  const std::vector<TileEdgeFigure> rows = tile_edge_figures({T, L, 1, along_y}, T, 2);
  REQUIRE(rows.size() == 2);
  CHECK((!rows[0].vertical && rows[0].x == 0 && rows[0].y == 16));
  CHECK(rows[0].gradient_ratio == Approx(2.0).epsilon(1e-12));
  CHECK(rows[1].y == 8);
  CHECK(rows[1].gradient_ratio == Approx(1.0).epsilon(1e-12));
  // The marks: the worst always, then those off by more than the tolerance, at most max_count.
  CHECK(worst_tile_edges(columns, 0.5, 4).size() == 1);
  CHECK(worst_tile_edges(columns, 1.5, 4).size() == 1);
  CHECK(worst_tile_edges(columns, -1.0, 4).size() == 2);  // every edge is off by more than -1
  CHECK(worst_tile_edges(columns, -1.0, 1).size() == 1);
  // Drawn: the columns 15 and 16 on either side of x = 16, over the edge's 8 rows, nothing else.
  const Image marked = mark_tile_edges(Image(L, T), std::span<const TileEdgeFigure>(columns.data(), 1), T);
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < L; ++x) {
      const bool on = x == 15 || x == 16;
      INFO(x << ", " << y);
      CHECK(marked.at(x, y)[0] == (on ? 1.0f : 0.0f));
      CHECK(marked.at(x, y)[1] == (on ? 1.0f : 0.0f));
      CHECK(marked.at(x, y)[2] == 0.0f);
    }
  // One tile holds no interior edge; a flat image has no gradient away from the edges.
  CHECK_THROWS_AS(tile_edge_figures({T, T, 1, std::span<const float>(along_x.data(), T * T)}, T, 2), Error);
  const std::vector<float> flat(L * T, 1.0f);
  CHECK_THROWS_WITH(tile_edge_figures({L, T, 1, flat}, T, 2), Catch::Contains("no texel with a gradient"));
}

TEST_CASE("synth quality: a tiling of a smooth stochastic exemplar is seamless across tile edges", "[synth]") {
  // Smooth noise: white noise box-blurred twice (radius 3), 3 channels.
  const int S = 64, T = 16, C = 3;
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  std::vector<float> img(S * S * C);
  for (auto& v : img) v = uni(rng);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<float> out(img.size());
    for (int y = 0; y < S; ++y)
      for (int x = 0; x < S; ++x)
        for (int c = 0; c < C; ++c) {
          double sum = 0;
          int n = 0;
          for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
              const int xx = x + dx, yy = y + dy;
              if (xx < 0 || yy < 0 || xx >= S || yy >= S) continue;
              sum += img[(yy * S + xx) * C + c];
              ++n;
            }
          out[(y * S + x) * C + c] = static_cast<float>(sum / n);
        }
    img = out;
  }
  const FeatureImage features{S, S, C, img};
  TileSetSettings settings;
  settings.tile_size = T;
  settings.overlap = 3;
  settings.search = {0.5, 64, 2};
  const TileSynthesis set = build_tile_set(features, settings);
  const int W = 128;
  const auto map = tiling_atlas_map(T, W, W, 3);
  const auto exemplar_map = compose(map, set.atlas.source);
  const auto out = gather(exemplar_map, img, C);
  const ImageView view{W, W, C, out};
  const double edge_ratio = boundary_gradient_ratio(view, tile_edge_mask(W, W, T, 2));
  const double seam_ratio = boundary_gradient_ratio(view, tiling_seam_mask(set.atlas, map, W, W, 2));
  const double correlation = autocorrelation_at_lag(view, T);
  const double histogram = histogram_distance(view, {S, S, C, img}, 32);
  INFO("edge ratio " << edge_ratio << ", seam ratio " << seam_ratio << ", autocorrelation " << correlation
                     << ", histogram distance " << histogram << ", max d/d_max " << set.search.max_ratio);
  // Tile edges are contiguous exemplar strips (only the corner texels differ).
  CHECK(std::abs(edge_ratio - 1.0) < 0.15);
  CHECK(seam_ratio > 0.5);
  CHECK(seam_ratio < 2.0);
  CHECK(histogram < 0.5);
  CHECK(correlation < 0.75);
  CHECK(correlation > -0.5);
}
