// Regression tests for what the fuzz targets found (docs/reliability.md): each input is rebuilt
// here from a valid file made by a writer, then broken the way the fuzzer broke it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <stb/stb_image_write.h>  // implementation in tests/io/test_jpeg.cpp

#include "btf/dfmf.hpp"
#include "compress/compressed_file.hpp"
#include "core/error.hpp"
#include "io/image_io.hpp"
#include "sweep_fixtures.hpp"
#include "synth/tileset_file.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using namespace vkbtf::test;

namespace {

std::string error_of(const fs::path& p) {
  try {
    (void)read_image_file(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::size_t find_bytes(const std::vector<unsigned char>& b, const std::string& what) {
  const auto it = std::search(b.begin(), b.end(), what.begin(), what.end(),
                              [](unsigned char x, char y) { return x == static_cast<unsigned char>(y); });
  REQUIRE(it != b.end());
  return static_cast<std::size_t>(it - b.begin());
}

template <class Reader>
std::string open_error(const fs::path& p) {
  try {
    const Reader r(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// A valid compressed file: the sweep's 4 x 4, 2 x 2 DFMF compressed at C = 1 on the CPU.
void write_compressed(const ScratchDir& dir, const fs::path& out) {
  const fs::path dfmf = dir / "source.btf";
  write_bytes(dfmf, tiny_dfmf(dir.path()));
  DfmfSource source(dfmf);
  CompressOptions o;
  o.components = 1;
  o.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(source, o, out);
}

// A valid tile set of T = 4 (16 x 16 atlas), 1 view x 2 lights, C = 1.
void write_tile_set(const fs::path& out) {
  synth::TileSetHeader h;
  h.tile_size = 4;
  h.epsilon = 0.1;
  h.diamonds.horizontal = {synth::Texel{2, 2}, synth::Texel{3, 4}};
  h.diamonds.vertical = {synth::Texel{4, 3}, synth::Texel{2, 4}};
  h.exemplar_width = h.exemplar_height = 6;
  h.views = DirectionSet("one", {{0, 0}});
  h.lights = DirectionSet("two", {{0, 0}, {45, 90}});
  h.components = 1;
  h.source = "exemplar.exr";
  h.source_btf = "exemplar.btf";
  h.settings = "{}";
  h.weights = {0.5f, -0.5f};
  h.eigenvalues = {1.0, 0.0};
  h.dropped = {0};
  synth::AtlasLayers layers;
  layers.mean.assign(16 * 16 * 3, 0.5f);
  layers.eigen.assign(16 * 16 * 3, 0.25f);
  synth::TileSetWriter w(out, h);
  w.write_view(0, layers);
  (void)w.commit();
}

// The offset of the 4-byte size of the attribute NAME of type TYPE (the first such attribute).
std::size_t attribute_size_at(const std::vector<unsigned char>& b, const std::string& name, const std::string& type) {
  const std::string key = name + std::string(1, '\0') + type + std::string(1, '\0');
  return find_bytes(b, key) + key.size();
}

}  // namespace

TEST_CASE("fuzz regression: a JPEG Huffman table of more than 256 codes is refused before stb_image overruns",
          "[fuzz][io]") {
  ScratchDir dir("fuzz-jpeg");
  std::vector<unsigned char> px(8 * 8 * 3, 90);
  const fs::path p = dir / "many-codes.jpg";
  REQUIRE(stbi_write_jpg(p.c_str(), 8, 8, 3, px.data(), 90) != 0);
  auto b = read_bytes(p);
  REQUIRE(error_of(p) == "(no error)");
  const std::size_t dht = find_bytes(b, "\xff\xc4");
  b[dht + 5 + 15] = 250;  // the table's count of 16-bit codes: now well over 256 codes in all
  b[dht + 5 + 14] = 20;
  write_bytes(p, b);
  CHECK_THAT(error_of(p), Catch::StartsWith(p.string() + ": corrupt JPEG (a Huffman table declares"));
}

TEST_CASE("fuzz regression: an OpenEXR attribute declaring gigabytes is refused before the library allocates them",
          "[fuzz][io]") {
  ScratchDir dir("fuzz-exr");
  const fs::path p = dir / "huge-attribute.exr";
  write_exr(p, ramp_image(3, 2, 1.0f));
  auto b = read_bytes(p);
  const std::size_t size_at = find_bytes(b, std::string("channels\0chlist\0", 16)) + 16;
  put_u32(b, size_at, 0x6f000000u);
  write_bytes(p, b);
  CHECK(error_of(p) ==
        p.string() +
            ": corrupt OpenEXR header (attribute 'channels' declares 1862270976 bytes, past the end of the file)");
}

TEST_CASE("fuzz regression: an OpenEXR data window past the size limits is refused by the header check", "[fuzz][io]") {
  ScratchDir dir("fuzz-exr-window");
  const fs::path p = dir / "huge-window.exr";
  write_exr(p, ramp_image(3, 2, 1.0f));
  auto b = read_bytes(p);
  const std::size_t box = find_bytes(b, std::string("dataWindow\0box2i\0", 17)) + 17 + 4;
  put_u32(b, box + 12, 0x7ffffff0u);  // max.y
  write_bytes(p, b);
  CHECK_THAT(error_of(p), Catch::StartsWith(p.string() + ": "));
}

TEST_CASE("fuzz regression: a compressed file's attribute declaring gigabytes is refused before OpenEXR allocates them",
          "[fuzz][compress]") {
  ScratchDir dir("fuzz-compressed-size");
  const fs::path p = dir / "huge-attribute.exr";
  write_compressed(dir, p);
  REQUIRE(open_error<CompressedBtf>(p) == "(no error)");
  auto b = read_bytes(p);
  put_u32(b, attribute_size_at(b, "vkbtf.storage", "string"), 1634692198u);  // the size fuzz_compressed found
  write_bytes(p, b);
  CHECK(open_error<CompressedBtf>(p) ==
        p.string() +
            ": corrupt OpenEXR header (attribute 'vkbtf.storage' declares 1634692198 bytes, past the end of the file)");
}

TEST_CASE("fuzz regression: a channel list shorter than its declared size is refused (OpenEXR reads it by its layout)",
          "[fuzz][synth]") {
  ScratchDir dir("fuzz-tileset-chlist");
  const fs::path p = dir / "short-chlist.exr";
  write_tile_set(p);
  REQUIRE(open_error<synth::TileSet>(p) == "(no error)");
  auto b = read_bytes(p);
  const std::size_t size_at = attribute_size_at(b, "channels", "chlist");
  const std::uint32_t declared = u32_at(b, size_at);
  REQUIRE(declared == 3 * (6 + 16) + 3 * (7 + 16) + 1);  // e01.B/G/R and mean.B/G/R, then the empty name
  // End the list after its first channel: the library would go on reading the rest of the declared
  // bytes as attributes (the fuzzer's input made it allocate 1.9 GB from one of them).
  b[size_at + 4 + 22] = 0;
  write_bytes(p, b);
  CHECK(open_error<synth::TileSet>(p) ==
        p.string() +
            ": corrupt OpenEXR header (attribute 'channels' declares 136 bytes, but its chlist value takes 23)");
}

TEST_CASE("fuzz regression: a fixed-size OpenEXR attribute with another declared size is refused", "[fuzz][io]") {
  ScratchDir dir("fuzz-exr-int-size");
  const fs::path p = dir / "int-size.exr";
  write_exr(p, ramp_image(3, 2, 1.0f));
  auto b = read_bytes(p);
  put_u32(b, attribute_size_at(b, "lineOrder", "lineOrder"), 9);
  write_bytes(p, b);
  CHECK(error_of(p) ==
        p.string() +
            ": corrupt OpenEXR header (attribute 'lineOrder' declares 9 bytes, but its lineOrder value takes 1)");
}

TEST_CASE(
    "fuzz regression: a compressed file's text attribute that is not UTF-8 is refused at open, before it reaches JSON",
    "[fuzz][compress]") {
  ScratchDir dir("fuzz-compressed-utf8");
  const fs::path p = dir / "latin1.exr";
  write_compressed(dir, p);
  auto b = read_bytes(p);
  const std::size_t size_at = attribute_size_at(b, "vkbtf.settings", "string");
  REQUIRE(u32_at(b, size_at) > 2);
  b[size_at + 4 + 1] = 0x8e;  // a lone continuation byte, as in the input fuzz_compressed found
  write_bytes(p, b);
  CHECK(open_error<CompressedBtf>(p) == p.string() + ": attribute vkbtf.settings is not UTF-8 text");
  const fs::path t = dir / "latin1-tiles.exr";  // the tile-set reader shares the check
  write_tile_set(t);
  auto tb = read_bytes(t);
  tb[attribute_size_at(tb, "vkbtf.source", "string") + 4] = 0xc3;  // a lead byte followed by 'x'
  write_bytes(t, tb);
  CHECK(open_error<synth::TileSet>(t) == t.string() + ": attribute vkbtf.source is not UTF-8 text");
}

TEST_CASE("fuzz regression: the command line refuses NaN and Inf numbers and checks --tile-size on the value it gets",
          "[fuzz][cli]") {
  ScratchDir dir("fuzz-cli");
  const std::string in = (dir / "c.exr").string(), out = (dir / "out.exr").string();
  struct Row {
    std::vector<std::string> args;
    std::string option, problem;
  };
  const std::vector<Row> rows = {
      {{"synthesize", in, "--out", out, "--epsilon", "nan"}, "--epsilon", "value nan is not a finite number"},
      {{"synthesize", in, "--out", out, "--epsilon", "inf"}, "--epsilon", "value inf is not a finite number"},
      {{"render", "--material", in, "--out", out, "--exposure", "-inf"},
       "--exposure",
       "value -inf is not a finite number"},
      {{"render", "--material", in, "--out", out, "--uv-rotate", "nan"},
       "--uv-rotate",
       "value nan is not a finite number"},
      {{"render", "--material", in, "--out", out, "--uv-scale", "nan"},
       "--uv-scale",
       "value nan is not a finite number"},
      // 0x18 is 24 to CLI11 but 0 to std::stol, which called it a power of two.
      {{"synthesize", in, "--out", out, "--tile-size", "0x18"}, "--tile-size", "tile size 0x18 is not a power of two"},
  };
  for (const Row& row : rows) {
    INFO(row.args[0] << " " << row.option << " " << row.args.back());
    const CliResult r = run_cli(row.args);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(row.option) && Catch::Contains(row.problem));
  }
  // Accepted (16, a finite epsilon): the command runs and fails on the missing input instead.
  const CliResult ok = run_cli({"synthesize", in, "--out", out, "--tile-size", "0x10", "--overlap", "2", "--epsilon",
                                "1e-3", "--backend", "cpu"});
  CHECK(ok.exit_code == 1);
  CHECK_THAT(ok.err, Catch::Contains(in));
  CHECK(std::filesystem::is_empty(dir.path()));
}
