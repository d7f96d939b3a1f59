// The synthesis report as JSON and as a text table.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "synth/synthesize.hpp"

namespace vkbtf::synth {
namespace {

nlohmann::json stat_json(const Statistic& s) {
  if (!s.measured) return nullptr;
  return {{"mean", s.mean}, {"min", s.min}, {"max", s.max}};
}

std::string line(const char* fmt, auto... args) {
  char b[512];
  std::snprintf(b, sizeof b, fmt, args...);
  return b;
}

}  // namespace

std::string SynthesisReport::to_json() const {
  nlohmann::json j;
  j["input"] = input;
  j["output"] = output;
  j["backend"] = backend;
  j["backend_reason"] = backend_reason;
  j["view_weights"] = view_weights;
  j["exemplar"] = {{"width", exemplar_width}, {"height", exemplar_height}, {"views", views},
                   {"lights", lights},        {"components", components},  {"feature_dims", feature_dims}};
  j["settings"] = {{"tile_size", tile_size}, {"overlap", overlap}, {"epsilon", epsilon}, {"epsilon_auto", epsilon_auto},
                   {"tries", tries},         {"seed", seed},       {"feather", feather}};
  // The ε used, how it was chosen and the share of the scored sets that met it.
  j["epsilon"] = {{"value", epsilon},
                  {"auto", epsilon_auto},
                  {"rule", epsilon_auto ? "quantile of max d/reference_rms over the scored sets" : "given"},
                  {"quantile", epsilon_auto ? nlohmann::json(epsilon_quantile) : nlohmann::json(nullptr)},
                  {"accepted_count", accepted_count},
                  {"tries", tries},
                  {"accepted_share", accepted_share}};
  j["search"] = {{"tries", tries},         {"accepted_count", accepted_count},
                 {"accepted", accepted},   {"kept_index", kept_index},
                 {"max_ratio", max_ratio}, {"random_pair_epsilon", random_pair_epsilon},
                 {"drawn", drawn},         {"kept_strip_gradient", kept_strip_gradient},
                 {"warning", warning}};
  j["diamonds"] = {{"horizontal", {{diamonds[0], diamonds[1]}, {diamonds[2], diamonds[3]}}},
                   {"vertical", {{diamonds[4], diamonds[5]}, {diamonds[6], diamonds[7]}}}};
  for (const OverlapReport& o : overlaps)
    j["overlaps"].push_back({{"quadrant", o.quadrant},
                             {"horizontal_colour", o.horizontal_colour},
                             {"vertical_colour", o.vertical_colour},
                             {"d", o.d},
                             {"d_max", o.d_max},
                             {"ratio", o.ratio},
                             {"seam_cost", o.seam_cost},
                             {"seam_length", o.seam_length}});
  j["interiors"] = nlohmann::json::array();
  for (const InteriorReport& i : interiors)
    j["interiors"].push_back(
        {{"centre", {i.x, i.y}}, {"ring_rms", i.ring_rms}, {"seam_cost", i.seam_cost}, {"texels", i.texels}});
  j["file_bytes"] = file_bytes;
  j["pictures"] = pictures;
  j["picture_directions"] = {{"view", picture_pair.view},
                             {"light", picture_pair.light},
                             {"view_theta", picture_pair.view_theta},
                             {"view_phi", picture_pair.view_phi},
                             {"light_theta", picture_pair.light_theta},
                             {"light_phi", picture_pair.light_phi}};
  j["tile_edges"] = nlohmann::json::array();  // worst first; the first worst_edges are marked
  for (const TileEdgeFigure& e : tile_edges)
    j["tile_edges"].push_back({{"x", e.x},
                               {"y", e.y},
                               {"orientation", e.vertical ? "vertical" : "horizontal"},
                               {"gradient_ratio", e.gradient_ratio}});
  j["worst_edges"] = worst_edges;
  if (quality_measured) {
    const QualityReport& q = quality;
    j["quality"] = {{"tiling_size", q.tiling_size},
                    {"seed", q.seed},
                    {"pairs", q.pairs},
                    {"mask_radius", q.mask_radius},
                    {"seam_gradient_ratio", stat_json(q.seam_gradient_ratio)},
                    {"edge_gradient_ratio", stat_json(q.edge_gradient_ratio)},
                    {"autocorrelation_lag_T", stat_json(q.autocorrelation)},
                    {"same_source_fraction_lag_T", q.same_source_fraction},
                    {"histogram_distance", stat_json(q.histogram_distance)},
                    {"histogram_figure",
                     {{"luminance_lo", q.histogram_lo},
                      {"luminance_hi", q.histogram_hi},
                      {"exemplar", q.exemplar_histogram},
                      {"tiling", q.tiling_histogram}}},
                    {"notes", q.notes}};
    const auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    j["quality"]["per_pair"] = nlohmann::json::array();
    for (const PairFigures& p : q.per_pair)
      j["quality"]["per_pair"].push_back({{"view", p.view},
                                          {"light", p.light},
                                          {"seam_gradient_ratio", number(p.seam_gradient_ratio)},
                                          {"edge_gradient_ratio", number(p.edge_gradient_ratio)},
                                          {"autocorrelation_lag_T", p.autocorrelation},
                                          {"histogram_distance", p.histogram_distance}});
  }
  j["scorer_gpu_seconds"] = scorer_gpu_seconds;
  j["seconds"] = {{"features", seconds.features},   {"search", seconds.search},     {"seams", seconds.seams},
                  {"interiors", seconds.interiors}, {"atlas", seconds.atlas},       {"write", seconds.write},
                  {"quality", seconds.quality},     {"pictures", seconds.pictures}, {"total", seconds.total}};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";  // non-UTF-8 paths: U+FFFD
}

std::string SynthesisReport::to_table() const {
  std::string s;
  s += line("synthesis of %s -> %s\n", input.c_str(), output.c_str());
  s += line(
      "exemplar %dx%d, %zu views x %zu lights, C = %d, D = %d; T = %d, overlap %d, epsilon %.4g, feather %d, %s "
      "scorer, %s view weights\n",
      exemplar_width, exemplar_height, views, lights, components, feature_dims, tile_size, overlap, epsilon, feather,
      backend.c_str(), view_weights.c_str());
  if (!backend_reason.empty()) s += "scorer: " + backend + ", " + backend_reason + "\n";
  if (epsilon_auto)
    s += line(
        "epsilon %.6g (auto: the %g quantile of max d/reference_rms over the %d scored sets); %d of %d sets met it "
        "(%.1f %%)\n",
        epsilon, epsilon_quantile, tries, accepted_count, tries, 100.0 * accepted_share);
  else
    s += line("epsilon %.6g (given); %d of %d sets met it (%.1f %%)\n", epsilon, accepted_count, tries,
              100.0 * accepted_share);
  s += line(
      "search: %d tries (of %d drawn), %d accepted, kept set %d with max d/d_max %.4f%s, edge-strip gradient %.3f\n",
      tries, drawn, accepted_count, kept_index, max_ratio, accepted ? "" : " (NOT accepted)", kept_strip_gradient);
  s += line("random-pair epsilon %.4g (two random patches of the exemplar have d = d_max on average at this epsilon)\n",
            random_pair_epsilon);
  if (!warning.empty()) s += "warning: " + warning + "\n";
  s += line("%-11s %2s %2s %12s %12s %8s %12s %5s\n", "quadrant", "h", "v", "d", "d_max", "d/d_max", "seam cost",
            "path");
  for (const OverlapReport& o : overlaps)
    s += line("%-11s %2d %2d %12.6g %12.6g %8.4f %12.6g %5d\n", o.quadrant.c_str(), o.horizontal_colour,
              o.vertical_colour, o.d, o.d_max, o.ratio, o.seam_cost, o.seam_length);
  if (!interiors.empty()) {
    double rms = 0;
    int texels = 0;
    for (const InteriorReport& i : interiors)
      rms += i.ring_rms / static_cast<double>(interiors.size()), texels += i.texels;
    s += line("interiors: %zu tiles with a patch of their own, %.1f %% of the tile texels, mean ring RMS %.6g\n",
              interiors.size(), 100.0 * texels / (static_cast<double>(interiors.size()) * tile_size * tile_size), rms);
  }
  if (quality_measured) {
    const QualityReport& q = quality;
    s += line("quality on a %d^2 hashed tiling at %zu view/light pairs (mean [min, max]):\n", q.tiling_size, q.pairs);
    auto row = [&](const char* name, const Statistic& st) {
      if (st.measured) s += line("  %-32s %.4f [%.4f, %.4f]\n", name, st.mean, st.min, st.max);
      else s += line("  %-32s not measurable (see the note)\n", name);
    };
    row("seam boundary-gradient ratio", q.seam_gradient_ratio);
    row("tile-edge boundary-gradient ratio", q.edge_gradient_ratio);
    row("autocorrelation at lag T", q.autocorrelation);
    row("histogram distance to exemplar", q.histogram_distance);
    s += line("  %-32s %.4f\n", "same-source fraction at lag T", q.same_source_fraction);
    s += line("  per view/light pair (indices): %10s %10s %10s %10s\n", "seam", "edge", "autocorr", "histogram");
    for (const PairFigures& p : q.per_pair)
      s += line("    view %3zu light %3zu %22.4f %10.4f %10.4f %10.4f%s\n", p.view, p.light, p.seam_gradient_ratio,
                p.edge_gradient_ratio, p.autocorrelation, p.histogram_distance,
                std::abs(p.seam_gradient_ratio - 1) > kGradientRatioTolerance ||
                        std::abs(p.edge_gradient_ratio - 1) > kGradientRatioTolerance
                    ? "  (a ratio off by > 10 %)"
                    : "");
    for (const std::string& n : q.notes) s += "  note: " + n + "\n";
  }
  s += line("pictures at view %zu (theta %g, phi %g), light %zu (theta %g, phi %g)\n", picture_pair.view,
            picture_pair.view_theta, picture_pair.view_phi, picture_pair.light, picture_pair.light_theta,
            picture_pair.light_phi);
  if (!tile_edges.empty()) {
    std::size_t off = 0;
    for (const TileEdgeFigure& e : tile_edges) off += std::abs(e.gradient_ratio - 1.0) > kGradientRatioTolerance;
    s += line(
        "tile edges of the atlas picture: %zu of %zu off by > 10 %% in boundary-gradient ratio; in yellow in the "
        "seams picture:",
        off, tile_edges.size());
    for (std::size_t i = 0; i < worst_edges && i < tile_edges.size(); ++i) {
      const TileEdgeFigure& e = tile_edges[i];
      const int at = e.vertical ? e.x : e.y, from = e.vertical ? e.y : e.x;
      s += line(" %s = %d (%s %d-%d) %.3f%s", e.vertical ? "x" : "y", at, e.vertical ? "rows" : "columns", from,
                from + tile_size - 1, e.gradient_ratio, i + 1 == worst_edges ? "\n" : ";");
    }
  }
  s += line(
      "seconds: features %.2f, search %.2f, seams %.2f, interiors %.2f, atlas %.2f, write %.2f, quality %.2f, pictures "
      "%.2f, total %.2f\n",
      seconds.features, seconds.search, seconds.seams, seconds.interiors, seconds.atlas, seconds.write, seconds.quality,
      seconds.pictures, seconds.total);
  return s;
}

}  // namespace vkbtf::synth
