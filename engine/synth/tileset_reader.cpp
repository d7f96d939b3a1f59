// Reading the tile-set file with full validation (every OpenEXR exception becomes a vkbtf::Error
// naming the file), per-view atlas access and the atlas decompressed at one direction pair.
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>
#include <exception>
#include <sstream>

#include "compress/layer_parts.hpp"
#include "compress/weights_part.hpp"
#include "core/error.hpp"
#include "synth/tileset_file.hpp"
#include "synth/tileset_layout.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;
namespace layout = vkbtf::tileset_layout;

namespace vkbtf::synth {
namespace {

constexpr int kMaxTileSize = 1 << 13;

}  // namespace

struct TileSet::State {
  fs::path path;
  TileSetHeader header;
  int version = 0;
  std::unique_ptr<Imf::MultiPartInputFile> file;

  void open();
};

void TileSet::State::open() {
  file = open_multipart_input(path);
  const Imf::Header& h0 = file->header(0);
  const Imf::StringAttribute* kind = h0.findTypedAttribute<Imf::StringAttribute>(layout::kAttrKind);
  if (!kind) throw file_error(path, "not a vkbtf tile set (no vkbtf.kind attribute)");
  if (kind->value() == "compressed") throw file_error(path, "is a compressed BTF, not a tile set");
  if (kind->value() != layout::kKind) throw file_error(path, "not a tile set (vkbtf.kind is '" + kind->value() + "')");
  version = int_attribute(path, h0, layout::kAttrVersion);
  if (version < 1 || version > kTileSetFormatVersion)
    throw file_error(path, "tile-set format version " + std::to_string(version) +
                               " is not supported (this reader knows 1.." + std::to_string(kTileSetFormatVersion) +
                               ")");
  TileSetHeader& h = header;
  h.tile_size = int_attribute(path, h0, layout::kAttrTileSize);
  if (h.tile_size < 4 || h.tile_size > kMaxTileSize || (h.tile_size & (h.tile_size - 1)) != 0)
    throw file_error(path, "tile size " + std::to_string(h.tile_size) + " is not a power of two in 4.." +
                               std::to_string(kMaxTileSize));
  h.overlap = int_attribute(path, h0, layout::kAttrOverlap);
  if (h.overlap < 0 || h.overlap >= h.tile_size / 4)
    throw file_error(path, "overlap " + std::to_string(h.overlap) + " is not below T/4");
  h.epsilon = double_attribute(path, h0, layout::kAttrEpsilon);
  if (!(h.epsilon > 0) || !std::isfinite(h.epsilon)) throw file_error(path, "epsilon is not a positive number");
  h.colours = int_attribute(path, h0, layout::kAttrColours);
  if (h.colours != kTileColours)
    throw file_error(path, std::to_string(h.colours) + " colours per edge are not supported (only 2)");
  h.hash_version = int_attribute(path, h0, layout::kAttrHashVersion);
  if (h.hash_version != kTileHashVersion)
    throw file_error(path, "tiling hash version " + std::to_string(h.hash_version) +
                               " is not supported (this reader knows " + std::to_string(kTileHashVersion) + ")");
  const std::string seed = string_attribute(path, h0, layout::kAttrSeed);
  {
    std::size_t used = 0;
    bool ok = !seed.empty() && seed.find_first_not_of("0123456789") == std::string::npos;
    try {
      if (ok) h.seed = std::stoull(seed, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok || used != seed.size())
      throw file_error(path, "hash seed '" + seed + "' is not an unsigned 64-bit integer");
  }
  h.exemplar_width = int_attribute(path, h0, layout::kAttrExemplarWidth);
  h.exemplar_height = int_attribute(path, h0, layout::kAttrExemplarHeight);
  if (h.exemplar_width < h.tile_size || h.exemplar_height < h.tile_size || h.exemplar_width > (1 << 16) ||
      h.exemplar_height > (1 << 16))
    throw file_error(path, "exemplar size " + std::to_string(h.exemplar_width) + "x" +
                               std::to_string(h.exemplar_height) + " cannot hold tiles of " +
                               std::to_string(h.tile_size));
  {
    std::istringstream in(string_attribute(path, h0, layout::kAttrDiamonds));
    std::vector<int> v;
    int x = 0;
    while (in >> x) v.push_back(x);
    if (!in.eof() || v.size() != 8) throw file_error(path, "diamonds attribute does not hold 4 centres");
    const TileGeometry g(h.tile_size, h.overlap, h.exemplar_width, h.exemplar_height);
    Texel* centres[4] = {&h.diamonds.horizontal[0], &h.diamonds.horizontal[1], &h.diamonds.vertical[0],
                         &h.diamonds.vertical[1]};
    for (int i = 0; i < 4; ++i) {
      *centres[i] = {v[2 * static_cast<std::size_t>(i)], v[2 * static_cast<std::size_t>(i) + 1]};
      if (!g.centre_valid(*centres[i]))
        throw file_error(path, "diamond centre " + std::to_string(i) + " lies outside the exemplar");
    }
  }
  LayerAttributes layers = read_layer_attributes(path, h0);
  h.views = std::move(layers.views);
  h.lights = std::move(layers.lights);
  h.components = layers.components;
  h.storage = layers.storage;
  h.source = string_attribute(path, h0, layout::kAttrSource);
  h.source_btf = string_attribute(path, h0, layout::kAttrSourceBtf);
  if (const auto* texel = h0.findTypedAttribute<Imf::DoubleAttribute>(layout::kAttrTexelSize)) {
    if (!std::isfinite(texel->value()) || texel->value() <= 0)
      throw file_error(path, std::string(layout::kAttrTexelSize) + " must be a positive number of millimetres");
    h.texel_size_mm = texel->value();
  }
  h.settings = string_attribute(path, h0, layout::kAttrSettings);
  const int views = static_cast<int>(h.views.size());
  if (file->parts() != views + 1)
    throw file_error(path, "has " + std::to_string(file->parts()) + " parts, expected " + std::to_string(views + 1) +
                               " (one atlas per view and the weights)");
  const int size = h.atlas_size();
  const std::string window = "the " + std::to_string(size) + "x" + std::to_string(size) + " atlas";
  for (std::size_t v = 0; v < static_cast<std::size_t>(views); ++v)
    check_layer_part(*file, static_cast<int>(v), path, layout::view_part_name(v), size, size, window, h.components,
                     h.storage);
  WeightsPart weights =
      read_weights_part(*file, views, path, h.views.size(), h.lights.size(), h.components, ViewRecord::DroppedOnly);
  h.weights = std::move(weights.weights);
  h.eigenvalues = std::move(weights.eigenvalues);
  h.dropped = std::move(weights.dropped);
}

TileSet::TileSet(const fs::path& path) : state_(std::make_unique<State>()) {
  state_->path = path;
  try {
    state_->open();
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(path.string() + ":", 0) == 0) throw;
    throw file_error(path, what);
  } catch (const std::exception& e) {
    throw file_error(path, std::string("corrupt tile set: ") + e.what());
  }
}

TileSet::~TileSet() = default;
TileSet::TileSet(TileSet&&) noexcept = default;
TileSet& TileSet::operator=(TileSet&&) noexcept = default;

const fs::path& TileSet::path() const { return state_->path; }
const TileSetHeader& TileSet::header() const { return state_->header; }
int TileSet::format_version() const { return state_->version; }

float TileSet::weight(std::size_t view, std::size_t light, int k) const {
  VKBTF_CHECK(view < view_count() && light < light_count() && k >= 0 && k < components(),
              path().string() << ": weight (" << view << ", " << light << ", " << k << ") is out of range");
  return header()
      .weights[(view * light_count() + light) * static_cast<std::size_t>(components()) + static_cast<std::size_t>(k)];
}

AtlasLayers TileSet::read_view(std::size_t view) const {
  const State& s = *state_;
  VKBTF_CHECK(view < view_count(), s.path.string()
                                       << ": view " << view << " is out of range (" << view_count() << " views)");
  const std::string name = layout::view_part_name(view);
  const int size = atlas_size();
  const std::size_t p = static_cast<std::size_t>(size) * size * 3;
  const int c = components();
  std::vector<float> all((static_cast<std::size_t>(c) + 1) * p);
  try {
    Imf::InputPart in(*s.file, static_cast<int>(view));
    Imf::FrameBuffer fb;
    const std::size_t xs = 3 * sizeof(float), ys = xs * static_cast<std::size_t>(size);
    for (int k = 0; k <= c; ++k)
      for (int ch = 0; ch < 3; ++ch)
        fb.insert(layer_name(k) + kChannelSuffix[ch],
                  Imf::Slice(Imf::FLOAT,
                             reinterpret_cast<char*>(all.data() + static_cast<std::size_t>(k) * p +
                                                     static_cast<std::size_t>(ch)),
                             xs, ys));
    in.setFrameBuffer(fb);
    in.readPixels(0, size - 1);
  } catch (const std::exception& e) {
    throw file_error(s.path, name + ": cannot read (truncated or corrupt file?): " + e.what());
  }
  for (float v : all)
    if (!std::isfinite(v)) throw file_error(s.path, name + ": holds a non-finite value");
  AtlasLayers layers;
  layers.mean.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(p));
  layers.eigen.assign(all.begin() + static_cast<std::ptrdiff_t>(p), all.end());
  return layers;
}

Image reconstruct_layers(int width, int height, const AtlasLayers& layers, const float* betas, int components) {
  vkbtf::ViewPca pca;
  pca.width = width;
  pca.height = height;
  pca.lights = 1;
  pca.components = components;
  pca.mean = layers.mean;
  pca.eigen = layers.eigen;
  pca.weights.assign(betas, betas + components);
  VKBTF_CHECK(pca.mean.size() == static_cast<std::size_t>(width) * height * 3 &&
                  pca.eigen.size() == pca.mean.size() * static_cast<std::size_t>(components),
              "reconstruct: layers do not hold " << components + 1 << " images of " << width << "x" << height);
  return pca.reconstruct(0);
}

Image TileSet::reconstruct_atlas(std::size_t view, std::size_t light) const {
  VKBTF_CHECK(light < light_count(), path().string()
                                         << ": light " << light << " is out of range (" << light_count() << " lights)");
  const AtlasLayers layers = read_view(view);
  const float* betas =
      header().weights.data() + (view * light_count() + light) * static_cast<std::size_t>(components());
  return reconstruct_layers(atlas_size(), atlas_size(), layers, betas, components());
}

bool is_tile_set_file(const fs::path& path) {
  try {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    Imf::MultiPartInputFile file(path.c_str());
    const auto* kind = file.header(0).findTypedAttribute<Imf::StringAttribute>(layout::kAttrKind);
    return kind && kind->value() == layout::kKind;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace vkbtf::synth
