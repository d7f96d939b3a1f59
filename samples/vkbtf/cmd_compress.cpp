// `vkbtf compress`, `decompress` and `convert`: per-view PCA of any readable BTF into the vkbtf
// compressed file, images back out of it, and conversions between the BTF forms.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/arguments.hpp"
#include "app/compress_command.hpp"
#include "app/display.hpp"
#include "app/material_file.hpp"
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

ImageFolderFormat folder_format(const std::string& f) {
  if (f == "png") return ImageFolderFormat::Png8;
  if (f == "png16") return ImageFolderFormat::Png16;
  return ImageFolderFormat::Exr32;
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

}  // namespace

int run_compress(const CompressCliOptions& o) {
  if (!o.report.empty() && fs::path(o.report).extension() != ".json")
    throw file_error(o.report, "the report is JSON: give a .json path");
  if (fs::path(o.out).extension() != ".exr")
    throw file_error(o.out, "the compressed file is OpenEXR: give a .exr path");
  auto source = open_btf_input(o.input);
  if (!o.report.empty()) {
    AtomicOutput probe(o.report);  // an unwritable report path fails before the work
  }
  const CompressReport report =
      app::compress_source(*source, o.input, o.out, o.components, o.backend, o.storage, o.verify);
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
      throw file_error(o.input,
                       "has non-integer direction angles, which image-folder names cannot carry; use "
                       "`vkbtf convert " +
                           o.input + " OUT.btf` instead");
    ImageFolderWriter writer(o.out, source.info(), folder_format(o.format));
    copy_views(source, writer, "decompress");
    return 0;
  }
  if (o.view.empty() || o.light.empty()) throw Error("decompress: give --view and --light, or --all");
  app::DecompressRequest request;
  request.out = o.out;
  request.seed = o.seed;
  request.seed_given = o.seed_given;
  app::MaterialFile file;
  file.path = o.input;
  if (synth::is_tile_set_file(o.input)) {
    if (o.size.empty()) throw file_error(o.input, "is a tile set: give --size WxH to evaluate its tiling");
    if (!app::parse_size(o.size, request.width, request.height))
      throw Error("--size must be WxH (e.g. 512x512), not '" + o.size + "'");
    file.tiles = std::make_unique<synth::TileSet>(o.input);
    synth::check_tiling_size(o.out, request.width, request.height);
  } else {
    if (!o.size.empty()) throw file_error(o.input, "--size applies to tile sets only; this is not one");
    file.compressed = std::make_unique<CompressedBtf>(o.input);
  }
  request.view = app::parse_direction(o.view, "view");
  (void)app::match_direction(file.views(), request.view, o.input, "view");
  request.light = app::parse_direction(o.light, "light");
  app::write_image_by_extension(o.out, app::decompress_image(file, request));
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
    std::fputs(app::compress_source(*source, o.input, out, o.components, "auto", "half").to_table().c_str(), stdout);
    return 0;
  }
  if (ext == ".btf") {
    const std::string to = o.to.empty() ? "dfmf" : o.to;
    if (to == "pvf") {
      if (in_kind != BtfFileKind::Compressed)
        throw file_error(
            o.input, "PVF output needs a vkbtf compressed input (compress it first): it is a " + to_string(in_kind));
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
