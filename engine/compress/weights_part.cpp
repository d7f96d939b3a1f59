// Writing and reading the `weights` part (weights_part.hpp): packing the logical vectors into the
// max(L, 3) × V·(C + 2) float image and back, with the reader's validation.
#include "compress/weights_part.hpp"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>

#include <cmath>
#include <exception>
#include <string>
#include <system_error>

#include "compress/layer_parts.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

WeightsPart WeightsPart::zeros(std::size_t views, std::size_t lights, int components) {
  WeightsPart w;
  w.weights.assign(views * lights * static_cast<std::size_t>(components), 0.0f);
  w.eigenvalues.assign(views * lights, 0.0);
  w.dropped.assign(views, 0);
  w.energy.assign(views, 0.0);
  w.squared_error.assign(views, 0.0);
  return w;
}

Imf::Header weights_part_header(int display_width, int display_height, std::size_t views, std::size_t lights,
                                int components) {
  Imf::Header header = scanline_part_header(display_width, display_height, kWeightsPart);
  const int ww = static_cast<int>(weights_width(lights));
  const int wh = static_cast<int>(weights_height(views, components));
  header.dataWindow() = Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(ww - 1, wh - 1));
  header.channels().insert(kWeightsChannel, Imf::Channel(Imf::FLOAT));
  return header;
}

void write_weights_part(Imf::MultiPartOutputFile& file, int part, const WeightsPart& data, std::size_t views,
                        std::size_t lights, int components, ViewRecord record) {
  const int c = components;
  const auto cs = static_cast<std::size_t>(c);
  const bool full = record == ViewRecord::DroppedEnergyError;
  VKBTF_CHECK(
      data.weights.size() == views * lights * cs && data.eigenvalues.size() == views * lights &&
          data.dropped.size() == views &&
          (!full || (data.energy.size() == views && data.squared_error.size() == views)),
      "weights part: the data do not match " << views << " views x " << lights << " lights x " << c << " components");
  const std::size_t ww = weights_width(lights), wh = weights_height(views, c);
  std::vector<float> pixels(ww * wh, 0.0f);
  for (std::size_t v = 0; v < views; ++v) {
    for (int k = 0; k < c; ++k)
      for (std::size_t l = 0; l < lights; ++l)
        pixels[weights_row(v, c, k) * ww + l] = data.weights[(v * lights + l) * cs + static_cast<std::size_t>(k)];
    for (std::size_t j = 0; j < lights; ++j)
      pixels[weights_row(v, c, c) * ww + j] = static_cast<float>(data.eigenvalues[v * lights + j]);
    float* extra = &pixels[weights_row(v, c, c + 1) * ww];
    extra[0] = static_cast<float>(data.dropped[v]);
    if (full) {
      extra[1] = static_cast<float>(data.energy[v]);
      extra[2] = static_cast<float>(data.squared_error[v]);
    }
  }
  Imf::OutputPart out(file, part);
  Imf::FrameBuffer fb;
  fb.insert(kWeightsChannel,
            Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data()), sizeof(float), sizeof(float) * ww));
  out.setFrameBuffer(fb);
  out.writePixels(static_cast<int>(wh));
}

void close_with_weights_part(std::unique_ptr<Imf::MultiPartOutputFile>& file, const AtomicOutput& out, int part,
                             const WeightsPart& data, std::size_t views, std::size_t lights, int components,
                             ViewRecord record) {
  try {
    write_weights_part(*file, part, data, views, lights, components, record);
    file.reset();  // closes the file
  } catch (const std::exception& e) {
    throw file_error(out.target(), std::string("writing the weights part failed: ") + e.what());
  }
}

std::size_t finish_with_weights_part(std::unique_ptr<Imf::MultiPartOutputFile>& file, AtomicOutput& out, int part,
                                     const WeightsPart& data, std::size_t views, std::size_t lights, int components,
                                     ViewRecord record) {
  close_with_weights_part(file, out, part, data, views, lights, components, record);
  std::error_code ec;
  const auto size = fs::file_size(out.temp_path(), ec);
  out.commit();
  return ec ? 0 : static_cast<std::size_t>(size);
}

WeightsPart read_weights_part(Imf::MultiPartInputFile& file, int part, const fs::path& path, std::size_t views,
                              std::size_t lights, int components, ViewRecord record) {
  const int c = components;
  const Imf::Header& h = file.header(part);
  if (!h.hasName() || h.name() != kWeightsPart) throw file_error(path, "the last part is not named weights");
  const std::size_t ww = weights_width(lights), wh = weights_height(views, c);
  const Imath::Box2i dw = h.dataWindow();
  if (!h.hasType() || h.type() != Imf::SCANLINEIMAGE || dw.min.x != 0 || dw.min.y != 0 ||
      static_cast<std::size_t>(dw.max.x) + 1 != ww || static_cast<std::size_t>(dw.max.y) + 1 != wh)
    throw file_error(path,
                     "weights part is not a " + std::to_string(ww) + "x" + std::to_string(wh) + " scan-line image");
  const Imf::Channel* ch = h.channels().findChannel(kWeightsChannel);
  int channels = 0;
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it) ++channels;
  if (!ch || channels != 1 || ch->type != Imf::FLOAT || ch->xSampling != 1 || ch->ySampling != 1)
    throw file_error(path, "weights part must hold exactly one float channel Y");
  if (!file.partComplete(part)) throw file_error(path, "weights part is incomplete (truncated file?)");
  std::vector<float> pixels(ww * wh);
  try {
    Imf::InputPart in(file, part);
    Imf::FrameBuffer fb;
    fb.insert(kWeightsChannel,
              Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data()), sizeof(float), sizeof(float) * ww));
    in.setFrameBuffer(fb);
    in.readPixels(0, static_cast<int>(wh) - 1);
  } catch (const std::exception& e) {
    throw file_error(path, std::string("weights part: cannot read (truncated or corrupt file?): ") + e.what());
  }
  for (float x : pixels)
    if (!std::isfinite(x)) throw file_error(path, "weights part holds a non-finite value");
  WeightsPart data = WeightsPart::zeros(views, lights, c);
  for (std::size_t v = 0; v < views; ++v) {
    for (int k = 0; k < c; ++k)
      for (std::size_t l = 0; l < lights; ++l)
        data.weights[(v * lights + l) * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)] =
            pixels[weights_row(v, c, k) * ww + l];
    for (std::size_t j = 0; j < lights; ++j) {
      const float lambda = pixels[weights_row(v, c, c) * ww + j];
      // Not required to descend: files converted from PVF keep the writer's component order.
      if (lambda < 0) throw file_error(path, "eigenvalues of view " + std::to_string(v) + " are negative");
      data.eigenvalues[v * lights + j] = lambda;
    }
    const float* extra = &pixels[weights_row(v, c, c + 1) * ww];
    const bool dropped_valid = extra[0] >= 0 && extra[0] <= static_cast<float>(c) && extra[0] == std::floor(extra[0]);
    if (record == ViewRecord::DroppedOnly) {
      if (!dropped_valid) throw file_error(path, "dropped count of view " + std::to_string(v) + " is invalid");
    } else {
      if (!dropped_valid || extra[1] < 0 || extra[2] < 0)
        throw file_error(path, "per-view record of view " + std::to_string(v) + " is invalid");
      data.energy[v] = extra[1];
      data.squared_error[v] = extra[2];
    }
    data.dropped[v] = static_cast<int>(extra[0]);
  }
  return data;
}

}  // namespace vkbtf
