// OpenEXR reading (RGB, XYZ or Y channels, any pixel type, converted to float by the library) and
// writing (RGB float or half). OpenEXR exceptions become vkbtf::Error naming the file.
#include "io/exr_io.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include "core/error.hpp"
#include "io/image_common.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

Image read_exr_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw file_error(path, fs::exists(path, ec) ? "is not a regular file" : "no such file");
  Image img;
  bool xyz = false;
  try {
    check_exr_attribute_sizes(path, fs::file_size(path));
    // The library's own header check then refuses data windows past vkbtf's limits before it
    // allocates line-offset tables for them.
    Imf::Header::setMaxImageSize(static_cast<int>(kMaxImageSide), static_cast<int>(kMaxImageSide));
    Imf::Header::setMaxTileSize(static_cast<int>(kMaxImageSide), static_cast<int>(kMaxImageSide));
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const long long w = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long h = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    check_image_dimensions(path, w, h);
    // OpenEXR's lossless codecs (zlib, RLE, PIZ) stay far below 4096:1 on 8-bit-equivalent data.
    check_plausible_size(path, "an OpenEXR file", w, h, static_cast<std::size_t>(fs::file_size(path)), 4096);
    const Imf::ChannelList& ch = file.header().channels();
    const char* names[3] = {"R", "G", "B"};
    bool grey = false;
    if (!(ch.findChannel("R") && ch.findChannel("G") && ch.findChannel("B"))) {
      if (ch.findChannel("X") && ch.findChannel("Y") && ch.findChannel("Z")) {
        names[0] = "X", names[1] = "Y", names[2] = "Z";
        xyz = true;
      } else if (ch.findChannel("Y")) {
        grey = true;
      } else {
        std::string list;
        for (auto it = ch.begin(); it != ch.end(); ++it) list += std::string(list.empty() ? "" : ",") + it.name();
        throw file_error(path, "OpenEXR has no R,G,B, X,Y,Z or Y channels (has " + list + ")");
      }
    }
    img = Image(static_cast<int>(w), static_cast<int>(h));
    Imf::FrameBuffer fb;
    const std::size_t px = 3 * sizeof(float);
    for (int c = 0; c < 3; ++c) {
      char* base = reinterpret_cast<char*>(img.rgb.data() + c);
      fb.insert(grey ? (c == 0 ? "Y" : "") : names[c],
                Imf::Slice::Make(Imf::FLOAT, base, dw, px, px * static_cast<std::size_t>(w)));
      if (grey) break;
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    if (grey)
      for (std::size_t i = 0; i < img.texels(); ++i) img.rgb[3 * i + 1] = img.rgb[3 * i + 2] = img.rgb[3 * i];
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw file_error(path, std::string("corrupt or unreadable OpenEXR (") + e.what() + ")");
  }
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      float* p = img.at(x, y);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw file_error(path, "contains NaN/Inf at (" + std::to_string(x) + "," + std::to_string(y) + ")");
      if (xyz) {
        double c[3] = {p[0], p[1], p[2]};
        xyz_d65_to_linear_srgb(c);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<float>(c[k]);
      }
    }
  return img;
}

void write_exr_file(const fs::path& path, const Image& image, bool half) {
  check_image_dimensions(path, image.width, image.height);
  VKBTF_CHECK(image.rgb.size() == image.texels() * 3, path.string() << ": image buffer does not match its size");
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    const Imf::PixelType type = half ? Imf::HALF : Imf::FLOAT;
    VKBTF_CHECK(image.alpha.empty() || image.alpha.size() == image.texels(),
                path.string() << ": alpha channel does not match the image size");
    const char* names[3] = {"R", "G", "B"};
    for (const char* n : names) header.channels().insert(n, Imf::Channel(type));
    if (!image.alpha.empty()) header.channels().insert("A", Imf::Channel(Imf::FLOAT));
    std::vector<Imath::half> halves;
    Imf::FrameBuffer fb;
    if (half) {
      halves.resize(image.rgb.size());
      for (std::size_t i = 0; i < halves.size(); ++i) halves[i] = Imath::half(image.rgb[i]);
    }
    const std::size_t elem = half ? sizeof(Imath::half) : sizeof(float);
    char* base =
        half ? reinterpret_cast<char*>(halves.data()) : reinterpret_cast<char*>(const_cast<float*>(image.rgb.data()));
    for (int c = 0; c < 3; ++c)
      fb.insert(names[c],
                Imf::Slice(type, base + c * elem, 3 * elem, 3 * elem * static_cast<std::size_t>(image.width)));
    if (!image.alpha.empty())
      fb.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(image.alpha.data())),
                                sizeof(float), sizeof(float) * static_cast<std::size_t>(image.width)));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw file_error(path, std::string("cannot write OpenEXR (") + e.what() + ")");
  }
}

}  // namespace vkbtf
