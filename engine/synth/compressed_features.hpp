// The synthesis feature image of a compressed BTF file (docs/design.md §5): every view's mean and
// eigen-textures read one view at a time from a CompressedBtf, weighted by the view weights α_v
// (1/V, or each view's solid angle) and the per-component weights λ_vk / L.
#pragma once
#include <string>
#include <vector>

#include "btf/directions.hpp"
#include "synth/features.hpp"

namespace vkbtf {
class CompressedBtf;
class Progress;
}  // namespace vkbtf

namespace vkbtf::synth {

enum class ViewWeighting { uniform, solid_angle };
[[nodiscard]] std::string to_string(ViewWeighting w);                             // "uniform" | "solid-angle"
[[nodiscard]] ViewWeighting view_weighting_from_string(const std::string& name);  // vkbtf::Error otherwise

// The solid angle of each direction's cell on the upper hemisphere, as fractions summing to 1:
// the hemisphere is cut by a fine (θ, φ) grid (512 × 2048 cells, area sin θ dθ dφ, midpoint rule)
// and every grid cell goes to the nearest direction (largest cosine, the lower index on ties):
// a spherical Voronoi partition, measured numerically (error well below 1 % of a bonn81 cell).
[[nodiscard]] std::vector<double> solid_angle_weights(const DirectionSet& directions);

// α_v for a weighting: 1/V each, or solid_angle_weights(views).
[[nodiscard]] std::vector<double> view_weights(const DirectionSet& views, ViewWeighting weighting);

// F(p) of every texel of the file (make_feature_image_storage + set_view_features, one view in
// memory at a time). The component weight of view v's eigen-texture k is Σ_l β(v,l,k)², taken
// from the stored weights (the file's λ_k before rounding; with the weights as stored the feature
// distance is the RMS distance of the images the file decompresses to). Errors name the file.
[[nodiscard]] FeatureImage compressed_feature_image(const CompressedBtf& file, ViewWeighting weighting,
                                                    Progress* progress = nullptr);

}  // namespace vkbtf::synth
