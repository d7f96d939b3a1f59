// `vkbtf compress`, `decompress` and `convert`: per-view PCA of any readable BTF into the vkbtf
// compressed file, images back out of it, and conversions between the BTF forms.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "btf/dfmf.hpp"
#include "btf/image_folder.hpp"
#include "commands.hpp"
#include "compress/compressed_file.hpp"
#include "compress/open_input.hpp"
#include "compress/pca.hpp"
#include "compress/pvf.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "gpu/context.hpp"
#include "io/image_io.hpp"
#include "synth/tiling_output.hpp"
#include "synth/tileset_file.hpp"

namespace fs = std::filesystem;

namespace vkbtf::cli {

namespace {

Direction parse_direction(const std::string& text, const char* what) {
  double theta = 0, phi = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf%c", &theta, &phi, &tail) != 2 || !std::isfinite(theta) || !std::isfinite(phi))
    throw Error(std::string("--") + what + " '" + text + "': expected THETA,PHI in degrees");
  return {theta, phi};
}

std::string describe(const Direction& d) {
  char b[64];
  std::snprintf(b, sizeof b, "%g,%g", d.theta_deg, d.phi_deg);
  return b;
}

std::size_t match_direction(const DirectionSet& set, const Direction& want, const fs::path& file, const char* what) {
  if (auto i = set.find(want.theta_deg, want.phi_deg, 0.05)) return *i;
  throw file_error(file, std::string("has no sampled ") + what + " direction at " + describe(want) +
                             " (within 0.05°); the nearest is " + describe(set[set.nearest(want)]));
}

ImageFolderFormat folder_format(const std::string& f) {
  if (f == "png") return ImageFolderFormat::Png8;
  if (f == "png16") return ImageFolderFormat::Png16;
  return ImageFolderFormat::Exr32;
}

// Writes one image by the output's extension (.png 8-bit sRGB, .exr 32-bit float), atomically.
void write_image_by_extension(const fs::path& out, const Image& image) {
  const std::string ext = out.extension().string();
  if (ext != ".png" && ext != ".exr") throw file_error(out, "unknown image extension (expected .png or .exr)");
  AtomicOutput file(out);
  if (ext == ".png") write_png(file.temp_path(), image, 8, 6);
  else write_exr(file.temp_path(), image, false);
  file.commit();
}

// Streams every view of `source` into `sink`, with progress.
void copy_views(BtfSource& source, BtfSink& sink, const std::string& label) {
  const BtfInfo& info = source.info();
  Progress progress(label, info.views.size(), "views");
  for (std::size_t v = 0; v < info.views.size(); ++v) {
    sink.write_view(v, source.read_view(v));
    progress.advance();
  }
  progress.finish();
  sink.finish();
}

CompressReport compress_to(BtfSource& source, const fs::path& input, const fs::path& out, int components,
                           const std::string& backend, const std::string& storage, bool verify = false) {
  CompressOptions opts;
  opts.components = components;
  opts.storage = storage_from_string(storage);
  opts.backend = backend_from_string(backend);
  opts.verify = verify;
  try {
    check_components(components, source.info().lights.size());
  } catch (const Error& e) {
    throw file_error(input, e.what());
  }
  std::unique_ptr<gpu::Context> ctx;
  if (opts.backend == Backend::Gpu) {  // auto opens the device itself, and falls back to the CPU without one
    ctx = gpu::Context::create();
    opts.gpu_context = ctx.get();
  }
  Progress progress("compress", source.info().views.size(), "views");
  return compress_btf_to_file(source, opts, out, &progress);
}

}  // namespace

int run_compress(const CompressCliOptions& o) {
  if (!o.report.empty() && fs::path(o.report).extension() != ".json")
    throw file_error(o.report, "the report is JSON: give a .json path");
  if (fs::path(o.out).extension() != ".exr") throw file_error(o.out, "the compressed file is OpenEXR: give a .exr path");
  auto source = open_btf_input(o.input);
  if (!o.report.empty()) {
    AtomicOutput probe(o.report);  // an unwritable report path fails before the work
  }
  const CompressReport report = compress_to(*source, o.input, o.out, o.components, o.backend, o.storage, o.verify);
  std::fputs(report.to_table().c_str(), stdout);
  if (!o.report.empty()) {
    const std::string json = report.to_json();
    write_file_atomically(o.report, json.data(), json.size());
  }
  return 0;
}

int run_decompress(const DecompressOptions& o) {
  if (o.all) {
    CompressedBtfSource source(o.input);
    if (!source.info().views.integer_angles() || !source.info().lights.integer_angles())
      throw file_error(o.input, "has non-integer direction angles, which image-folder names cannot carry; use "
                                "`vkbtf convert " + o.input + " OUT.btf` instead");
    ImageFolderWriter writer(o.out, source.info(), folder_format(o.format));
    copy_views(source, writer, "decompress");
    return 0;
  }
  if (o.view.empty() || o.light.empty()) throw Error("decompress: give --view and --light, or --all");
  if (synth::is_tile_set_file(o.input)) {
    if (o.size.empty()) throw file_error(o.input, "is a tile set: give --size WxH to evaluate its tiling");
    int width = 0, height = 0, consumed = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d%n", &width, &height, &consumed) != 2 ||
        consumed != static_cast<int>(o.size.size()))
      throw Error("--size must be WxH (e.g. 512x512), not '" + o.size + "'");
    const synth::TileSet tiles(o.input);
    synth::check_tiling_size(o.out, width, height);
    const std::size_t v = match_direction(tiles.header().views, parse_direction(o.view, "view"), o.input, "view");
    const std::size_t l = match_direction(tiles.header().lights, parse_direction(o.light, "light"), o.input, "light");
    write_image_by_extension(o.out, synth::evaluate_tiling(tiles, width, height, o.seed_given ? o.seed : tiles.seed(), v, l));
    return 0;
  }
  if (!o.size.empty()) throw file_error(o.input, "--size applies to tile sets only; this is not one");
  CompressedBtf file(o.input);
  const std::size_t v = match_direction(file.info().views, parse_direction(o.view, "view"), o.input, "view");
  const std::size_t l = match_direction(file.info().lights, parse_direction(o.light, "light"), o.input, "light");
  write_image_by_extension(o.out, file.reconstruct(v, l));
  return 0;
}

int run_convert(const ConvertOptions& o) {
  const BtfFileKind in_kind = detect_btf_kind(o.input);
  const fs::path out = o.out;
  const std::string ext = out.extension().string();
  if (ext == ".exr") {
    if (in_kind == BtfFileKind::Pvf) {
      convert_pvf_to_compressed(o.input, out);  // lossless
      return 0;
    }
    auto source = open_btf_input(o.input);
    std::fputs(compress_to(*source, o.input, out, o.components, "auto", "half").to_table().c_str(), stdout);
    return 0;
  }
  if (ext == ".btf") {
    const std::string to = o.to.empty() ? "dfmf" : o.to;
    if (to == "pvf") {
      if (in_kind != BtfFileKind::Compressed)
        throw file_error(o.input, "PVF output needs a vkbtf compressed input (compress it first): it is a " + to_string(in_kind));
      convert_compressed_to_pvf(o.input, out);  // lossless
      return 0;
    }
    auto source = open_btf_input(o.input);
    DfmfWriter writer(out, source->info());
    copy_views(*source, writer, "convert");
    return 0;
  }
  if (!ext.empty()) throw file_error(out, "unknown output extension '" + ext + "' (expected .exr, .btf or a folder)");
  auto source = open_btf_input(o.input);
  ImageFolderWriter writer(out, source->info(), folder_format(o.format));
  copy_views(*source, writer, "convert");
  return 0;
}

}  // namespace vkbtf::cli
