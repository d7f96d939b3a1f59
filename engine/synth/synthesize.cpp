// synthesize_tile_set: the whole synthesis stage, timed stage by stage.
#include "synth/synthesize.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <memory>

#include "compress/compressed_file.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "gpu/context.hpp"
#include "io/image_io.hpp"
#include "synth/edge_strips.hpp"
#include "synth/feather.hpp"
#include "synth/gpu_overlap_scorer.hpp"
#include "synth/interiors.hpp"
#include "synth/search.hpp"
#include "synth/seams.hpp"
#include "synth/synthesis_pictures.hpp"
#include "synth/tileset_file.hpp"
#include "synth/tiling_output.hpp"

namespace fs = std::filesystem;

namespace vkbtf::synth {
namespace {

// The worst-edge marks of the seams picture: the quality figures' mask radius, the ±10 % by
// which the report flags a ratio, and few enough marks to tell them apart.
constexpr int kEdgeMaskRadius = 2;
constexpr double kWorstEdgeTolerance = 0.1;
constexpr std::size_t kWorstEdgesMarked = 4;

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string settings_json(const SynthesizeOptions& o, gpu::ComputeBackend ran, double epsilon) {
  char b[800];
  std::snprintf(b, sizeof b,
                "{\"tile_size\": %d, \"overlap\": %d, \"epsilon\": %.17g, \"epsilon_rule\": \"%s\", \"tries\": %d, "
                "\"seed\": %llu, \"view_weights\": \"%s\", \"backend\": \"%s\", \"feather\": %d, \"interiors\": %s, "
                "\"interior_tries\": %d, \"edge_strip_tolerance\": %.17g, \"edge_strip_direction_tolerance\": %.17g, "
                "\"seam_gradient_weight\": %.17g}",
                o.tile_size, o.overlap, epsilon, o.epsilon ? "given" : "auto", o.tries,
                static_cast<unsigned long long>(o.seed), to_string(o.view_weights).c_str(), to_string(ran).c_str(),
                o.feather, o.interiors ? "true" : "false", o.interior_tries, o.edge_strip_tolerance,
                o.edge_strip_direction_tolerance, o.seam_gradient_weight);
  return b;
}

}  // namespace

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

SynthesisReport synthesize_tile_set(const fs::path& input, const fs::path& output, const SynthesizeOptions& options) {
  const double t_start = now();
  check_synthesize_options(options);
  if (is_tile_set_file(input)) throw file_error(input, "is a tile set, not a compressed BTF");
  const CompressedBtf file(input);
  const BtfInfo& info = file.info();
  SynthesizeOptions o;
  std::unique_ptr<TileGeometry> geometry;
  try {
    o = resolve_synthesize_options(options, info.width, info.height);
    geometry = std::make_unique<TileGeometry>(o.tile_size, o.overlap, info.width, info.height);
  } catch (const Error& e) {
    throw file_error(input, e.what());
  }
  SynthesisReport r;
  r.input = input.string();
  r.output = output.string();
  r.view_weights = to_string(o.view_weights);
  r.exemplar_width = info.width;
  r.exemplar_height = info.height;
  r.views = info.views.size();
  r.lights = info.lights.size();
  r.components = file.components();
  r.tile_size = o.tile_size;
  r.overlap = o.overlap;
  r.tries = o.tries;
  r.feather = o.feather;
  r.seed = o.seed;

  double t = now();
  FeatureImage features;
  {
    Progress progress("features", info.views.size(), "views");
    features = compressed_feature_image(file, o.view_weights, &progress);
  }
  r.feature_dims = features.dims;
  r.random_pair_epsilon = random_pair_epsilon(features);
  r.seconds.features = now() - t;

  t = now();
  SearchResult search;
  gpu::ComputeBackend ran = gpu::ComputeBackend::Cpu;
  {
    const gpu::ResolvedBackend backend = gpu::resolve(o.backend, o.gpu_context);
    ran = backend.choice.backend;
    r.backend = to_string(ran);
    r.backend_reason = backend.choice.reason;
    std::unique_ptr<OverlapScorer> scorer;
    GpuOverlapScorer* gpu_scorer = nullptr;
    if (ran == gpu::ComputeBackend::Gpu) {
      auto g = std::make_unique<GpuOverlapScorer>(*backend.device, features, *geometry);
      gpu_scorer = g.get();
      scorer = std::move(g);
    } else {
      scorer = std::make_unique<CpuOverlapScorer>(features, *geometry);
    }
    std::unique_ptr<EdgeStripFilter> filter;
    if (o.edge_strip_tolerance > 0) {
      filter = std::make_unique<EdgeStripFilter>(features, *geometry, o.edge_strip_tolerance);
      if (o.edge_strip_direction_tolerance > 0) {
        // The exemplar decompressed at the quality's view/light pairs (synthesis_quality.hpp).
        std::vector<Image> images;
        for (const DirectionPair& p : quality_pairs(info.views.size(), info.lights.size()))
          images.push_back(file.reconstruct(p.view, p.light));
        std::vector<ImageView> views;
        for (const Image& image : images) views.push_back({image.width, image.height, 3, image.rgb});
        filter->add_direction_images(views, o.edge_strip_direction_tolerance);
      }
    }
    search = search_diamonds(*geometry, *scorer, SearchSettings{o.epsilon, o.tries, o.seed}, filter.get());
    r.kept_strip_gradient = EdgeStripFilter(features, *geometry, 1.0).relative_strip_gradient(search.diamonds);
    if (gpu_scorer) r.scorer_gpu_seconds = gpu_scorer->gpu_seconds();
  }
  r.seconds.search = now() - t;
  r.accepted_count = search.accepted_count;
  r.drawn = search.drawn;
  r.tries = search.tries;
  r.kept_index = search.kept_index;
  r.accepted = search.accepted;
  r.max_ratio = search.max_ratio;
  r.epsilon = search.epsilon;
  r.epsilon_auto = search.epsilon_auto;
  r.epsilon_quantile = search.epsilon_auto ? kAutoEpsilonQuantile : 0.0;
  r.accepted_share = r.tries > 0 ? static_cast<double>(r.accepted_count) / r.tries : 0.0;
  r.warning = search.warning;
  if (!r.warning.empty()) {
    char b[160];
    std::snprintf(b, sizeof b, "; two random patches of this exemplar reach d = d_max at epsilon %.3g on average",
                  r.random_pair_epsilon);
    r.warning += b;
  }
  const DiamondSet& d = search.diamonds;
  r.diamonds = {d.horizontal[0].x, d.horizontal[0].y, d.horizontal[1].x, d.horizontal[1].y,
                d.vertical[0].x,   d.vertical[0].y,   d.vertical[1].x,   d.vertical[1].y};

  t = now();
  const std::vector<Seam> seams = compute_seams(*geometry, features, d, o.seam_gradient_weight);
  r.seconds.seams = now() - t;
  for (const Quadrant q : kQuadrants)
    for (int h = 0; h < 2; ++h)
      for (int v = 0; v < 2; ++v) {
        const int i = overlap_index(q, h, v);
        const OverlapError& e = search.scores.overlaps[static_cast<std::size_t>(i)];
        const Seam& s = seams[static_cast<std::size_t>(i)];
        r.overlaps[static_cast<std::size_t>(i)] = {
            quadrant_name(q), h, v, e.d, e.d_max, error_ratio(e.d, e.d_max), s.cost, static_cast<int>(s.path.size())};
      }
  t = now();
  TileMap map = assemble_atlas(*geometry, d, seams);
  r.seconds.atlas += now() - t;
  if (o.interiors && interiors_fit(*geometry)) {
    t = now();
    const auto interiors = add_tile_interiors(*geometry, d, features, map,
                                              InteriorSettings{o.interior_tries, o.seed, o.seam_gradient_weight});
    for (const TileInterior& i : interiors)
      r.interiors.push_back({i.centre.x, i.centre.y, i.ring_rms, i.cost, i.texels});
    r.seconds.interiors = now() - t;
  }
  features = FeatureImage{};  // the atlas is gathered from the file's layers

  t = now();
  const AtlasBlend blend = feather_atlas(*geometry, d, seams, map, o.feather);
  r.seconds.atlas += now() - t;

  TileSetHeader header;
  header.tile_size = o.tile_size;
  header.overlap = o.overlap;
  header.epsilon = r.epsilon;  // the ε used
  header.seed = o.seed;
  header.diamonds = d;
  header.exemplar_width = info.width;
  header.exemplar_height = info.height;
  header.views = info.views;
  header.lights = info.lights;
  header.components = file.components();
  header.storage = file.storage();
  header.source = input.string();
  header.source_btf = info.source;
  header.texel_size_mm = info.texel_size_mm;
  header.settings = settings_json(o, ran, r.epsilon);
  header.weights = file.weights();
  for (std::size_t v = 0; v < r.views; ++v) {
    const std::vector<double> ev = file.eigenvalues(v);
    header.eigenvalues.insert(header.eigenvalues.end(), ev.begin(), ev.end());
    header.dropped.push_back(file.dropped(v));
  }
  // The tile set stays under its temporary name until the quality and the pictures are done, so
  // a failure there leaves neither it nor the pictures behind.
  TileSetWriter writer(output, std::move(header));
  fs::path written;  // the complete tile set under its temporary name
  {
    Progress progress("atlas", r.views, "views");
    const std::size_t exemplar_values = info.texels() * 3;
    for (std::size_t v = 0; v < r.views; ++v) {
      t = now();
      const vkbtf::ViewPca pca = file.read_view_pca(v);
      AtlasLayers layers;
      layers.mean = gather_blended(map, blend, pca.mean, 3);
      for (int k = 0; k < r.components; ++k) {
        const std::vector<float> e = gather_blended(
            map, blend,
            std::span<const float>(pca.eigen.data() + static_cast<std::size_t>(k) * exemplar_values, exemplar_values),
            3);
        layers.eigen.insert(layers.eigen.end(), e.begin(), e.end());
      }
      const double t_write = now();
      r.seconds.atlas += t_write - t;
      writer.write_view(v, layers);
      r.seconds.write += now() - t_write;
      progress.advance();
    }
    t = now();
    written = writer.finish();
    r.seconds.write += now() - t;
  }

  const PictureDirections pd = picture_directions(info.views, info.lights);
  r.picture_pair = {pd.view,
                    pd.light,
                    info.views[pd.view].theta_deg,
                    info.views[pd.view].phi_deg,
                    info.lights[pd.light].theta_deg,
                    info.lights[pd.light].phi_deg};
  std::vector<std::unique_ptr<AtomicOutput>> pictures;  // written, committed after the tile set
  {
    const TileSet tiles(written);
    if (o.quality) {
      t = now();
      r.quality = measure_quality(tiles, map, file, o.seed);
      r.quality_measured = true;
      r.seconds.quality = now() - t;
    }
    if (o.pictures) {
      t = now();
      const PicturePaths paths = picture_paths(output);
      const auto write = [&](const fs::path& path, const Image& image) {
        pictures.push_back(std::make_unique<AtomicOutput>(path));
        write_png(pictures.back()->temp_path(), image, 8, 6);
      };
      const Image atlas = tiles.reconstruct_atlas(pd.view, pd.light);
      write(paths.atlas, atlas);
      r.tile_edges = tile_edge_figures({atlas.width, atlas.height, 3, atlas.rgb}, o.tile_size, kEdgeMaskRadius);
      const std::vector<TileEdgeFigure> worst = worst_tile_edges(r.tile_edges, kWorstEdgeTolerance, kWorstEdgesMarked);
      r.worst_edges = worst.size();
      write(paths.seams, mark_tile_edges(draw_seams(atlas, map), worst, o.tile_size));
      const int side = 4 * o.tile_size;
      write(paths.preview, preview_beside_exemplar(evaluate_tiling(tiles, side, side, o.seed, pd.view, pd.light),
                                                   file.reconstruct(pd.view, pd.light)));
      r.pictures = {paths.atlas.string(), paths.seams.string(), paths.preview.string()};
      r.seconds.pictures = now() - t;
    }
  }
  t = now();
  r.file_bytes = writer.commit();
  for (auto& p : pictures) p->commit();
  r.seconds.write += now() - t;
  r.seconds.total = now() - t_start;
  return r;
}

}  // namespace vkbtf::synth
