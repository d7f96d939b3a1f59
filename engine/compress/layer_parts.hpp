// Pieces of the multi-part OpenEXR layout that the compressed file (docs/compressed-format.md)
// shares with the files built on it (the tile set, docs/tileset-format.md): opening the file,
// typed attributes of a header, direction-list attributes, and the layer parts (one per view:
// the mean and C eigen-textures as mean.R/G/B, e01.R/G/B, …), their headers and validation.
// Owned by compress/; later stages include it, never the reverse.
#pragma once
#include <OpenEXR/ImfForward.h>
#include <OpenEXR/ImfHeader.h>
#include <Imath/half.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "btf/directions.hpp"
#include "compress/pca.hpp"

namespace vkbtf {

// Attribute every layer part carries: its view index.
inline constexpr const char* kAttrView = "vkbtf.view";
// Attributes of part 0 that describe the layers, the same in every file that has them.
inline constexpr const char* kAttrViewCount = "vkbtf.view_count";
inline constexpr const char* kAttrLightCount = "vkbtf.light_count";
inline constexpr const char* kAttrViews = "vkbtf.views";  // directions_text
inline constexpr const char* kAttrLights = "vkbtf.lights";
inline constexpr const char* kAttrViewSet = "vkbtf.view_set";  // direction-set names
inline constexpr const char* kAttrLightSet = "vkbtf.light_set";
inline constexpr const char* kAttrComponents = "vkbtf.components";
inline constexpr const char* kAttrStorage = "vkbtf.storage";  // "half" | "float"

// What those attributes say.
struct LayerAttributes {
  DirectionSet views, lights;
  int components = 0;  // C
  Storage storage = Storage::Half;
};

// "mean" for k = 0, "e01", "e02", … for eigen-texture k (1-based).
[[nodiscard]] std::string layer_name(int k);
inline constexpr const char* kChannelSuffix[3] = {".R", ".G", ".B"};

// "θ φ θ φ …" in degrees, each with 17 significant digits (an exact double round trip).
[[nodiscard]] std::string directions_text(const DirectionSet& set);
// Parses directions_text's form: `count` pairs, θ in 0..90 and φ in -360..360, else a
// vkbtf::Error "PATH: <what> direction N is out of range" / "<what> list does not hold N directions".
[[nodiscard]] DirectionSet parse_directions(const std::filesystem::path& path, const std::string& text, int count,
                                            const std::string& name, const char* what);

// `text` with every byte that starts no valid UTF-8 sequence replaced by U+FFFD: the text
// attributes are written through it (a path is bytes; the readers accept only UTF-8).
[[nodiscard]] std::string valid_utf8_text(const std::string& text);

// Typed attributes of a header: vkbtf::Error "PATH: missing or mistyped attribute NAME (TYPE)";
// a string that is not UTF-8 is "PATH: attribute NAME is not UTF-8 text".
[[nodiscard]] int int_attribute(const std::filesystem::path& path, const Imf::Header& h, const char* name);
[[nodiscard]] double double_attribute(const std::filesystem::path& path, const Imf::Header& h, const char* name);
[[nodiscard]] std::string string_attribute(const std::filesystem::path& path, const Imf::Header& h, const char* name);

// Inserts the layer attributes into `header` (part 0's).
void insert_layer_attributes(Imf::Header& header, const DirectionSet& views, const DirectionSet& lights, int components,
                             Storage storage);
// Reads and validates them: V and L in range (L ≥ 2), both direction lists, C in 1..L−1, the
// storage name. Any problem is a vkbtf::Error "PATH: …".
[[nodiscard]] LayerAttributes read_layer_attributes(const std::filesystem::path& path, const Imf::Header& h);

// Opens `path` for reading: vkbtf::Error if it is not a file or not a readable OpenEXR file.
[[nodiscard]] std::unique_ptr<Imf::MultiPartInputFile> open_multipart_input(const std::filesystem::path& path);
// Creates `temp` with `headers`; a failure is a vkbtf::Error naming `target`.
[[nodiscard]] std::unique_ptr<Imf::MultiPartOutputFile> open_multipart_output(const std::filesystem::path& target,
                                                                              const std::filesystem::path& temp,
                                                                              const std::vector<Imf::Header>& headers);

// A part header: `name`, a width × height scan-line image, INCREASING_Y, no compression.
[[nodiscard]] Imf::Header scanline_part_header(int width, int height, const std::string& name);
// A layer part's header: `name`, a width × height scan-line image, no compression, the channels
// of the mean and `components` eigen-textures in `storage`, and vkbtf.view = view.
[[nodiscard]] Imf::Header layer_part_header(int width, int height, const std::string& name, std::size_t view,
                                            int components, Storage storage);

// Validates part `part` of `file` as a layer part named `name`: its name, type, data window
// (`window` says what it should be in the message "NAME: data window is not <window>"), the
// exact channel set and type, completeness, and that its last scan line reads (truncation).
void check_layer_part(Imf::MultiPartInputFile& file, int part, const std::filesystem::path& path,
                      const std::string& name, int width, int height, const std::string& window, int components,
                      Storage storage);

// to[i] = Imath::half(from[i]) for every i, with a fast path for values already representable in
// half (the stored layers are rounded to half before they are written).
void floats_to_half(std::span<const float> from, Imath::half* to);

// Writes `mean` (width·height·3 floats) and `eigen` (components times that) as part `part`,
// converting to `storage`. OpenEXR's exceptions pass through.
void write_layer_part(Imf::MultiPartOutputFile& file, int part, int width, int height, int components, Storage storage,
                      const std::vector<float>& mean, const std::vector<float>& eigen);

}  // namespace vkbtf
