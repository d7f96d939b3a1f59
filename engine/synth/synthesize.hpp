// The synthesis stage as one call (`vkbtf synthesize`): a compressed BTF in, a tile-set file out.
// Feature image → diamond-set search (GPU or CPU scorer) → seams → Wei atlas of every view's mean
// and eigen-textures (seams optionally feathered) → tile-set file → quality measures and pictures; a report
// with the search, the 16 overlaps, seam costs, time per stage and the quality figures.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compress/pca.hpp"
#include "gpu/compute_backend.hpp"
#include "synth/compressed_features.hpp"
#include "synth/quality.hpp"
#include "synth/seams.hpp"
#include "synth/synthesis_quality.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::synth {

// The settings of the stage; the defaults are those of `vkbtf synthesize`. Three of them are
// "auto" by default and are settled per exemplar (resolve_synthesize_options; ε in search.hpp).
struct SynthesizeOptions {
  static constexpr int kAutoTileSize = 0;
  static constexpr int kAutoOverlap = -1;
  static constexpr int kMaxAutoTileSize = 64;
  int tile_size = kAutoTileSize;  // auto: the largest power of two ≤ 64 and ≤ half the exemplar's smaller side
  int overlap = kAutoOverlap;     // auto: T/8
  std::optional<double> epsilon;  // none: ε_auto, the quantile rule of search.hpp
  int tries = 256;
  std::uint64_t seed = 1;  // the candidate draws and the tile set's default tiling seed
  ViewWeighting view_weights = ViewWeighting::uniform;
  // The overlap scorer (gpu::resolve; the two score alike, tests/synth). Gpu by default: unlike the
  // PCA, the GPU scorer is the faster on lavapipe too (docs/synthesis.md), where auto picks the CPU.
  gpu::ComputeBackend backend = gpu::ComputeBackend::Gpu;
  int feather = 0;          // seam feathering radius in texels (0: hard seams, the measured best)
  bool interiors = true;    // give every tile its own interior patch (interiors.hpp; T ≥ 8)
  int interior_tries = 32;  // candidate interior centres per tile
  // Diamond sets are scored only when their four edge strips' mean feature gradient is within this
  // relative tolerance of the exemplar's (edge_strips.hpp); 0 turns the filter off.
  double edge_strip_tolerance = 0.03;
  // ... and, at each of the quality's 16 view/light pairs, their decompressed image gradient within
  // this tolerance of that image's mean gradient (0, the default: only the feature gradient is checked).
  double edge_strip_direction_tolerance = 0.0;
  // Weight of the seam cost's gradient term (seams.hpp), for the diagonal and the interior seams (0: off).
  double seam_gradient_weight = kDefaultSeamGradientWeight;
  bool pictures = true;                 // TILES.atlas.png, TILES.seams.png, TILES.preview.png
  bool quality = true;                  // measure the quality figures
  gpu::Context* gpu_context = nullptr;  // for the GPU backend; null: one from the environment
};

// Throws vkbtf::Error for settings no exemplar could take (T neither auto nor a power of two ≥ 4,
// overlap neither auto nor in 0..T/4−1 for a given T, ε given and ≤ 0 or not finite, tries < 1,
// feather outside 0..16, interior tries < 1).
void check_synthesize_options(const SynthesizeOptions& options);

// The options with the automatic tile size and overlap settled for an exemplar of the given size
// (ε stays as given: ε_auto needs the scored sets). T auto: the largest power of two T ≤ 64 with
// T ≤ min(width, height)/2, so every axis offers at least T + 1 diamond-centre positions; overlap
// auto: T/8. Throws vkbtf::Error (after check_synthesize_options) when the exemplar is too small
// for an automatic T: below 8 × 8 (T = 4), or below 16 × 16 (T = 8) with interiors on, since T = 4
// leaves no room for an interior (interiors_fit).
[[nodiscard]] SynthesizeOptions resolve_synthesize_options(const SynthesizeOptions& options, int exemplar_width,
                                                           int exemplar_height);

struct OverlapReport {
  std::string quadrant;
  int horizontal_colour = 0, vertical_colour = 0;
  double d = 0, d_max = 0, ratio = 0;
  double seam_cost = 0;  // Σ over the seam path of |F_h − F_v|²
  int seam_length = 0;   // texels on the path
};

struct SynthesisReport {
  std::string input, output, view_weights;
  std::string backend;         // the scorer that ran: "gpu" | "cpu"
  std::string backend_reason;  // why: requested, or what auto found on the device
  int exemplar_width = 0, exemplar_height = 0;
  std::size_t views = 0, lights = 0;
  int components = 0, feature_dims = 0;
  int tile_size = 0, overlap = 0, tries = 0, feather = 0;
  double epsilon = 0;           // the ε used
  bool epsilon_auto = false;    // ε_auto (else given)
  double epsilon_quantile = 0;  // the automatic rule's quantile (kAutoEpsilonQuantile) when epsilon_auto
  double accepted_share = 0;    // accepted_count / tries
  std::uint64_t seed = 0;
  int accepted_count = 0, kept_index = 0;
  int drawn = 0;                   // candidate sets drawn (tries of them scored)
  double kept_strip_gradient = 0;  // the kept set's edge-strip gradient over the exemplar's
  bool accepted = false;
  double max_ratio = 0;
  // random_pair_epsilon of the feature image: the ε at which two random patches of this exemplar
  // have d ≈ d_max on average (an ε well below it accepts no set).
  double random_pair_epsilon = 0;
  std::string warning;            // non-empty when no set was accepted
  std::array<int, 8> diamonds{};  // h0 (x, y), h1, v0, v1
  std::array<OverlapReport, 16> overlaps{};
  struct InteriorReport {
    int x = 0, y = 0;      // patch centre in the exemplar
    double ring_rms = 0;   // RMS feature difference patch vs frame over the ring
    double seam_cost = 0;  // over the four quadrant paths
    int texels = 0;        // tile texels copying the patch
  };
  std::vector<InteriorReport> interiors;  // per tile index, empty when interiors are off
  std::size_t file_bytes = 0;
  std::vector<std::string> pictures;
  struct PicturePair {
    std::size_t view = 0, light = 0;
    double view_theta = 0, view_phi = 0, light_theta = 0, light_phi = 0;
  } picture_pair;
  // The atlas picture's interior tile edges (tile_edge_figures at the picture pair), worst first,
  // and how many of them lead the list as the worst (at most 4: the worst one and those off by
  // more than 10 %), drawn in yellow in the seams picture.
  std::vector<TileEdgeFigure> tile_edges;
  std::size_t worst_edges = 0;
  QualityReport quality;  // filled when measured
  bool quality_measured = false;
  double scorer_gpu_seconds = 0;  // GPU timestamps of the scoring dispatches (gpu backend)
  struct Seconds {
    double features = 0, search = 0, seams = 0, interiors = 0, atlas = 0, write = 0, quality = 0, pictures = 0,
           total = 0;
  } seconds;

  [[nodiscard]] std::string to_json() const;
  [[nodiscard]] std::string to_table() const;
};

// The picture files beside a tile set TILES.exr: TILES.atlas.png, TILES.seams.png, TILES.preview.png.
struct PicturePaths {
  std::filesystem::path atlas, seams, preview;
};
[[nodiscard]] PicturePaths picture_paths(const std::filesystem::path& tile_set);

// Runs the stage. The input must be a compressed BTF ("PATH: is a tile set, not a compressed BTF"
// etc.); the tile set is written atomically, the pictures after it (each atomically). Nothing is
// written when the input or the settings are bad.
SynthesisReport synthesize_tile_set(const std::filesystem::path& input, const std::filesystem::path& output,
                                    const SynthesizeOptions& options);

}  // namespace vkbtf::synth
