// The synthesis stage's options: the checks, the automatic tile size and overlap, the picture names.
#include "synth/synthesize.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vkbtf::synth {

void check_synthesize_options(const SynthesizeOptions& o) {
  const bool auto_tile = o.tile_size == SynthesizeOptions::kAutoTileSize;
  VKBTF_CHECK(auto_tile || (o.tile_size >= 4 && (o.tile_size & (o.tile_size - 1)) == 0),
              "tile size " << o.tile_size << " is not a power of two of at least 4");
  VKBTF_CHECK(
      o.overlap == SynthesizeOptions::kAutoOverlap || (o.overlap >= 0 && (auto_tile || o.overlap < o.tile_size / 4)),
      "overlap " << o.overlap << " must be at least 0 and less than T/4 = " << o.tile_size / 4 << " for tile size "
                 << o.tile_size);
  VKBTF_CHECK(!o.epsilon || (*o.epsilon > 0 && std::isfinite(*o.epsilon)),
              "epsilon " << *o.epsilon << " must be a positive number");
  VKBTF_CHECK(o.tries >= 1, "tries " << o.tries << " must be at least 1");
  VKBTF_CHECK(o.feather >= 0 && o.feather <= 16, "seam feathering radius " << o.feather << " is not in 0..16");
  VKBTF_CHECK(o.interior_tries >= 1, "interior tries " << o.interior_tries << " must be at least 1");
  VKBTF_CHECK(o.edge_strip_tolerance >= 0 && std::isfinite(o.edge_strip_tolerance),
              "edge-strip tolerance " << o.edge_strip_tolerance << " must be 0 (off) or a positive number");
  VKBTF_CHECK(
      o.edge_strip_direction_tolerance >= 0 && std::isfinite(o.edge_strip_direction_tolerance),
      "edge-strip direction tolerance " << o.edge_strip_direction_tolerance << " must be 0 (off) or a positive number");
  VKBTF_CHECK(o.seam_gradient_weight >= 0 && std::isfinite(o.seam_gradient_weight),
              "seam gradient weight " << o.seam_gradient_weight << " must be 0 (off) or a positive number");
}

SynthesizeOptions resolve_synthesize_options(const SynthesizeOptions& options, int width, int height) {
  check_synthesize_options(options);
  SynthesizeOptions o = options;
  if (o.tile_size == SynthesizeOptions::kAutoTileSize) {
    const int side = std::min(width, height);
    int t = 4;
    while (2 * t <= SynthesizeOptions::kMaxAutoTileSize && 2 * t <= side / 2) t *= 2;
    // T = 4 leaves no room for an interior (interiors_fit): with interiors on, T = 8 is the least.
    const int least = o.interiors ? 8 : 4;
    VKBTF_CHECK(t >= least && t <= side / 2,
                "exemplar of " << width << "x" << height
                               << " is too small for an automatic tile size: it needs T ≤ half its "
                               << "smaller side and T ≥ " << least << (o.interiors ? " with interiors on" : "")
                               << ", so at least " << 2 * least << "x" << 2 * least << " texels"
                               << (o.interiors ? " (or turn the interiors off, or give a tile size)"
                                               : " (or give a tile size)"));
    o.tile_size = t;
  }
  if (o.overlap == SynthesizeOptions::kAutoOverlap) o.overlap = o.tile_size / 8;
  return o;
}

PicturePaths picture_paths(const fs::path& tile_set) {
  fs::path stem = tile_set;
  stem.replace_extension();
  return {stem.string() + ".atlas.png", stem.string() + ".seams.png", stem.string() + ".preview.png"};
}

}  // namespace vkbtf::synth
