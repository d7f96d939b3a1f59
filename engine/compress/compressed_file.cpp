// Writing the compressed file: every part's header at open (EXR headers are fixed then), one view
// part written as soon as it is computed, the weights part last, all into an AtomicOutput.
#include "compress/compressed_file.hpp"

#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <exception>

#include "compress/compressed_layout.hpp"
#include "compress/layer_parts.hpp"
#include "compress/weights_part.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;
namespace layout = vkbtf::compressed_layout;

namespace vkbtf {
namespace {

std::vector<Imf::Header> make_headers(const CompressedHeader& h) {
  const std::size_t views = h.info.views.size();
  std::vector<Imf::Header> headers;
  headers.reserve(views + 1);
  for (std::size_t v = 0; v < views; ++v) {
    Imf::Header header =
        layer_part_header(h.info.width, h.info.height, layout::view_part_name(v), v, h.components, h.storage);
    if (v == 0) {
      header.insert(layout::kAttrKind, Imf::StringAttribute(layout::kKind));
      header.insert(layout::kAttrVersion, Imf::IntAttribute(kCompressedFormatVersion));
      header.insert(layout::kAttrLibraryVersion, Imf::StringAttribute(kVersion));
      header.insert(layout::kAttrWidth, Imf::IntAttribute(h.info.width));
      header.insert(layout::kAttrHeight, Imf::IntAttribute(h.info.height));
      insert_layer_attributes(header, h.info.views, h.info.lights, h.components, h.storage);
      header.insert(layout::kAttrSource, Imf::StringAttribute(valid_utf8_text(h.info.source)));
      header.insert(layout::kAttrSettings, Imf::StringAttribute(valid_utf8_text(h.settings)));
      if (h.info.texel_size_mm > 0) header.insert(layout::kAttrTexelSize, Imf::DoubleAttribute(h.info.texel_size_mm));
    }
    headers.push_back(std::move(header));
  }
  // The weights part keeps the views' display window (a shared attribute of multi-part files)
  // and has its own data window.
  headers.push_back(weights_part_header(h.info.width, h.info.height, views, h.info.lights.size(), h.components));
  return headers;
}

}  // namespace

struct CompressedWriter::State {
  CompressedHeader header;
  AtomicOutput out;  // declared before `file`: the file closes before the temporary is removed
  std::unique_ptr<Imf::MultiPartOutputFile> file;
  std::vector<bool> written;
  WeightsPart weights;  // the weights part's contents, filled view by view

  State(const fs::path& target, CompressedHeader h) : header(std::move(h)), out(target) {}
};

CompressedWriter::CompressedWriter(const fs::path& target, CompressedHeader header) {
  const BtfInfo& info = header.info;
  VKBTF_CHECK(info.width > 0 && info.height > 0 && info.views.size() > 0,
              target.string() << ": cannot write a compressed BTF of size " << info.width << "x" << info.height
                              << " with " << info.views.size() << " views");
  try {
    check_components(header.components, info.lights.size());
  } catch (const Error& e) {
    throw file_error(target, e.what());
  }
  state_ = std::make_unique<State>(target, std::move(header));
  const CompressedHeader& h = state_->header;
  state_->written.assign(h.info.views.size(), false);
  state_->weights = WeightsPart::zeros(h.info.views.size(), h.info.lights.size(), h.components);
  state_->file = open_multipart_output(target, state_->out.temp_path(), make_headers(h));
}

CompressedWriter::~CompressedWriter() = default;

const CompressedHeader& CompressedWriter::header() const { return state_->header; }
const fs::path& CompressedWriter::target() const { return state_->out.target(); }

void CompressedWriter::write_view(std::size_t view, const ViewPca& pca) {
  State& s = *state_;
  const CompressedHeader& h = s.header;
  const std::size_t lights = h.info.lights.size();
  const std::size_t p = h.info.texels() * 3;
  VKBTF_CHECK(s.file, s.out.target().string() << ": the writer is closed");
  VKBTF_CHECK(view < s.written.size() && !s.written[view],
              s.out.target().string() << ": view " << view << " is out of range or written twice");
  VKBTF_CHECK(pca.width == h.info.width && pca.height == h.info.height && pca.components == h.components &&
                  static_cast<std::size_t>(pca.lights) == lights && pca.mean.size() == p &&
                  pca.eigen.size() == p * static_cast<std::size_t>(h.components) &&
                  pca.weights.size() == lights * static_cast<std::size_t>(h.components) &&
                  pca.eigenvalues.size() == lights,
              s.out.target().string() << ": view " << view << " does not match the file's sizes");
  try {
    write_layer_part(*s.file, static_cast<int>(view), h.info.width, h.info.height, h.components, h.storage, pca.mean,
                     pca.eigen);
  } catch (const std::exception& e) {
    throw file_error(s.out.target(), "writing " + layout::view_part_name(view) + " failed: " + e.what());
  }
  const auto c = static_cast<std::size_t>(h.components);
  std::copy(pca.weights.begin(), pca.weights.end(),
            s.weights.weights.begin() + static_cast<std::ptrdiff_t>(view * lights * c));
  std::copy(pca.eigenvalues.begin(), pca.eigenvalues.end(),
            s.weights.eigenvalues.begin() + static_cast<std::ptrdiff_t>(view * lights));
  s.weights.dropped[view] = pca.dropped;
  s.weights.energy[view] = pca.energy;
  s.weights.squared_error[view] = pca.squared_error;
  s.written[view] = true;
}

std::size_t CompressedWriter::commit() {
  State& s = *state_;
  VKBTF_CHECK(s.file, s.out.target().string() << ": the writer is closed");
  for (std::size_t v = 0; v < s.written.size(); ++v)
    VKBTF_CHECK(s.written[v], s.out.target().string() << ": view " << v << " was never written");
  return finish_with_weights_part(s.file, s.out, static_cast<int>(s.written.size()), s.weights, s.written.size(),
                                  s.header.info.lights.size(), s.header.components, ViewRecord::DroppedEnergyError);
}

}  // namespace vkbtf
