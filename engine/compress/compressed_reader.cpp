// Reading the compressed file with full validation (every OpenEXR exception becomes a
// vkbtf::Error naming the file), view-by-view access, reconstruction, and the dataset view of it.
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>
#include <exception>

#include "compress/compressed_file.hpp"
#include "compress/compressed_layout.hpp"
#include "compress/layer_parts.hpp"
#include "compress/weights_part.hpp"
#include "core/error.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;
namespace layout = vkbtf::compressed_layout;

namespace vkbtf {
namespace {

constexpr int kMaxSide = 1 << 16;

}  // namespace

struct CompressedBtf::State {
  fs::path path;
  CompressedHeader header;
  int version = 0;
  std::unique_ptr<Imf::MultiPartInputFile> file;
  WeightsPart weights;  // the weights part, read at open

  void open();
};

void CompressedBtf::State::open() {
  file = open_multipart_input(path);
  const Imf::Header& h0 = file->header(0);
  const Imf::StringAttribute* kind = h0.findTypedAttribute<Imf::StringAttribute>(layout::kAttrKind);
  if (!kind) throw file_error(path, "not a vkbtf compressed BTF (no vkbtf.kind attribute)");
  if (kind->value() != layout::kKind)
    throw file_error(path, "not a compressed BTF (vkbtf.kind is '" + kind->value() + "')");
  version = int_attribute(path, h0, layout::kAttrVersion);
  if (version < 1 || version > kCompressedFormatVersion)
    throw file_error(path, "compressed format version " + std::to_string(version) +
                               " is not supported (this reader knows 1.." + std::to_string(kCompressedFormatVersion) +
                               ")");
  BtfInfo& info = header.info;
  info.width = int_attribute(path, h0, layout::kAttrWidth);
  info.height = int_attribute(path, h0, layout::kAttrHeight);
  if (info.width < 1 || info.height < 1 || info.width > kMaxSide || info.height > kMaxSide)
    throw file_error(
        path, "image size " + std::to_string(info.width) + "x" + std::to_string(info.height) + " is out of range");
  LayerAttributes layers = read_layer_attributes(path, h0);
  info.views = std::move(layers.views);
  info.lights = std::move(layers.lights);
  header.components = layers.components;
  header.storage = layers.storage;
  info.source = string_attribute(path, h0, layout::kAttrSource);
  if (const auto* texel = h0.findTypedAttribute<Imf::DoubleAttribute>(layout::kAttrTexelSize)) {
    if (!std::isfinite(texel->value()) || texel->value() <= 0)
      throw file_error(path, std::string(layout::kAttrTexelSize) + " must be a positive number of millimetres");
    info.texel_size_mm = texel->value();
  }
  const int views = static_cast<int>(info.views.size());
  header.settings = string_attribute(path, h0, layout::kAttrSettings);

  if (file->parts() != views + 1)
    throw file_error(path, "has " + std::to_string(file->parts()) + " parts, expected " + std::to_string(views + 1) +
                               " (one per view and the weights)");
  const std::string window = std::to_string(info.width) + "x" + std::to_string(info.height);
  for (std::size_t v = 0; v < static_cast<std::size_t>(views); ++v)
    check_layer_part(*file, static_cast<int>(v), path, layout::view_part_name(v), info.width, info.height, window,
                     header.components, header.storage);
  weights = read_weights_part(*file, views, path, info.views.size(), info.lights.size(), header.components,
                              ViewRecord::DroppedEnergyError);
}

CompressedBtf::CompressedBtf(const fs::path& path) : state_(std::make_unique<State>()) {
  state_->path = path;
  try {
    state_->open();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw file_error(path, std::string("corrupt compressed BTF: ") + e.what());
  }
}

CompressedBtf::~CompressedBtf() = default;
CompressedBtf::CompressedBtf(CompressedBtf&&) noexcept = default;
CompressedBtf& CompressedBtf::operator=(CompressedBtf&&) noexcept = default;

const fs::path& CompressedBtf::path() const { return state_->path; }
const CompressedHeader& CompressedBtf::header() const { return state_->header; }
int CompressedBtf::format_version() const { return state_->version; }

CompressedBtf::ViewBasis CompressedBtf::read_view(std::size_t view) const {
  State& s = *state_;
  const BtfInfo& info = s.header.info;
  VKBTF_CHECK(view < info.views.size(),
              s.path.string() << ": view " << view << " is out of range (" << info.views.size() << " views)");
  const std::string name = layout::view_part_name(view);
  ViewBasis basis;
  basis.mean = Image(info.width, info.height);
  basis.eigen.assign(static_cast<std::size_t>(s.header.components), Image(info.width, info.height));
  try {
    Imf::InputPart in(*s.file, static_cast<int>(view));
    Imf::FrameBuffer fb;
    const std::size_t xs = 3 * sizeof(float), ys = xs * static_cast<std::size_t>(info.width);
    for (int k = 0; k <= s.header.components; ++k) {
      Image& im = k == 0 ? basis.mean : basis.eigen[static_cast<std::size_t>(k - 1)];
      for (int c = 0; c < 3; ++c)
        fb.insert(layer_name(k) + kChannelSuffix[c],
                  Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(im.rgb.data() + c), xs, ys));
    }
    in.setFrameBuffer(fb);
    in.readPixels(0, info.height - 1);
  } catch (const std::exception& e) {
    throw file_error(s.path, name + ": cannot read (truncated or corrupt file?): " + e.what());
  }
  auto check = [&](const Image& im) {
    for (float v : im.rgb)
      if (!std::isfinite(v)) throw file_error(s.path, name + ": holds a non-finite value");
  };
  check(basis.mean);
  for (const Image& e : basis.eigen) check(e);
  return basis;
}

ViewPca CompressedBtf::read_view_pca(std::size_t view) const {
  ViewBasis basis = read_view(view);
  const State& s = *state_;
  const std::size_t lights = s.header.info.lights.size();
  const auto c = static_cast<std::size_t>(s.header.components);
  ViewPca pca;
  pca.width = s.header.info.width;
  pca.height = s.header.info.height;
  pca.lights = static_cast<int>(lights);
  pca.components = s.header.components;
  pca.mean = std::move(basis.mean.rgb);
  pca.eigen.reserve(pca.mean.size() * c);
  for (const Image& e : basis.eigen) pca.eigen.insert(pca.eigen.end(), e.rgb.begin(), e.rgb.end());
  const std::vector<float>& all = s.weights.weights;
  pca.weights.assign(all.begin() + static_cast<std::ptrdiff_t>(view * lights * c),
                     all.begin() + static_cast<std::ptrdiff_t>((view + 1) * lights * c));
  pca.eigenvalues = eigenvalues(view);
  pca.dropped = s.weights.dropped[view];
  pca.energy = s.weights.energy[view];
  pca.squared_error = s.weights.squared_error[view];
  return pca;
}

float CompressedBtf::weight(std::size_t view, std::size_t light, int k) const {
  const std::size_t lights = info().lights.size();
  VKBTF_CHECK(view < info().views.size() && light < lights && k >= 0 && k < components(),
              path().string() << ": weight (" << view << ", " << light << ", " << k << ") is out of range");
  return state_->weights
      .weights[(view * lights + light) * static_cast<std::size_t>(components()) + static_cast<std::size_t>(k)];
}

const std::vector<float>& CompressedBtf::weights() const { return state_->weights.weights; }

std::vector<double> CompressedBtf::eigenvalues(std::size_t view) const {
  const std::size_t lights = info().lights.size();
  VKBTF_CHECK(view < info().views.size(), path().string() << ": view " << view << " is out of range");
  const std::vector<double>& all = state_->weights.eigenvalues;
  return {all.begin() + static_cast<std::ptrdiff_t>(view * lights),
          all.begin() + static_cast<std::ptrdiff_t>((view + 1) * lights)};
}

int CompressedBtf::dropped(std::size_t view) const { return state_->weights.dropped.at(view); }
double CompressedBtf::view_energy(std::size_t view) const { return state_->weights.energy.at(view); }
double CompressedBtf::view_squared_error(std::size_t view) const { return state_->weights.squared_error.at(view); }

double CompressedBtf::relative_error() const {
  const WeightsPart& w = state_->weights;
  double e = 0, d = 0;
  for (std::size_t v = 0; v < w.energy.size(); ++v) {
    e += w.squared_error[v];
    d += w.energy[v];
  }
  return d > 0 ? std::sqrt(e / d) : 0.0;
}

Image CompressedBtf::reconstruct(std::size_t view, std::size_t light) const {
  VKBTF_CHECK(light < info().lights.size(), path().string() << ": light " << light << " is out of range");
  return read_view_pca(view).reconstruct(static_cast<int>(light));
}

CompressedBtfSource::CompressedBtfSource(const fs::path& path) : file_(path) {}

std::vector<Image> CompressedBtfSource::read_view(std::size_t view) {
  const ViewPca pca = file_.read_view_pca(view);
  std::vector<Image> images;
  images.reserve(info().lights.size());
  for (std::size_t l = 0; l < info().lights.size(); ++l) images.push_back(pca.reconstruct(static_cast<int>(l)));
  return images;
}

Image CompressedBtfSource::read_image(std::size_t view, std::size_t light) { return file_.reconstruct(view, light); }

}  // namespace vkbtf
