// The automatic synthesis settings: the default tile size (the largest power of two ≤ 64 and ≤ half
// the exemplar's smaller side), the default overlap T/8, given values kept, and clear errors for
// exemplars too small for any automatic tile size.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "synth/interiors.hpp"
#include "synth/synthesize.hpp"
#include "synth/tile_geometry.hpp"

using namespace vkbtf;
using namespace vkbtf::synth;

TEST_CASE("synth options: tile size, overlap and epsilon are auto by default and resolve per exemplar", "[synth]") {
  const SynthesizeOptions defaults;
  CHECK(defaults.tile_size == SynthesizeOptions::kAutoTileSize);
  CHECK(defaults.overlap == SynthesizeOptions::kAutoOverlap);
  CHECK_FALSE(defaults.epsilon.has_value());
  struct Case {
    int width, height, tile, overlap;
  };
  for (const Case c : {Case{64, 64, 32, 4}, Case{128, 128, 64, 8}, Case{512, 256, 64, 8}, Case{100, 40, 16, 2},
                       Case{63, 63, 16, 2}, Case{16, 16, 8, 1}, Case{31, 200, 8, 1}}) {
    INFO(c.width << "x" << c.height);
    const SynthesizeOptions r = resolve_synthesize_options(defaults, c.width, c.height);
    CHECK(r.tile_size == c.tile);
    CHECK(r.overlap == c.overlap);
    CHECK_FALSE(r.epsilon.has_value());  // ε_auto needs the scored sets: the search settles it
    // Every axis offers at least T + 1 diamond-centre positions, and the geometry takes the result.
    const TileGeometry g(r.tile_size, r.overlap, c.width, c.height);
    CHECK(g.centre_max_x() - g.centre_min() + 1 >= r.tile_size + 1);
    CHECK(g.centre_max_y() - g.centre_min() + 1 >= r.tile_size + 1);
    CHECK(interiors_fit(g));
  }
  // A given tile size alone takes the overlap T/8; a given overlap is kept; a given ε is kept.
  SynthesizeOptions given;
  given.tile_size = 32;
  CHECK(resolve_synthesize_options(given, 64, 64).overlap == 4);
  given.tile_size = 16;
  CHECK(resolve_synthesize_options(given, 128, 128).overlap == 2);
  given.overlap = 0;
  CHECK(resolve_synthesize_options(given, 128, 128).overlap == 0);
  SynthesizeOptions overlap_only;
  overlap_only.overlap = 3;
  overlap_only.epsilon = 0.4;
  const SynthesizeOptions r = resolve_synthesize_options(overlap_only, 128, 128);
  CHECK(r.tile_size == 64);
  CHECK(r.overlap == 3);
  CHECK(r.epsilon == 0.4);
}

TEST_CASE("synth options: exemplars too small for an automatic tile size are refused clearly", "[synth]") {
  SynthesizeOptions o;
  // With interiors (the default) T = 8 is the least, so 16 × 16 texels.
  CHECK_THROWS_WITH(
      resolve_synthesize_options(o, 15, 64),
      Catch::Contains("15x64 is too small for an automatic tile size") && Catch::Contains("at least 16x16"));
  o.interiors = false;  // then T = 4 will do, from 8 × 8
  const SynthesizeOptions r = resolve_synthesize_options(o, 15, 64);
  CHECK(r.tile_size == 4);
  CHECK(r.overlap == 0);
  CHECK_THROWS_WITH(resolve_synthesize_options(o, 7, 7), Catch::Contains("at least 8x8"));
  // A given tile size is not limited by the rule (the tile geometry checks it against the exemplar).
  o.tile_size = 8;
  CHECK(resolve_synthesize_options(o, 8, 8).tile_size == 8);
  // Bad given values are still refused.
  o.tile_size = 24;
  CHECK_THROWS_WITH(resolve_synthesize_options(o, 64, 64), Catch::Contains("not a power of two"));
  o.tile_size = 16;
  o.overlap = 4;
  CHECK_THROWS_WITH(resolve_synthesize_options(o, 64, 64), Catch::Contains("less than T/4"));
  o.overlap = SynthesizeOptions::kAutoOverlap;
  o.epsilon = 0.0;
  CHECK_THROWS_WITH(resolve_synthesize_options(o, 64, 64), Catch::Contains("epsilon 0 must be a positive number"));
}
