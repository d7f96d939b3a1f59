// Options of every `vkbtf` subcommand and the functions that run them. The CLI11 definitions live
// in cli.cpp alone (CLI11 is heavy to compile); each command is a plain function of its options.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/arguments.hpp"
#include "app/render_command.hpp"
#include "synth/synthesize.hpp"

namespace vkbtf::cli {

struct GenerateOptions {
  std::string material;
  int size = 64;
  std::uint32_t seed = 1;
  std::string sampling = "bonn81";
  std::string format = "png";
  std::string backend = "gpu";
  std::string lighting = "measured";  // measured | direct
  double camera_blur = 0;             // σ of the camera's Gaussian point spread, texels
  std::string out;
};

struct InfoOptions {
  bool device = false;
  std::string file;
};

struct BenchOptions {
  std::string out_json = "bench.json";
  bool quick = false;
  std::string compression_table;  // write the error-vs-C table (Markdown) here instead of the benchmark
  int table_size = 64;
  std::string only;  // "render", "compress", "realism", "generate" or "gltf": those rows only; empty: every stage
  std::string lighting = "measured";  // the realism rows' lighting model
  double camera_blur = 0;             // and camera blur
};

int run_generate(const GenerateOptions& o);
int run_info(const InfoOptions& o);
int run_bench(const BenchOptions& o);
int run_compression_table(const BenchOptions& o);

}  // namespace vkbtf::cli

namespace vkbtf::cli {

struct CompressCliOptions {
  std::string input;
  int components = 5;
  std::string out;
  std::string report;
  std::string backend = "auto";
  std::string storage = "half";
  bool verify = false;
};

struct DecompressOptions {
  std::string input;
  std::string view;   // "THETA,PHI"
  std::string light;  // "THETA,PHI"
  bool all = false;
  std::string format = "exr";  // for --all: png | png16 | exr
  std::string size;            // WxH: evaluate a tile set's hashed tiling at that size
  std::uint64_t seed = 0;      // the tiling's hash seed (default: the tile set's)
  bool seed_given = false;
  std::string out;
};

struct ConvertOptions {
  std::string input;
  std::string out;
  std::string to;              // for .btf outputs: dfmf | pvf (default dfmf)
  std::string format = "exr";  // for folder outputs: png | png16 | exr
  int components = 5;          // for raw → compressed
};

int run_compress(const CompressCliOptions& o);
int run_decompress(const DecompressOptions& o);
int run_convert(const ConvertOptions& o);

// synthesize and tile
// The engine's settings with the engine's defaults (tile size, overlap and ε "auto"); the
// options given as names are strings here and converted by run_synthesize.
struct SynthesizeOptions {
  std::string input;
  std::string out;
  synth::SynthesizeOptions settings;  // view_weights and backend are taken from the strings below
  std::string view_weights = synth::to_string(synth::SynthesizeOptions{}.view_weights);
  std::string backend = to_string(synth::SynthesizeOptions{}.backend);
  std::string report;
};

struct TileOptions {
  std::string input;
  std::string size;  // WxH
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
};

int run_synthesize(const SynthesizeOptions& o);
int run_tile(const TileOptions& o);

// vkbtf render: the options are the application layer's (app/render_command.hpp).
using RenderOptions = app::RenderOptions;
// The validators of its arguments (CLI11 checks in cli_app.cpp), from the application layer.
using app::check_render_background;
using app::check_render_camera;
using app::check_render_light;
using app::check_render_numbers;
using app::check_render_size;
int run_render(const RenderOptions& o);

// vkbtf generate-mesh: the procedural vase (io/mesh_vase.hpp) as a .glb with a node transform.
struct GenerateMeshOptions {
  std::string out;
  int around = 192, along = 96;
};
int run_generate_mesh(const GenerateMeshOptions& o);

// vkbtf generate-env: the project's procedural environments (render/environment.hpp) as EXR.
struct GenerateEnvOptions {
  std::string out;
  std::string kind = "sky";  // sky | studio
  int width = 512;
};
int run_generate_env(const GenerateEnvOptions& o);

}  // namespace vkbtf::cli
