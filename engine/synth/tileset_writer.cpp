// Writing the tile-set file: every part's header at open, one atlas part per view as it is
// gathered, the weights part last, all into an AtomicOutput.
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <exception>

#include "compress/layer_parts.hpp"
#include "compress/weights_part.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "synth/tileset_file.hpp"
#include "synth/tileset_layout.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;
namespace layout = vkbtf::tileset_layout;

namespace vkbtf::synth {
namespace {

std::string diamonds_text(const DiamondSet& d) {
  std::string s;
  for (const Texel& t : {d.horizontal[0], d.horizontal[1], d.vertical[0], d.vertical[1]})
    s += (s.empty() ? "" : " ") + std::to_string(t.x) + " " + std::to_string(t.y);
  return s;
}

void insert_file_attributes(Imf::Header& header, const TileSetHeader& h) {
  header.insert(layout::kAttrKind, Imf::StringAttribute(layout::kKind));
  header.insert(layout::kAttrVersion, Imf::IntAttribute(kTileSetFormatVersion));
  header.insert(layout::kAttrLibraryVersion, Imf::StringAttribute(kVersion));
  header.insert(layout::kAttrTileSize, Imf::IntAttribute(h.tile_size));
  header.insert(layout::kAttrOverlap, Imf::IntAttribute(h.overlap));
  header.insert(layout::kAttrEpsilon, Imf::DoubleAttribute(h.epsilon));
  header.insert(layout::kAttrColours, Imf::IntAttribute(h.colours));
  header.insert(layout::kAttrSeed, Imf::StringAttribute(std::to_string(h.seed)));
  header.insert(layout::kAttrHashVersion, Imf::IntAttribute(h.hash_version));
  header.insert(layout::kAttrDiamonds, Imf::StringAttribute(diamonds_text(h.diamonds)));
  header.insert(layout::kAttrExemplarWidth, Imf::IntAttribute(h.exemplar_width));
  header.insert(layout::kAttrExemplarHeight, Imf::IntAttribute(h.exemplar_height));
  insert_layer_attributes(header, h.views, h.lights, h.components, h.storage);
  header.insert(layout::kAttrSource, Imf::StringAttribute(valid_utf8_text(h.source)));
  header.insert(layout::kAttrSourceBtf, Imf::StringAttribute(valid_utf8_text(h.source_btf)));
  if (h.texel_size_mm > 0) header.insert(layout::kAttrTexelSize, Imf::DoubleAttribute(h.texel_size_mm));
  header.insert(layout::kAttrSettings, Imf::StringAttribute(valid_utf8_text(h.settings)));
}

void check_header(const fs::path& target, const TileSetHeader& h) {
  const std::size_t views = h.views.size(), lights = h.lights.size();
  const auto c = static_cast<std::size_t>(h.components);
  VKBTF_CHECK(h.tile_size >= 4 && (h.tile_size & (h.tile_size - 1)) == 0,
              target.string() << ": tile size " << h.tile_size << " is not a power of two >= 4");
  VKBTF_CHECK(views >= 1 && lights >= 2 && h.components >= 1 && c <= lights - 1,
              target.string() << ": " << views << " views, " << lights << " lights and " << h.components
                              << " components do not make a tile set");
  VKBTF_CHECK(
      h.weights.size() == views * lights * c && h.eigenvalues.size() == views * lights && h.dropped.size() == views,
      target.string() << ": weights, eigenvalues or dropped counts do not match " << views << " views x " << lights
                      << " lights x " << c << " components");
  VKBTF_CHECK(h.colours == kTileColours && h.hash_version == kTileHashVersion,
              target.string() << ": only " << kTileColours << " colours and hash version " << kTileHashVersion
                              << " are written");
}

}  // namespace

struct TileSetWriter::State {
  TileSetHeader header;
  AtomicOutput out;  // before `file`: the file closes before the temporary is removed
  std::unique_ptr<Imf::MultiPartOutputFile> file;
  std::vector<bool> written;
  bool finished = false;  // the weights part is written and the file closed
  State(const fs::path& target, TileSetHeader h) : header(std::move(h)), out(target) {}
};

TileSetWriter::TileSetWriter(const fs::path& target, TileSetHeader header) {
  check_header(target, header);
  state_ = std::make_unique<State>(target, std::move(header));
  const TileSetHeader& h = state_->header;
  state_->written.assign(h.views.size(), false);
  std::vector<Imf::Header> headers;
  for (std::size_t v = 0; v < h.views.size(); ++v) {
    Imf::Header part =
        layer_part_header(h.atlas_size(), h.atlas_size(), layout::view_part_name(v), v, h.components, h.storage);
    if (v == 0) insert_file_attributes(part, h);
    headers.push_back(std::move(part));
  }
  headers.push_back(weights_part_header(h.atlas_size(), h.atlas_size(), h.views.size(), h.lights.size(), h.components));
  state_->file = open_multipart_output(target, state_->out.temp_path(), headers);
}

TileSetWriter::~TileSetWriter() = default;
const TileSetHeader& TileSetWriter::header() const { return state_->header; }

void TileSetWriter::write_view(std::size_t view, const AtlasLayers& layers) {
  State& s = *state_;
  const TileSetHeader& h = s.header;
  const fs::path& target = s.out.target();
  const int size = h.atlas_size();
  const std::size_t p = static_cast<std::size_t>(size) * size * 3;
  const auto c = static_cast<std::size_t>(h.components);
  VKBTF_CHECK(s.file, target.string() << ": the writer is closed");
  VKBTF_CHECK(view < s.written.size() && !s.written[view],
              target.string() << ": atlas view " << view << " is out of range or written twice");
  VKBTF_CHECK(
      layers.mean.size() == p && layers.eigen.size() == p * c,
      target.string() << ": atlas view " << view << " does not hold " << c + 1 << " layers of " << size << "x" << size);
  try {
    write_layer_part(*s.file, static_cast<int>(view), size, size, h.components, h.storage, layers.mean, layers.eigen);
  } catch (const std::exception& e) {
    throw file_error(target, "writing " + layout::view_part_name(view) + " failed: " + e.what());
  }
  s.written[view] = true;
}

const fs::path& TileSetWriter::finish() {
  State& s = *state_;
  const TileSetHeader& h = s.header;
  VKBTF_CHECK(s.file, s.out.target().string() << ": the writer is closed");
  for (std::size_t v = 0; v < s.written.size(); ++v)
    VKBTF_CHECK(s.written[v], s.out.target().string() << ": atlas view " << v << " was never written");
  WeightsPart weights;
  weights.weights = h.weights;
  weights.eigenvalues = h.eigenvalues;
  weights.dropped = h.dropped;
  close_with_weights_part(s.file, s.out, static_cast<int>(h.views.size()), weights, h.views.size(), h.lights.size(),
                          h.components, ViewRecord::DroppedOnly);
  s.finished = true;
  return s.out.temp_path();
}

std::size_t TileSetWriter::commit() {
  State& s = *state_;
  if (!s.finished) (void)finish();
  std::error_code ec;
  const auto size = fs::file_size(s.out.temp_path(), ec);
  s.out.commit();
  return ec ? 0 : static_cast<std::size_t>(size);
}

}  // namespace vkbtf::synth
