// synthesize_tile_set: the whole synthesis stage, one function per phase, timed stage by stage.
#include "synth/synthesize.hpp"

#include <chrono>
#include <cstdio>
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
#include "synth/synthesis_pictures.hpp"
#include "synth/tile_set.hpp"
#include "synth/tileset_file.hpp"
#include "synth/tiling_output.hpp"

namespace fs = std::filesystem;

namespace vkbtf::synth {
namespace {

// The worst-edge marks of the seams picture: few enough to tell them apart.
constexpr std::size_t kWorstEdgesMarked = 4;

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The options settled for the file's exemplar, and its tile geometry.
struct SettledOptions {
  SynthesizeOptions options;
  std::unique_ptr<TileGeometry> geometry;
};

// A setting the exemplar cannot take is an error naming the file.
SettledOptions settle_options(const SynthesizeOptions& options, const BtfInfo& info, const fs::path& input) {
  try {
    SettledOptions s{resolve_synthesize_options(options, info.width, info.height), nullptr};
    s.geometry = std::make_unique<TileGeometry>(s.options.tile_size, s.options.overlap, info.width, info.height);
    return s;
  } catch (const Error& e) {
    throw file_error(input, e.what());
  }
}

SynthesisReport report_header(const fs::path& input, const fs::path& output, const SynthesizeOptions& o,
                              const CompressedBtf& file) {
  SynthesisReport r;
  r.input = input.string();
  r.output = output.string();
  r.view_weights = to_string(o.view_weights);
  r.exemplar_width = file.info().width;
  r.exemplar_height = file.info().height;
  r.views = file.info().views.size();
  r.lights = file.info().lights.size();
  r.components = file.components();
  r.tile_size = o.tile_size;
  r.overlap = o.overlap;
  r.tries = o.tries;
  r.feather = o.feather;
  r.seed = o.seed;
  return r;
}

FeatureImage feature_phase(const CompressedBtf& file, const SynthesizeOptions& o, SynthesisReport& r) {
  const double t = now();
  FeatureImage features;
  {
    Progress progress("features", file.info().views.size(), "views");
    features = compressed_feature_image(file, o.view_weights, &progress);
  }
  r.feature_dims = features.dims;
  r.random_pair_epsilon = random_pair_epsilon(features);
  r.seconds.features = now() - t;
  return features;
}

// The overlap scorer on the backend gpu::resolve settles, with the device it runs on.
struct StageScorer {
  gpu::ResolvedBackend backend;
  std::unique_ptr<OverlapScorer> scorer;
  GpuOverlapScorer* gpu = nullptr;  // the scorer when it is the GPU one
};

StageScorer make_scorer(const SynthesizeOptions& o, const FeatureImage& features, const TileGeometry& geometry,
                        SynthesisReport& r) {
  StageScorer s;
  s.backend = gpu::resolve(o.backend, o.gpu_context);
  r.backend = to_string(s.backend.choice.backend);
  r.backend_reason = s.backend.choice.reason;
  if (s.backend.choice.backend == gpu::ComputeBackend::Gpu) {
    auto g = std::make_unique<GpuOverlapScorer>(*s.backend.device, features, geometry);
    s.gpu = g.get();
    s.scorer = std::move(g);
  } else {
    s.scorer = std::make_unique<CpuOverlapScorer>(features, geometry);
  }
  return s;
}

// Null when the options turn the filter off.
std::unique_ptr<EdgeStripFilter> make_edge_strip_filter(const CompressedBtf& file, const FeatureImage& features,
                                                        const TileGeometry& geometry, const SynthesizeOptions& o) {
  if (o.edge_strip_tolerance <= 0) return nullptr;
  auto filter = std::make_unique<EdgeStripFilter>(features, geometry, o.edge_strip_tolerance);
  if (o.edge_strip_direction_tolerance > 0) {
    // The exemplar decompressed at the quality's view/light pairs (synthesis_quality.hpp).
    std::vector<Image> images;
    for (const DirectionPair& p : quality_pairs(file.info().views.size(), file.info().lights.size()))
      images.push_back(file.reconstruct(p.view, p.light));
    std::vector<ImageView> views;
    for (const Image& image : images) views.push_back({image.width, image.height, 3, image.rgb});
    filter->add_direction_images(views, o.edge_strip_direction_tolerance);
  }
  return filter;
}

void report_search(const SearchResult& search, SynthesisReport& r) {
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
}

void report_overlaps(const TileSynthesis& set, SynthesisReport& r) {
  for (const Quadrant q : kQuadrants)
    for (int h = 0; h < 2; ++h)
      for (int v = 0; v < 2; ++v) {
        const auto i = static_cast<std::size_t>(overlap_index(q, h, v));
        const OverlapError& e = set.search.scores.overlaps[i];
        const Seam& s = set.seams[i];
        r.overlaps[i] = {
            quadrant_name(q), h, v, e.d, e.d_max, error_ratio(e.d, e.d_max), s.cost, static_cast<int>(s.path.size())};
      }
}

// The search (its time holds the scorer's and the filter's set-up and release), the seams and the
// atlas map, by build_tile_set.
TileSynthesis search_seams_atlas(const CompressedBtf& file, const FeatureImage& features, const TileGeometry& geometry,
                                 const SynthesizeOptions& o, SynthesisReport& r) {
  double t = now();
  StageScorer scorer = make_scorer(o, features, geometry, r);
  std::unique_ptr<EdgeStripFilter> filter = make_edge_strip_filter(file, features, geometry, o);
  TileSetSettings settings;
  settings.tile_size = o.tile_size;
  settings.overlap = o.overlap;
  settings.search = SearchSettings{o.epsilon, o.tries, o.seed};
  settings.seam_gradient_weight = o.seam_gradient_weight;
  settings.edge_strips = filter.get();
  settings.scorer = scorer.scorer.get();
  const double set_up = now() - t;
  TileSynthesis set = build_tile_set(features, settings);
  t = now();
  r.kept_strip_gradient = EdgeStripFilter(features, geometry, 1.0).relative_strip_gradient(set.search.diamonds);
  if (scorer.gpu) r.scorer_gpu_seconds = scorer.gpu->gpu_seconds();
  filter.reset();
  scorer.scorer.reset();  // before the device it may run on
  scorer.backend = gpu::ResolvedBackend{};
  r.seconds.search = set_up + set.seconds.search + (now() - t);
  r.seconds.seams = set.seconds.seams;
  r.seconds.atlas += set.seconds.atlas;
  report_search(set.search, r);
  report_overlaps(set, r);
  return set;
}

void add_interiors(TileSynthesis& set, const FeatureImage& features, const SynthesizeOptions& o, SynthesisReport& r) {
  if (!o.interiors || !interiors_fit(set.geometry)) return;
  const double t = now();
  const auto interiors = add_tile_interiors(set.geometry, set.search.diamonds, features, set.atlas,
                                            InteriorSettings{o.interior_tries, o.seed, o.seam_gradient_weight});
  for (const TileInterior& i : interiors) r.interiors.push_back({i.centre.x, i.centre.y, i.ring_rms, i.cost, i.texels});
  r.seconds.interiors = now() - t;
}

std::string settings_json(const SynthesizeOptions& o, const std::string& backend, double epsilon) {
  char b[800];
  std::snprintf(b, sizeof b,
                "{\"tile_size\": %d, \"overlap\": %d, \"epsilon\": %.17g, \"epsilon_rule\": \"%s\", \"tries\": %d, "
                "\"seed\": %llu, \"view_weights\": \"%s\", \"backend\": \"%s\", \"feather\": %d, \"interiors\": %s, "
                "\"interior_tries\": %d, \"edge_strip_tolerance\": %.17g, \"edge_strip_direction_tolerance\": %.17g, "
                "\"seam_gradient_weight\": %.17g}",
                o.tile_size, o.overlap, epsilon, o.epsilon ? "given" : "auto", o.tries,
                static_cast<unsigned long long>(o.seed), to_string(o.view_weights).c_str(), backend.c_str(), o.feather,
                o.interiors ? "true" : "false", o.interior_tries, o.edge_strip_tolerance,
                o.edge_strip_direction_tolerance, o.seam_gradient_weight);
  return b;
}

TileSetHeader tile_set_header(const CompressedBtf& file, const fs::path& input, const SynthesizeOptions& o,
                              const DiamondSet& diamonds, const SynthesisReport& r) {
  const BtfInfo& info = file.info();
  TileSetHeader header;
  header.tile_size = o.tile_size;
  header.overlap = o.overlap;
  header.epsilon = r.epsilon;  // the ε used
  header.seed = o.seed;
  header.diamonds = diamonds;
  header.exemplar_width = info.width;
  header.exemplar_height = info.height;
  header.views = info.views;
  header.lights = info.lights;
  header.components = file.components();
  header.storage = file.storage();
  header.source = input.string();
  header.source_btf = info.source;
  header.texel_size_mm = info.texel_size_mm;
  header.settings = settings_json(o, r.backend, r.epsilon);
  header.weights = file.weights();
  for (std::size_t v = 0; v < r.views; ++v) {
    const std::vector<double> ev = file.eigenvalues(v);
    header.eigenvalues.insert(header.eigenvalues.end(), ev.begin(), ev.end());
    header.dropped.push_back(file.dropped(v));
  }
  return header;
}

// Every view's mean and eigen-textures gathered through the atlas map; returns the complete tile
// set under its temporary name.
fs::path write_atlas_layers(const CompressedBtf& file, const TileMap& map, const AtlasBlend& blend,
                            TileSetWriter& writer, SynthesisReport& r) {
  Progress progress("atlas", r.views, "views");
  const std::size_t exemplar_values = file.info().texels() * 3;
  for (std::size_t v = 0; v < r.views; ++v) {
    const double t = now();
    const vkbtf::ViewPca pca = file.read_view_pca(v);
    AtlasLayers layers;
    layers.mean = gather_blended(map, blend, pca.mean, 3);
    for (int k = 0; k < r.components; ++k) {
      const std::vector<float> e = gather_blended(
          map, blend,
          std::span<const float>(pca.eigen.data() + static_cast<std::size_t>(k) * exemplar_values, exemplar_values), 3);
      layers.eigen.insert(layers.eigen.end(), e.begin(), e.end());
    }
    const double t_write = now();
    r.seconds.atlas += t_write - t;
    writer.write_view(v, layers);
    r.seconds.write += now() - t_write;
    progress.advance();
  }
  const double t = now();
  fs::path written = writer.finish();
  r.seconds.write += now() - t;
  return written;
}

// The quality figures and the three pictures of the written tile set; the pictures stay under
// their temporary names, to be committed after the tile set.
std::vector<std::unique_ptr<AtomicOutput>> quality_and_pictures(const fs::path& written, const fs::path& output,
                                                                const TileMap& map, const CompressedBtf& file,
                                                                const SynthesizeOptions& o, SynthesisReport& r) {
  const BtfInfo& info = file.info();
  const PictureDirections pd = picture_directions(info.views, info.lights);
  r.picture_pair = {pd.view,
                    pd.light,
                    info.views[pd.view].theta_deg,
                    info.views[pd.view].phi_deg,
                    info.lights[pd.light].theta_deg,
                    info.lights[pd.light].phi_deg};
  std::vector<std::unique_ptr<AtomicOutput>> pictures;
  const TileSet tiles(written);
  if (o.quality) {
    const double t = now();
    r.quality = measure_quality(tiles, map, file, o.seed);
    r.quality_measured = true;
    r.seconds.quality = now() - t;
  }
  if (o.pictures) {
    const double t = now();
    const PicturePaths paths = picture_paths(output);
    const auto write = [&](const fs::path& path, const Image& image) {
      pictures.push_back(std::make_unique<AtomicOutput>(path));
      write_png(pictures.back()->temp_path(), image, 8, 6);
    };
    const Image atlas = tiles.reconstruct_atlas(pd.view, pd.light);
    write(paths.atlas, atlas);
    r.tile_edges = tile_edge_figures({atlas.width, atlas.height, 3, atlas.rgb}, o.tile_size, kQualityMaskRadius);
    const std::vector<TileEdgeFigure> worst =
        worst_tile_edges(r.tile_edges, kGradientRatioTolerance, kWorstEdgesMarked);
    r.worst_edges = worst.size();
    write(paths.seams, mark_tile_edges(draw_seams(atlas, map), worst, o.tile_size));
    const int side = 4 * o.tile_size;
    write(paths.preview, preview_beside_exemplar(evaluate_tiling(tiles, side, side, o.seed, pd.view, pd.light),
                                                 file.reconstruct(pd.view, pd.light)));
    r.pictures = {paths.atlas.string(), paths.seams.string(), paths.preview.string()};
    r.seconds.pictures = now() - t;
  }
  return pictures;
}

}  // namespace

SynthesisReport synthesize_tile_set(const fs::path& input, const fs::path& output, const SynthesizeOptions& options) {
  const double t_start = now();
  check_synthesize_options(options);
  if (is_tile_set_file(input)) throw file_error(input, "is a tile set, not a compressed BTF");
  const CompressedBtf file(input);
  const SettledOptions settled = settle_options(options, file.info(), input);
  const SynthesizeOptions& o = settled.options;
  SynthesisReport r = report_header(input, output, o, file);
  FeatureImage features = feature_phase(file, o, r);
  TileSynthesis set = search_seams_atlas(file, features, *settled.geometry, o, r);
  add_interiors(set, features, o, r);
  features = FeatureImage{};  // the atlas is gathered from the file's layers
  double t = now();
  const AtlasBlend blend = feather_atlas(set.geometry, set.search.diamonds, set.seams, set.atlas, o.feather);
  r.seconds.atlas += now() - t;
  // The tile set stays under its temporary name until the quality and the pictures are done, so
  // a failure there leaves neither it nor the pictures behind.
  TileSetWriter writer(output, tile_set_header(file, input, o, set.search.diamonds, r));
  const fs::path written = write_atlas_layers(file, set.atlas, blend, writer, r);
  const std::vector<std::unique_ptr<AtomicOutput>> pictures =
      quality_and_pictures(written, output, set.atlas, file, o, r);
  t = now();
  r.file_bytes = writer.commit();
  for (const auto& p : pictures) p->commit();
  r.seconds.write += now() - t;
  r.seconds.total = now() - t_start;
  return r;
}

}  // namespace vkbtf::synth
