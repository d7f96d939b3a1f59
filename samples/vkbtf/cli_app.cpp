// The CLI11 definition of every `vkbtf` subcommand and option, and the parse that fills CommandLine.
#include "cli_app.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "vkbtf_version.hpp"

namespace vkbtf::cli {
namespace {

// CLI11 reads "nan" and "inf" as numbers, and NaN passes its range checks: options that must be
// real numbers check this first.
const CLI::Validator kFinite(
    [](std::string& v) {
      double x = 0;
      return CLI::detail::lexical_cast(v, x) && std::isfinite(x) ? std::string()
                                                                 : "value " + v + " is not a finite number";
    },
    "FINITE");

// `vkbtf generate`: its options bound to CommandLine.
CLI::App* add_generate_command(CLI::App& app, CommandLine& line) {
  GenerateOptions& gen = line.generate;
  auto* generate = app.add_subcommand("generate", "Render a procedural material for every view and light direction");
  generate->add_option("--material", gen.material, "knit | leather | pebbles | weave")
      ->required()
      ->check(CLI::IsMember({"knit", "leather", "pebbles", "weave"}));
  generate->add_option("--size", gen.size, "Width and height in texels")->required()->check(CLI::Range(4, 4096));
  generate->add_option("--seed", gen.seed, "Seed of the procedural field")->capture_default_str();
  generate->add_option("--sampling", gen.sampling, "Direction sampling")
      ->capture_default_str()
      ->check(CLI::IsMember({"bonn81", "ubo151", "test13"}));
  generate->add_option("--format", gen.format, "png (8-bit sRGB) | png16 | exr (32-bit float) | btf (Bonn DFMF)")
      ->capture_default_str()
      ->check(CLI::IsMember({"png", "png16", "exr", "btf"}));
  generate
      ->add_option("--backend", gen.backend,
                   "gpu (compute shaders) | cpu (reference) | auto (gpu on a hardware GPU, cpu on a software device)")
      ->capture_default_str()
      ->check(CLI::IsMember({"gpu", "cpu", "auto"}));
  generate
      ->add_option("--lighting", gen.lighting,
                   "measured (a lamp of finite size and one bounce of indirect light) | direct (a point lamp, "
                   "no indirect light: hard black shadows, for stress tests)")
      ->capture_default_str()
      ->check(CLI::IsMember({"measured", "direct"}));
  generate->add_option("--camera-blur", gen.camera_blur, "σ of a Gaussian camera blur in texels, 0 … 0.7 (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.7));
  generate->add_option("--out", gen.out, "Output folder, or FILE.btf with --format btf")->required();
  return generate;
}

// `vkbtf info`: its options bound to CommandLine.
CLI::App* add_info_command(CLI::App& app, CommandLine& line) {
  InfoOptions& info = line.info;
  auto* info_cmd = app.add_subcommand("info", "Describe the Vulkan device or a BTF file");
  info_cmd->add_flag("--device", info.device, "Print the device, driver, API version and the limits vkbtf relies on");
  info_cmd->add_option("file", info.file, "A BTF file or image folder, a compressed file or a tile set");
  return info_cmd;
}

// `vkbtf compress`: its options bound to CommandLine.
CLI::App* add_compress_command(CLI::App& app, CommandLine& line) {
  CompressCliOptions& comp = line.compress;
  auto* compress = app.add_subcommand("compress", "Per-view PCA of a BTF into a vkbtf compressed file");
  compress->add_option("input", comp.input, "Image folder or Bonn .btf (DFMF or PVF)")->required();
  compress->add_option("--components,-c", comp.components, "Principal components per view, 1..L-1")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  compress->add_option("--out", comp.out, "The compressed file, FILE.exr")->required();
  compress->add_option("--report", comp.report, "Write the error report as JSON");
  compress
      ->add_option("--backend", comp.backend,
                   "auto (compute shaders on a hardware GPU, CPU kernels on a software device) | gpu | cpu")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "gpu", "cpu"}));
  compress->add_flag("--verify", comp.verify,
                     "Rebuild every image from what is stored for the report (else: per-image errors from the Gram, "
                     "PSNR on a sample)");
  compress->add_option("--storage", comp.storage, "half | float")
      ->capture_default_str()
      ->check(CLI::IsMember({"half", "float"}));
  return compress;
}

// `vkbtf decompress`: its options bound to CommandLine.
CLI::App* add_decompress_command(CLI::App& app, CommandLine& line) {
  DecompressOptions& dec = line.decompress;
  auto* decompress = app.add_subcommand("decompress", "Images out of a compressed file");
  decompress->add_option("input", dec.input, "A vkbtf compressed file")->required();
  decompress->add_option("--view", dec.view, "THETA,PHI of a sampled view (degrees)");
  decompress->add_option("--light", dec.light, "THETA,PHI of a sampled light (degrees)");
  decompress->add_flag("--all", dec.all, "Write every image into a folder in the Bonn naming");
  decompress->add_option("--format", dec.format, "With --all: png | png16 | exr")
      ->capture_default_str()
      ->check(CLI::IsMember({"png", "png16", "exr"}));
  decompress->add_option("--size", dec.size, "WxH: for a tile set, evaluate its hashed tiling at this size");
  decompress->add_option("--seed", dec.seed, "With --size: the tiling's seed (default: the tile set's)");
  decompress->add_option("--out", dec.out, "IMAGE.png|IMAGE.exr, or a folder with --all")->required();
  return decompress;
}

// `vkbtf convert`: its options bound to CommandLine.
CLI::App* add_convert_command(CLI::App& app, CommandLine& line) {
  ConvertOptions& conv = line.convert;
  auto* convert = app.add_subcommand("convert", "Convert between image folders, DFMF, PVF and vkbtf compressed files");
  convert->add_option("input", conv.input, "Image folder, .btf (DFMF or PVF) or vkbtf compressed .exr")->required();
  convert->add_option("output", conv.out, "A folder, FILE.btf or FILE.exr")->required();
  convert->add_option("--to", conv.to, "For .btf outputs: dfmf | pvf")->check(CLI::IsMember({"dfmf", "pvf"}));
  convert->add_option("--format", conv.format, "For folder outputs: png | png16 | exr")
      ->capture_default_str()
      ->check(CLI::IsMember({"png", "png16", "exr"}));
  convert->add_option("--components,-c", conv.components, "For raw input to .exr: components per view")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return convert;
}

// `vkbtf bench`: its options bound to CommandLine.
CLI::App* add_bench_command(CLI::App& app, CommandLine& line) {
  BenchOptions& bench = line.bench;
  auto* bench_cmd = app.add_subcommand("bench", "Measure every stage; print a table and write JSON");
  bench_cmd->add_option("--json", bench.out_json, "Where to write the JSON results")->capture_default_str();
  bench_cmd->add_flag("--quick", bench.quick, "Smaller sizes (a smoke run, not the figures)");
  bench_cmd
      ->add_option("--only", bench.only,
                   "Run one part only: render (the renderer's rows and its profile), compress (the PNG folder "
                   "and both compression rows), realism (near-black shares and compression of every "
                   "generated material), generate (the in-memory generator rows, both lighting models), "
                   "gltf (loading a 1-million-triangle .glb) or synthesis (the tile set's stages, the scorers "
                   "and the quality of every material)")
      ->check(CLI::IsMember({"render", "compress", "realism", "generate", "gltf", "synthesis"}));
  bench_cmd->add_option("--lighting", bench.lighting, "Lighting model of the realism rows: measured | direct")
      ->capture_default_str()
      ->check(CLI::IsMember({"measured", "direct"}));
  bench_cmd->add_option("--camera-blur", bench.camera_blur, "Camera blur σ (texels, 0 … 0.7) of the realism rows")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.7));
  bench_cmd->add_option("--compression-table", bench.compression_table,
                        "Instead: relative error and PSNR for C = 1..16 of every built-in material, as Markdown");
  bench_cmd->add_option("--table-size", bench.table_size, "Texels per side for --compression-table")
      ->capture_default_str()
      ->check(CLI::Range(8, 512));
  return bench_cmd;
}

// `vkbtf synthesize`: its options bound to CommandLine.
CLI::App* add_synthesize_command(CLI::App& app, CommandLine& line) {
  SynthesizeOptions& syn = line.synthesize;
  auto* synthesize = app.add_subcommand("synthesize", "Synthesize a Wang-tile set from a compressed BTF");
  synthesize->add_option("file", syn.input, "A compressed BTF (.exr)")->required();
  synthesize->add_option("--out", syn.out, "The tile-set file to write (.exr)")->required();
  // Tile size, overlap and ε are "auto" unless given (synth::resolve_synthesize_options, search.hpp).
  synth::SynthesizeOptions& ss = syn.settings;
  synthesize
      ->add_option("--tile-size", ss.tile_size,
                   "Tile size T, a power of two (auto: the largest T <= 64 and <= half the exemplar's smaller side)")
      ->default_str("auto")
      ->check(CLI::Range(4, 8192))
      ->check(CLI::Validator(
          [](std::string& v) {
            long n =
                0;  // CLI11's own conversion (it also reads 0x.., 0b..), so the check sees the value the option gets
            if (!CLI::detail::lexical_cast(v, n)) return "tile size " + v + " is not a number";
            return n > 0 && (n & (n - 1)) == 0 ? std::string() : "tile size " + v + " is not a power of two";
          },
          "POWER OF TWO"));
  synthesize->add_option("--overlap", ss.overlap, "Overlap band half-width, less than T/4 (auto: T/8)")
      ->default_str("auto")
      ->check(CLI::NonNegativeNumber);
  synthesize
      ->add_option_function<std::string>(
          "--epsilon",
          [&ss](const std::string& v) {
            double x = 0;  // the validator has read it, with the same conversion, as a finite positive number
            if (v == "auto" || !CLI::detail::lexical_cast(v, x)) ss.epsilon.reset();
            else ss.epsilon = x;
          },
          "Relative tolerance of the overlap error: a number > 0, or auto (the quarter of the candidate sets with the "
          "smallest error is accepted)")
      ->default_str("auto")
      ->check(CLI::Validator(
          [](std::string& v) {
            if (v == "auto") return std::string();
            double x = 0;
            if (!CLI::detail::lexical_cast(v, x)) return "epsilon " + v + " is neither auto nor a number";
            if (!std::isfinite(x)) return "value " + v + " is not a finite number";  // the wording of kFinite
            return x > 0 ? std::string() : "epsilon " + v + " must be greater than 0";
          },
          "auto|NUMBER > 0"));
  synthesize->add_option("--tries", ss.tries, "Candidate diamond sets")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 24));
  synthesize->add_option("--seed", ss.seed, "Seed of the candidate draws and of the default tiling")
      ->capture_default_str();
  synthesize->add_option("--feather", ss.feather, "Seam feathering radius in texels (0: hard seams)")
      ->capture_default_str()
      ->check(CLI::Range(0, 16));
  synthesize->add_option("--interiors", ss.interiors, "Give every tile an interior patch of its own (on | off)")
      ->capture_default_str();
  synthesize->add_option("--interior-tries", ss.interior_tries, "Candidate interior patches per tile")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 20));
  synthesize
      ->add_option("--edge-strip-tolerance", ss.edge_strip_tolerance,
                   "Score only diamond sets whose edge strips' gradient is within this relative tolerance of the "
                   "exemplar's (0: off)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  synthesize
      ->add_option("--edge-strip-direction-tolerance", ss.edge_strip_direction_tolerance,
                   "... and at each of the 16 quality view/light pairs, the decompressed image's strip gradient within "
                   "this relative tolerance of its mean (0: off)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  synthesize
      ->add_option("--seam-gradient-weight", ss.seam_gradient_weight,
                   "Weight of the seam cost's term that steers seams to texels of typical contrast (0: off)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  synthesize->add_option("--view-weights", syn.view_weights, "uniform (1/V) | solid-angle")
      ->capture_default_str()
      ->check(CLI::IsMember({"uniform", "solid-angle"}));
  synthesize
      ->add_option("--backend", syn.backend,
                   "The overlap scorer: gpu (compute shaders) | cpu (reference) | auto (gpu on a hardware GPU, "
                   "cpu on a software device)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "gpu", "cpu"}));
  synthesize->add_option("--report", syn.report, "Where to write the JSON report");
  return synthesize;
}

// `vkbtf tile`: its options bound to CommandLine.
CLI::App* add_tile_command(CLI::App& app, CommandLine& line) {
  TileOptions& tile = line.tile;
  auto* tile_cmd = app.add_subcommand("tile", "Materialise the hashed tiling of a tile set as a compressed BTF");
  tile_cmd->add_option("file", tile.input, "A tile-set file (.exr)")->required();
  tile_cmd->add_option("--size", tile.size, "Output size WxH in texels")->required();
  tile_cmd->add_option("--seed", tile.seed, "Seed of the tiling (default: the tile set's)");
  tile_cmd->add_option("--out", tile.out, "The compressed BTF to write (.exr)")->required();
  return tile_cmd;
}

// `vkbtf render`: its options bound to CommandLine.
CLI::App* add_render_command(CLI::App& app, CommandLine& line) {
  RenderOptions& render = line.render;
  auto* render_cmd = app.add_subcommand(
      "render",
      "Render a compressed BTF or tile set on a mesh, or in texture space, headless.\n"
      "World: glTF's convention, +Y up, +Z the front, units metres. By default the camera frames the\n"
      "mesh's bounds from the front (AZ 300, EL 25: 30 degrees to the +X side, slightly above) at the\n"
      "distance where the bounding sphere fits the 40-degree vertical field of view, and one directional\n"
      "light comes from the camera's side (40 degrees further round, 30 degrees higher). A light's\n"
      "intensity is the irradiance it delivers at normal incidence (point lights: at distance 1).\n"
      "Prints the bounds, the camera and the coverage on stderr (not with -q) and warns when the mesh\n"
      "covers no pixel, under 1 % or the whole image.");
  auto numbers = [](int lo, int hi) {
    return CLI::Validator([lo, hi](std::string& v) { return check_render_numbers(v, lo, hi); }, "NUMBERS");
  };
  render_cmd->add_option("--material", render.material, "Compressed BTF file (.exr)")->required();
  render_cmd
      ->add_option("--mesh", render.mesh,
                   "builtin:NAME or a glTF 2.0 file (.gltf, .glb) with KHR_draco_mesh_compression, "
                   "EXT_meshopt_compression, KHR_mesh_quantization; texture/material-only extensions are "
                   "ignored, others refused (docs/gltf.md)")
      ->capture_default_str();
  render_cmd
      ->add_option("--mapping", render.mapping,
                   "auto (the file's UVs; triplanar when a primitive has none) | uv | triplanar (three "
                   "planar projections in each node's space blended by the normal, 1 uv unit = 1 unit of node space)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "uv", "triplanar"}));
  render_cmd->add_option("--size", render.size, "Image size WxH")
      ->capture_default_str()
      ->check(CLI::Validator([](std::string& v) { return check_render_size(v); }, "WxH"));
  render_cmd
      ->add_option("--camera", render.camera,
                   "AZ,EL[,DIST|auto]: azimuth (0 looks from +X, 90 from -Z, 270 from +Z, the glTF front) and "
                   "elevation in degrees, distance in scene units from the target (omitted or auto: fitted to "
                   "the bounds); default: framed")
      ->check(CLI::Validator([](std::string& v) { return check_render_camera(v); }, "AZ,EL[,DIST]"));
  render_cmd->add_option("--target", render.target, "X,Y,Z the camera looks at (default: the centre of the bounds)")
      ->check(numbers(3, 3));
  render_cmd
      ->add_option("--background", render.background,
                   "PNG background: grey (linear 0.18), black, white, transparent (alpha = coverage) or R,G,B "
                   "(linear 0..1); EXR output is linear with an alpha (coverage) channel")
      ->capture_default_str()
      ->check(CLI::Validator([](std::string& v) { return check_render_background(v); }, "BACKGROUND"));
  render_cmd->add_option("--report", render.report,
                         "Write what was rendered (bounds, camera, lights, coverage) as JSON");
  render_cmd->add_option("--light", render.lights, "dir:AZ,EL[,INTENSITY] or point:X,Y,Z[,INTENSITY]; repeatable")
      ->check(CLI::Validator([](std::string& v) { return check_render_light(v); }, "LIGHT"));
  render_cmd
      ->add_option("--uv-scale", render.uv_scale,
                   "Material repeats per mesh uv unit (default: from the file's texel size where known, "
                   "world units being metres; else 1)")
      ->check(kFinite)
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--uv-rotate", render.uv_rotate, "Material rotation on the surface, degrees")
      ->capture_default_str()
      ->check(kFinite);
  render_cmd->add_option("--exposure", render.exposure, "Exposure in stops (PNG only)")
      ->capture_default_str()
      ->check(kFinite);
  render_cmd->add_option("--tone-map", render.tone_map, "clamp | reinhard (PNG only)")
      ->capture_default_str()
      ->check(CLI::IsMember({"clamp", "reinhard"}));
  render_cmd->add_flag("--nearest-mip-level", render.nearest_mip_level,
                       "Read the nearest mip level only instead of blending two (faster; levels switch visibly)");
  render_cmd
      ->add_option("--shading", render.shading,
                   "deferred (a G-buffer pass, then BTF shading once per pixel) | forward (shaded while "
                   "rasterising, as an embedding host draws); the same image")
      ->capture_default_str()
      ->check(CLI::IsMember({"deferred", "forward"}));
  render_cmd
      ->add_option("--light-blend", render.light_blend,
                   "cosine (the reflectance BTF/cos is blended between sampled lights and multiplied by the "
                   "true cosine: exact foreshortening, fading to 0 at the horizon) | paper (the stored values "
                   "blended as in the paper)")
      ->capture_default_str()
      ->check(CLI::IsMember({"cosine", "paper"}));
  render_cmd->add_flag("--texture-space", render.texture_space, "The material's texel grid at forced local directions");
  render_cmd->add_option("--view", render.view, "THETA,PHI local view direction (texture space)")
      ->capture_default_str()
      ->check(numbers(2, 2));
  render_cmd->add_option("--env", render.env,
                         "Environment map lighting the scene (.exr or .hdr, equirectangular 2:1, docs/environment.md)");
  render_cmd->add_option("--env-intensity", render.env_intensity, "Scale of the environment's radiance")
      ->capture_default_str()
      ->check(kFinite)
      ->check(CLI::NonNegativeNumber);
  render_cmd->add_option("--env-rotate", render.env_rotate, "Degrees added to every column's azimuth (about up)")
      ->capture_default_str()
      ->check(kFinite);
  render_cmd->add_option("--env-lights", render.env_lights, "Directional lights the environment is cut into")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  render_cmd->add_option("--out", render.out, "Output image: .png (display) or .exr (linear HDR)")->required();
  return render_cmd;
}

// `vkbtf generate-mesh`: its options bound to CommandLine.
CLI::App* add_generate_mesh_command(CLI::App& app, CommandLine& line) {
  auto* mesh_cmd =
      app.add_subcommand("generate-mesh", "Write a procedural vase (UVs in metres, a node transform) as .glb");
  mesh_cmd->add_option("--out", line.generate_mesh.out, "The .glb file to write")->required();
  mesh_cmd->add_option("--around", line.generate_mesh.around, "Segments around the axis")
      ->capture_default_str()
      ->check(CLI::Range(3, 8192));
  mesh_cmd->add_option("--along", line.generate_mesh.along, "Segments along the profile")
      ->capture_default_str()
      ->check(CLI::Range(8, 8192));
  return mesh_cmd;
}

// `vkbtf generate-env`: its options bound to CommandLine.
CLI::App* add_generate_env_command(CLI::App& app, CommandLine& line) {
  auto* env_cmd =
      app.add_subcommand("generate-env", "Write a procedural environment map (sky with a sun, or studio) as EXR");
  env_cmd->add_option("--out", line.generate_env.out, "The .exr file to write")->required();
  env_cmd->add_option("--kind", line.generate_env.kind, "sky | studio")
      ->capture_default_str()
      ->check(CLI::IsMember({"sky", "studio"}));
  env_cmd->add_option("--width", line.generate_env.width, "Width in texels (the height is half)")
      ->capture_default_str()
      ->check(CLI::Range(8, 16384));
  return env_cmd;
}

}  // namespace

int parse_command_line(int argc, const char* const* argv, CommandLine& line, std::ostream& out, std::ostream& err) {
  CLI::App app{"vkbtf: compress, synthesize and render measured BTF materials with Vulkan"};
  app.set_version_flag("--version", std::string("vkbtf ") + vkbtf::kVersion);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 bad input or failure, 2 usage error, 3 a Vulkan validation message arrived\n"
      "(VKBTF_VALIDATION=1 turns the validation layers on).");
  app.add_flag("-q,--quiet", line.quiet, "No progress output");
  CLI::App* generate = add_generate_command(app, line);
  CLI::App* info_cmd = add_info_command(app, line);
  CLI::App* compress = add_compress_command(app, line);
  CLI::App* decompress = add_decompress_command(app, line);
  CLI::App* convert = add_convert_command(app, line);
  CLI::App* bench_cmd = add_bench_command(app, line);
  CLI::App* synthesize = add_synthesize_command(app, line);
  CLI::App* tile_cmd = add_tile_command(app, line);
  CLI::App* render_cmd = add_render_command(app, line);
  CLI::App* mesh_cmd = add_generate_mesh_command(app, line);
  CLI::App* env_cmd = add_generate_env_command(app, line);

  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const auto* sub : app.get_subcommands({})) known = known || sub->get_name() == argv[1];
    if (!known) {
      err << "vkbtf: unknown subcommand '" << argv[1] << "' (run vkbtf --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : 2;
  }
  if (*generate) line.command = Subcommand::Generate;
  if (*info_cmd) {
    if (!line.info.device && line.info.file.empty()) {
      err << "vkbtf info: give --device or a file\n";
      return 2;
    }
    line.command = Subcommand::Info;
  }
  if (*bench_cmd) line.command = Subcommand::Bench;
  if (*compress) line.command = Subcommand::Compress;
  if (*decompress) {
    if (!line.decompress.all && (line.decompress.view.empty() || line.decompress.light.empty())) {
      err << "vkbtf decompress: give --view and --light, or --all\n";
      return 2;
    }
    line.decompress.seed_given = decompress->get_option("--seed")->count() > 0;
    line.command = Subcommand::Decompress;
  }
  if (*convert) line.command = Subcommand::Convert;
  if (*synthesize) line.command = Subcommand::Synthesize;
  if (*tile_cmd) {
    line.tile.seed_given = tile_cmd->get_option("--seed")->count() > 0;
    line.command = Subcommand::Tile;
  }
  if (*render_cmd) line.command = Subcommand::Render;
  line.render.quiet = line.quiet;
  if (*mesh_cmd) line.command = Subcommand::GenerateMesh;
  if (*env_cmd) line.command = Subcommand::GenerateEnv;
  return line.command == Subcommand::None ? 2 : -1;
}

int parse_only(int argc, const char* const* argv) {
  CommandLine line;
  std::ostringstream out, err;
  return parse_command_line(argc, argv, line, out, err);
}

}  // namespace vkbtf::cli
