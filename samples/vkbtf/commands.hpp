// Options of every `vkbtf` subcommand and the functions that run them. The CLI11 definitions live
// in cli.cpp alone (CLI11 is heavy to compile); each command is a plain function of its options.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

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
  std::string to;               // for .btf outputs: dfmf | pvf (default dfmf)
  std::string format = "exr";   // for folder outputs: png | png16 | exr
  int components = 5;           // for raw → compressed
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

// vkbtf render.
struct RenderOptions {
  std::string material;
  std::string mesh = "builtin:sphere";
  std::string mapping = "auto";  // auto | uv | triplanar (io/mesh.hpp MeshMapping)
  std::string size = "128x128";                 // WxH
  std::string camera;                           // AZ,EL[,DIST|auto]; empty: framed (render/framing.hpp)
  std::string target;                           // X,Y,Z; empty: the centre of the mesh's bounds
  std::string background = "grey";             // PNG: grey | black | white | transparent | R,G,B
  std::string report;                           // a .json file: bounds, camera, lights, coverage
  bool quiet = false;                           // -q: no description line on stderr
  std::vector<std::string> lights;              // dir:AZ,EL[,I] | point:X,Y,Z[,I]
  double uv_scale = 0.0;                        // 0: not given (physical size from the file, else 1)
  double uv_rotate = 0.0;
  double exposure = 0.0;                        // stops, PNG only
  std::string tone_map = "clamp";               // clamp | reinhard, PNG only
  bool nearest_mip_level = false;               // RendererOptions::nearest_mip_level
  std::string shading = "deferred";             // deferred | forward (SceneParams::Shading)
  std::string light_blend = "cosine";           // cosine | paper (render::LightBlend)
  bool texture_space = false;
  std::string view = "0,0";                     // THETA,PHI (texture space)
  std::string out;
};
// Empty when the value parses, else the problem (CLI11 validators of `vkbtf render`).
// Comma-separated finite numbers; false when any item is not one.
bool parse_number_list(const std::string& text, std::vector<double>& out);
std::string check_render_size(const std::string& value);
std::string check_render_numbers(const std::string& value, int min_count, int max_count);
std::string check_render_light(const std::string& value);
std::string check_render_camera(const std::string& value);
std::string check_render_background(const std::string& value);
int run_render(const RenderOptions& o);

// vkbtf generate-mesh: the procedural vase (io/mesh_vase.hpp) as a .glb with a node transform.
struct GenerateMeshOptions {
  std::string out;
  int around = 192, along = 96;
};
int run_generate_mesh(const GenerateMeshOptions& o);

}  // namespace vkbtf::cli
