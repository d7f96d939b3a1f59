// Writes the seed corpus of every fuzz target, made by the project's own writers, into
// OUT/<target>/: tiny DFMF files (DfmfWriter), PVF (convert_compressed_to_pvf, PvfWriter),
// compressed files (compress_btf_to_file of the DFMF seeds), tile sets (TileSetWriter), glTF
// (built-in meshes, seed_gltf.cpp), RGBE (encode_rgbe), PNG and EXR (write_png, write_exr), JPEG
// (stb_image_write), image-folder names and command lines of every subcommand.
// Usage: vkbtf_fuzz_seeds OUT
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include "btf/dfmf.hpp"
#include "btf/image_folder.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pvf.hpp"
#include "io/image_io.hpp"
#include "io/rgbe.hpp"
#include "seed_gltf.hpp"
#include "synth/tileset_file.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;

namespace {

Image pattern(int w, int h, float scale) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = scale * static_cast<float>((i * 37) % 101) / 100.0f;
  return img;
}

void write_text(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

void write_bytes(const fs::path& p, const std::vector<std::uint8_t>& b) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

void dfmf_seed(const fs::path& file, int size, std::vector<Direction> views, std::vector<Direction> lights) {
  BtfInfo info;
  info.width = info.height = size;
  info.views = DirectionSet("seed views", std::move(views));
  info.lights = DirectionSet("seed lights", std::move(lights));
  DfmfWriter writer(file, info);
  for (std::size_t v = 0; v < info.views.size(); ++v) {
    std::vector<Image> images;
    for (std::size_t l = 0; l < info.lights.size(); ++l) images.push_back(pattern(size, size, 1.0f + float(v + l)));
    writer.write_view(v, images);
  }
  writer.finish();
}

void compressed_seed(const fs::path& dfmf, const fs::path& out, int components, Storage storage) {
  DfmfSource source(dfmf);
  CompressOptions options;
  options.components = components;
  options.storage = storage;
  options.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(source, options, out);
}

// A tile set of T = 4 (16 × 16 atlas) with smooth layers, like the tile-set writer's own tests.
void tileset_seed(const fs::path& out, std::size_t views, std::size_t lights, int components, Storage storage) {
  synth::TileSetHeader h;
  h.tile_size = 4;
  h.overlap = 0;
  h.epsilon = 0.1;
  h.seed = 7;
  h.diamonds.horizontal = {synth::Texel{2, 2}, synth::Texel{3, 4}};
  h.diamonds.vertical = {synth::Texel{4, 3}, synth::Texel{2, 4}};
  h.exemplar_width = h.exemplar_height = 6;
  std::vector<Direction> v_dirs, l_dirs;
  for (std::size_t v = 0; v < views; ++v) v_dirs.push_back({30.0 * double(v), 90.0 * double(v)});
  for (std::size_t l = 0; l < lights; ++l) l_dirs.push_back({20.0 * double(l), 45.0 * double(l)});
  h.views = DirectionSet("seed views", std::move(v_dirs));
  h.lights = DirectionSet("seed lights", std::move(l_dirs));
  h.components = components;
  h.storage = storage;
  h.source = "seed.exr";
  h.source_btf = "seed.btf";
  h.settings = "{}";
  for (std::size_t i = 0; i < views * lights * std::size_t(components); ++i)
    h.weights.push_back(0.25f * float(i % 7) - 0.5f);
  for (std::size_t v = 0; v < views; ++v) {
    for (std::size_t l = 0; l < lights; ++l) h.eigenvalues.push_back(double(lights - l) * 0.5);
    h.dropped.push_back(0);
  }
  synth::TileSetWriter writer(out, h);
  const std::size_t p = 16 * 16 * 3;
  for (std::size_t v = 0; v < views; ++v) {
    synth::AtlasLayers layers;
    for (std::size_t i = 0; i < p; ++i) layers.mean.push_back(0.5f + 0.01f * float((i + v) % 13));
    for (std::size_t i = 0; i < p * std::size_t(components); ++i)
      layers.eigen.push_back(0.02f * float((i * 5) % 9) - 0.08f);
    writer.write_view(v, layers);
  }
  (void)writer.commit();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vkbtf_fuzz_seeds OUT\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* t :
       {"dfmf", "pvf", "compressed", "tileset", "gltf", "rgbe", "png", "jpeg", "exr", "folder_names", "cli"})
    fs::create_directories(out / t);

  dfmf_seed(out / "dfmf" / "one.btf", 2, {{0, 0}}, {{0, 0}});
  dfmf_seed(out / "dfmf" / "rows_small.btf", 4, {{0, 0}, {30, 90}}, {{0, 0}, {45, 180}});
  dfmf_seed(out / "dfmf" / "rows_large.btf", 2, {{0, 0}, {30, 0}, {60, 270}}, {{0, 0}, {15, 45}});

  compressed_seed(out / "dfmf" / "rows_small.btf", out / "compressed" / "half.exr", 1, Storage::Half);
  compressed_seed(out / "dfmf" / "rows_large.btf", out / "compressed" / "float.exr", 1, Storage::Float);
  convert_compressed_to_pvf(out / "compressed" / "half.exr", out / "pvf" / "two_views.btf");
  convert_compressed_to_pvf(out / "compressed" / "float.exr", out / "pvf" / "three_views.btf");
  tileset_seed(out / "tileset" / "half.exr", 1, 2, 1, Storage::Half);
  tileset_seed(out / "tileset" / "float.exr", 2, 2, 1, Storage::Float);
  fuzz::write_gltf_seeds(out / "gltf");

  write_bytes(out / "rgbe" / "flat.hdr", encode_rgbe(pattern(3, 2, 4.0f)));
  write_bytes(out / "rgbe" / "rle.hdr", encode_rgbe(pattern(16, 3, 0.5f)));
  std::vector<std::uint8_t> transposed = encode_rgbe(pattern(3, 2, 1.0f));
  const std::string from = "-Y 2 +X 3", to = "+X 3 -Y 2";
  std::string text(transposed.begin(), transposed.end());
  if (auto at = text.find(from); at != std::string::npos) text.replace(at, from.size(), to);
  write_text(out / "rgbe" / "transposed.hdr", text);

  write_png(out / "png" / "rgb8.png", pattern(5, 3, 1.0f), 8, 6);
  write_png(out / "png" / "rgb16.png", pattern(4, 4, 1.0f), 16, 1);
  write_png(out / "png" / "stored.png", pattern(3, 2, 1.0f), 8, 0);

  std::vector<unsigned char> px(8 * 8 * 3);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<unsigned char>(i * 29);
  stbi_write_jpg((out / "jpeg" / "q90.jpg").c_str(), 8, 8, 3, px.data(), 90);
  stbi_write_jpg((out / "jpeg" / "grey.jpg").c_str(), 4, 4, 1, px.data(), 50);

  write_exr(out / "exr" / "float.exr", pattern(3, 2, 2.0f), false);
  write_exr(out / "exr" / "half.exr", pattern(4, 4, 0.25f), true);

  write_text(out / "folder_names" / "bonn.txt",
             ImageFolderWriter::image_file_name({30, 60}, {15, 0}, ImageFolderFormat::Png8) + "\n" +
                 ImageFolderWriter::image_file_name({0, 0}, {75, 330}, ImageFolderFormat::Exr32) + "\n");
  write_text(out / "folder_names" / "utia.txt",
             "tv030_pv060_tl015_pl000.jpg\nTL1.PNG\nimage tl75 pl 330 tv0 pv0.hdr\n");

  const std::string nul(1, '\0');
  // Byte 0 selects the subcommand in fuzz_cli.cpp's order (generate info compress decompress convert
  // bench synthesize tile render, then none); NUL bytes separate the arguments.
  const auto cli_seed = [&](const char* name, int selector, std::vector<std::string> args) {
    std::string bytes(1, static_cast<char>(selector));
    for (std::size_t i = 0; i < args.size(); ++i) bytes += (i ? std::string(1, '\0') : std::string()) + args[i];
    write_text(out / "cli" / name, bytes);
  };
  cli_seed("generate.bin", 0, {"--material", "knit", "--size", "16", "--format", "btf", "--out", "a.btf"});
  cli_seed("info.bin", 1, {"--device", "folder"});
  cli_seed("compress.bin", 2, {"in.btf", "-c", "4", "--out", "c.exr", "--storage", "float", "--backend", "cpu"});
  cli_seed("decompress.bin", 3, {"c.exr", "--view", "30,90", "--light", "0,0", "--out", "i.exr"});
  cli_seed("decompress_tiles.bin", 3,
           {"t.exr", "--all", "--size", "64x32", "--seed", "9", "--format", "png16", "--out", "d"});
  cli_seed("convert.bin", 4, {"c.exr", "p.btf", "--to", "pvf", "--format", "png"});
  cli_seed("bench.bin", 5, {"--quick", "--json=x.json", "--table-size", "16"});
  cli_seed("synthesize.bin", 6,
           {"c.exr", "--out", "t.exr", "--tile-size", "16", "--overlap", "2", "--epsilon", "0.2", "--tries", "8",
            "--feather", "1", "--view-weights", "solid-angle"});
  cli_seed("tile.bin", 7, {"t.exr", "--size", "64x64", "--seed", "3", "--out", "o.exr"});
  cli_seed("render.bin", 8,
           {"--material", "c.exr", "--mesh", "builtin:torus", "--size", "64x48", "--camera", "30,20,3", "--light",
            "dir:10,40,2", "--light", "point:1,2,3", "--tone-map", "reinhard", "--out", "r.png"});
  cli_seed("render_texture.bin", 8,
           {"--material", "c.exr", "--texture-space", "--view", "30,0", "--light", "45,90", "--uv-scale", "2", "--out",
            "r.exr"});
  cli_seed("help.bin", 9, {"--help"});
  cli_seed("version.bin", 9, {"-q", "--version"});
  std::printf("seeds written to %s\n", out.c_str());
  return 0;
}
