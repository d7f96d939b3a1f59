// The bad-input sweep, part 2: broken inputs to compress, decompress, convert, synthesize, tile,
// render, info (compressed files) and bench. Every row must exit 1 (2 for usage
// errors) without a signal, with a message naming the file (or option) and the problem, and must
// leave the scratch tree exactly as it was. Existing outputs with known bytes sit where failed
// commands would write (a compressed file, a tile set, a PNG, a report, an image folder) and must
// come out byte-identical.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

#include "btf/generator/generator.hpp"
#include "btf/open_btf.hpp"
#include "compress/pca.hpp"
#include "io/image_io.hpp"
#include "small_tile_set.hpp"
#include "sweep_fixtures.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using namespace vkbtf::test;

namespace {

// The compressed file of tiny_dfmf (2 views x 2 lights, 4 x 4, C = 1), CPU backend, float storage.
void compress_tiny(const fs::path& dfmf, const fs::path& out) {
  auto source = open_btf(dfmf);
  CompressOptions o;
  o.components = 1;
  o.storage = Storage::Float;
  o.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(*source, o, out);
}

// A 32 x 32 generated material on test13, C = 2 (CPU), and its tile set (T = 8, CPU, no pictures).
void make_tile_set(const fs::path& compressed, const fs::path& tiles) {
  GeneratedBtf btf(MaterialParams{"pebbles", 4, 32}, test13(), test13(), gpu::ComputeBackend::Cpu);
  CompressOptions o;
  o.components = 2;
  o.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(btf, o, compressed);
  (void)test::make_small_tile_set(compressed, tiles, 4);
}

std::size_t find_text(const std::vector<unsigned char>& b, const std::string& text) {
  const auto it = std::search(b.begin(), b.end(), text.begin(), text.end());
  REQUIRE(it != b.end());
  return static_cast<std::size_t>(it - b.begin());
}

// An OpenEXR header int attribute NAME set to `value` (name\0 "int"\0 size value).
std::vector<unsigned char> with_exr_int(std::vector<unsigned char> b, const std::string& name, std::uint32_t value) {
  const std::size_t at = find_text(b, name + std::string(1, '\0') + "int" + std::string(1, '\0'));
  put_u32(b, at + name.size() + 5 + 4, value);
  return b;
}

std::vector<unsigned char> with_text_replaced(std::vector<unsigned char> b, const std::string& from,
                                              const std::string& to) {
  REQUIRE(from.size() == to.size());
  std::memcpy(b.data() + find_text(b, from), to.data(), to.size());
  return b;
}

std::string base64(const std::vector<unsigned char>& in) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::uint32_t n = static_cast<std::uint32_t>(in[i]) << 16 | (i + 1 < in.size() ? in[i + 1] << 8 : 0) |
                            (i + 2 < in.size() ? in[i + 2] : 0);
    for (int k = 0; k < 4; ++k) out += (k <= 1 || i + k - 1 < in.size()) ? digits[(n >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// A one-triangle glTF (JSON, embedded buffer): positions, optionally UVs, and u16 indices.
std::string gltf_triangle(bool with_uvs, std::vector<std::uint16_t> indices) {
  std::vector<unsigned char> bin;
  auto add = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    bin.insert(bin.end(), c, c + n);
    while (bin.size() % 4) bin.push_back(0);
  };
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 0, 1}, uv[6] = {0, 0, 1, 0, 0, 1};
  add(pos, sizeof pos);
  add(uv, sizeof uv);
  const std::size_t index_offset = bin.size();
  add(indices.data(), indices.size() * 2);
  const std::string attrs = with_uvs ? R"({"POSITION": 0, "TEXCOORD_0": 1})" : R"({"POSITION": 0})";
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": )" +
         attrs + R"(, "indices": 2}]}],
 "buffers": [{"byteLength": )" +
         std::to_string(bin.size()) + R"(, "uri": "data:application/octet-stream;base64,)" + base64(bin) + R"("}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                 {"buffer": 0, "byteOffset": )" +
         std::to_string(index_offset) + R"(, "byteLength": )" + std::to_string(indices.size() * 2) + R"(}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 0, 1]},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
               {"bufferView": 2, "componentType": 5123, "count": )" +
         std::to_string(indices.size()) + R"(, "type": "SCALAR"}]})";
}

}  // namespace

TEST_CASE("sweep: broken inputs to compress, decompress, convert, synthesize, tile, render and bench", "[sweep][cli]") {
  ScratchDir scratch("sweep-cmds");
  const fs::path in = scratch / "in", out = scratch / "out";
  fs::create_directories(in);
  fs::create_directories(out);
  auto P = [](const fs::path& p) { return p.string(); };

  // Valid inputs.
  const auto dfmf = tiny_dfmf(scratch.path());
  const DfmfLayout L = dfmf_layout(dfmf);
  const fs::path good_btf = in / "good.btf", good_exr = in / "good.exr";
  const fs::path big_exr = in / "pebbles.exr", tiles = in / "tiles.exr";
  write_bytes(good_btf, dfmf);
  compress_tiny(good_btf, good_exr);
  make_tile_set(big_exr, tiles);
  const auto compressed = read_bytes(good_exr), tile_bytes = read_bytes(tiles);

  // Existing outputs with known bytes that failed commands must not damage.
  const fs::path old_exr = out / "existing.exr", old_tiles = out / "existing-tiles.exr", old_png = out / "existing.png";
  const fs::path old_report = out / "existing.json", a_file = out / "a_file.txt", old_folder = out / "existing_folder";
  write_bytes(old_exr, compressed);
  write_bytes(old_tiles, tile_bytes);
  write_bytes(old_png, text_bytes("an older picture\n"));
  write_bytes(old_report, text_bytes("{\"old\": true}\n"));
  write_bytes(a_file, text_bytes("not a folder\n"));
  const fs::path plain_file = out / "plain";
  write_bytes(plain_file, text_bytes("a file without an extension\n"));
  fs::create_directories(old_folder);
  write_bytes(old_folder / "keep.txt", text_bytes("keep\n"));

  // Broken inputs.
  auto broken = [&](const std::string& name, const std::vector<unsigned char>& bytes) {
    write_bytes(in / name, bytes);
    return P(in / name);
  };
  const std::string missing = P(in / "missing.exr");
  const std::string exr_cut_header = broken("cut-header.exr", {compressed.begin(), compressed.begin() + 200});
  const std::string exr_cut_middle =
      broken("cut-middle.exr", {compressed.begin(), compressed.begin() + static_cast<long>(compressed.size() / 2)});
  const std::string exr_cut_end = broken("cut-end.exr", {compressed.begin(), compressed.end() - 1});
  const std::string exr_bad_magic =
      broken("bad-magic.exr", with_text_replaced(compressed, "\x76\x2f\x31\x01", "\x76\x2f\x31\x02"));
  const std::string exr_kind = broken("kind.exr", with_text_replaced(compressed, "compressed", "compresseX"));
  const std::string exr_width = broken("width.exr", with_exr_int(compressed, "vkbtf.width", 0x7fffffff));
  const std::string exr_views = broken("views.exr", with_exr_int(compressed, "vkbtf.view_count", 0x40000000));
  const std::string exr_components = broken("components.exr", with_exr_int(compressed, "vkbtf.components", 0x7fffffff));
  const std::string exr_version = broken("version.exr", with_exr_int(compressed, "vkbtf.version", 999));
  auto nan_weights = compressed;
  // The weights part is the last one, uncompressed FLOAT scan lines: the last 4 bytes are a
  // weight-row value (the dropped-count row's third column, always 0).
  put_f32(nan_weights, nan_weights.size() - 4, std::numeric_limits<float>::quiet_NaN());
  const std::string exr_nan = broken("nan-weights.exr", nan_weights);
  const std::string tiles_cut =
      broken("tiles-cut.exr", {tile_bytes.begin(), tile_bytes.begin() + static_cast<long>(tile_bytes.size() / 3)});
  const std::string tiles_size = broken("tiles-size.exr", with_exr_int(tile_bytes, "vkbtf.tile_size", 6));
  const std::string btf_cut = broken("cut.btf", {dfmf.begin(), dfmf.begin() + static_cast<long>(L.u_values + 10)});
  auto u_nan = dfmf;
  put_f32(u_nan, L.u_values + 4 * (2 * 4 + 1), std::numeric_limits<float>::quiet_NaN());  // view 1's U rows
  const std::string btf_u_nan = broken("u-nan.btf", u_nan);
  const std::string text_file = broken("notes.exr", text_bytes("just some text\n"));
  const std::string png_file = P(in / "picture.png");
  write_png(png_file, ramp_image(4, 4, 1.0f), 8, 1);
  {  // an image folder whose last image is 5 x 4 (compress reads every image)
    fs::create_directories(in / "mixed");
    for (const char* n : {"tl000_pl000_tv000_pv000", "tl045_pl180_tv000_pv000", "tl000_pl000_tv030_pv090"})
      write_png(in / "mixed" / (std::string(n) + ".png"), ramp_image(4, 4, 1.0f), 8, 1);
    write_png(in / "mixed" / "tl045_pl180_tv030_pv090.png", ramp_image(5, 4, 1.0f), 8, 1);
  }
  const std::string gltf_no_uv = P(in / "no-uv.gltf"), gltf_bad_index = P(in / "bad-index.gltf");
  write_bytes(gltf_no_uv, text_bytes(gltf_triangle(false, {0, 1, 2})));
  write_bytes(gltf_bad_index, text_bytes(gltf_triangle(true, {0, 1, 7})));
  const std::string gltf_not_json =
      broken("broken.gltf", text_bytes("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ "));

  std::vector<SweepRow> rows;
  auto row = [&](const std::string& name, std::vector<std::string> args, int code, std::vector<std::string> message) {
    rows.push_back({name, std::move(args), code, std::move(message)});
  };
  auto named = [](const std::string& path, const std::string& problem) {
    return std::vector<std::string>{path + ": ", problem};
  };

  // compress
  const std::vector<std::string> cpu = {"--backend", "cpu"};
  auto compress = [&](std::vector<std::string> a) {
    a.insert(a.begin(), "compress");
    a.insert(a.end(), cpu.begin(), cpu.end());
    return a;
  };
  row("compress: missing input", compress({missing, "-c", "1", "--out", P(old_exr)}), 1,
      named(missing, "no such file"));
  row("compress: truncated DFMF", compress({btf_cut, "-c", "1", "--out", P(old_exr)}), 1, named(btf_cut, "truncated"));
  row("compress: NaN in a later view's U rows", compress({btf_u_nan, "-c", "1", "--out", P(old_exr)}), 1,
      named(btf_u_nan, "U contains NaN/Inf"));
  row("compress: images of different sizes", compress({P(in / "mixed"), "-c", "1", "--out", P(old_exr)}), 1,
      named(P(in / "mixed" / "tl045_pl180_tv030_pv090.png"), "is 5x4, expected 4x4"));
  row("compress: a text file", compress({text_file, "-c", "1", "--out", P(old_exr)}), 1, named(text_file, "unknown"));
  row("compress: components 0", compress({P(good_btf), "-c", "0", "--out", P(old_exr)}), 2, {"--components"});
  row("compress: components -3", compress({P(good_btf), "-c", "-3", "--out", P(old_exr)}), 2, {"--components"});
  row("compress: components beyond L - 1", compress({P(good_btf), "-c", "5", "--out", P(old_exr)}), 1,
      named(P(good_btf), "components must be in 1..1"));
  row("compress: output not .exr", compress({P(good_btf), "-c", "1", "--out", P(old_png)}), 1,
      named(P(old_png), ".exr"));
  row("compress: output in a missing folder", compress({P(good_btf), "-c", "1", "--out", P(out / "no" / "x.exr")}), 1,
      named(P(out / "no" / "x.exr"), "does not exist"));
  row("compress: output over a folder", compress({P(good_btf), "-c", "1", "--out", P(out / "existing_folder.exr")}), 1,
      named(P(out / "existing_folder.exr"), "it is a folder"));
  row("compress: report under a regular file",
      compress({P(good_btf), "-c", "1", "--out", P(out / "new.exr"), "--report", P(a_file / "r.json")}), 1,
      named(P(a_file / "r.json"), "cannot write"));
  row("compress: report not .json",
      compress({P(good_btf), "-c", "1", "--out", P(out / "new.exr"), "--report", P(old_png)}), 1,
      named(P(old_png), "JSON"));
  row("compress: unknown backend", {"compress", P(good_btf), "--out", P(out / "new.exr"), "--backend", "tpu"}, 2,
      {"--backend"});
  row("compress: unknown storage", compress({P(good_btf), "--out", P(out / "new.exr"), "--storage", "double"}), 2,
      {"--storage"});
  fs::create_directories(out / "existing_folder.exr");

  // decompress and info of compressed files
  auto decompress = [&](const std::string& file, const std::string& to) {
    return std::vector<std::string>{"decompress", file, "--view", "0,0", "--light", "0,0", "--out", to};
  };
  row("decompress: missing file", decompress(missing, P(old_png)), 1, named(missing, "does not exist"));
  row("decompress: truncated in the header", decompress(exr_cut_header, P(old_png)), 1,
      named(exr_cut_header, "OpenEXR header"));
  row("decompress: truncated in the middle", decompress(exr_cut_middle, P(old_png)), 1,
      named(exr_cut_middle, "OpenEXR header"));
  row("decompress: one byte short", decompress(exr_cut_end, P(old_png)), 1,
      named(exr_cut_end, "weights part: cannot read (truncated or corrupt file?)"));
  row("decompress: wrong EXR version byte", decompress(exr_bad_magic, P(old_png)), 1,
      named(exr_bad_magic, "not an OpenEXR file"));
  row("decompress: vkbtf.kind flipped", decompress(exr_kind, P(old_png)), 1, named(exr_kind, "kind"));
  row("decompress: huge declared width", decompress(exr_width, P(old_png)), 1,
      named(exr_width, "image size 2147483647x4 is out of range"));
  row("decompress: huge declared view count", decompress(exr_views, P(old_png)), 1,
      named(exr_views, "view or light count out of range (1073741824 views"));
  row("decompress: huge declared components", decompress(exr_components, P(old_png)), 1,
      named(exr_components, "component count 2147483647 is not in 1..L-1"));
  row("decompress: newer version", decompress(exr_version, P(old_png)), 1, named(exr_version, "999"));
  row("decompress: NaN in the weights", decompress(exr_nan, P(old_png)), 1, named(exr_nan, "non-finite"));
  row("decompress: a text file", decompress(text_file, P(old_png)), 1, named(text_file, "not an OpenEXR file"));
  row("decompress: direction not sampled",
      {"decompress", P(good_exr), "--view", "60,0", "--light", "0,0", "--out", P(old_png)}, 1,
      named(P(good_exr), "has no sampled view direction at 60,0"));
  row("decompress: direction not numbers",
      {"decompress", P(good_exr), "--view", "up", "--light", "0,0", "--out", P(old_png)}, 1, {"--view 'up'"});
  row("decompress: unknown image extension", decompress(P(good_exr), P(out / "x.jpg")), 1,
      named(P(out / "x.jpg"), "extension"));
  row("decompress: image under a regular file", decompress(P(good_exr), P(a_file / "x.png")), 1,
      named(P(a_file / "x.png"), "cannot write"));
  row("decompress: tile set without --size", decompress(P(tiles), P(old_png)), 1, named(P(tiles), "--size"));
  row("decompress: --size on a compressed file",
      {"decompress", P(good_exr), "--size", "8x8", "--view", "0,0", "--light", "0,0", "--out", P(old_png)}, 1,
      named(P(good_exr), "tile sets only"));
  row("decompress: --all over a regular file", {"decompress", P(good_exr), "--all", "--out", P(a_file)}, 1,
      named(P(a_file), "cannot write a folder: a file of that name exists"));
  row("decompress: neither --all nor directions", {"decompress", P(good_exr), "--out", P(old_png)}, 2,
      {"--view and --light"});
  row("info: compressed file with a huge declared width", {"info", exr_width}, 1, named(exr_width, "2147483647"));

  // convert
  row("convert: missing input", {"convert", missing, P(out / "new.btf")}, 1, named(missing, "no such file"));
  row("convert: unknown output extension", {"convert", P(good_btf), P(out / "x.xyz")}, 1,
      named(P(out / "x.xyz"), "extension"));
  row("convert: PVF from a DFMF", {"convert", P(good_btf), P(out / "x.btf"), "--to", "pvf"}, 1,
      named(P(good_btf), "compressed input"));
  row("convert: truncated DFMF to a folder", {"convert", btf_cut, P(out / "folder")}, 1, named(btf_cut, "truncated"));
  row("convert: NaN U rows to DFMF over an existing file", {"convert", btf_u_nan, P(out / "existing-copy.btf")}, 1,
      named(btf_u_nan, "U contains NaN/Inf"));
  row("convert: folder over a regular file", {"convert", P(good_btf), P(plain_file)}, 1,
      named(P(plain_file), "cannot write a folder: a file of that name exists"));
  row("convert: unknown --to", {"convert", P(good_btf), P(out / "x.btf"), "--to", "bdif"}, 2, {"--to"});
  write_bytes(out / "existing-copy.btf", dfmf);

  // synthesize
  auto synthesize = [&](const std::string& file, std::vector<std::string> extra) {
    std::vector<std::string> a = {"synthesize", file, "--out", P(old_tiles), "--backend", "cpu", "--tries", "2"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  row("synthesize: missing file", synthesize(missing, {}), 1, named(missing, "does not exist"));
  row("synthesize: a tile set as input", synthesize(P(tiles), {"--tile-size", "8", "--overlap", "1"}), 1,
      named(P(tiles), "is a tile set"));
  row("synthesize: a DFMF as input", synthesize(P(good_btf), {"--tile-size", "8", "--overlap", "1"}), 1,
      named(P(good_btf), "not an OpenEXR file"));
  row("synthesize: truncated compressed file", synthesize(exr_cut_middle, {"--tile-size", "8", "--overlap", "1"}), 1,
      named(exr_cut_middle, "OpenEXR header"));
  row("synthesize: tile size beyond the exemplar", synthesize(P(good_exr), {"--tile-size", "8", "--overlap", "1"}), 1,
      named(P(good_exr), "exemplar of 4x4 cannot hold the diamonds of 8x8 tiles"));
  row("synthesize: tile size 6", synthesize(P(big_exr), {"--tile-size", "6"}), 2, {"--tile-size"});
  row("synthesize: tile size 0", synthesize(P(big_exr), {"--tile-size", "0"}), 2, {"--tile-size"});
  row("synthesize: tile size -8", synthesize(P(big_exr), {"--tile-size", "-8"}), 2, {"--tile-size"});
  row("synthesize: tile size text", synthesize(P(big_exr), {"--tile-size", "big"}), 2, {"--tile-size"});
  row("synthesize: overlap T/4", synthesize(P(big_exr), {"--tile-size", "8", "--overlap", "2"}), 1, {"overlap 2"});
  row("synthesize: overlap -1", synthesize(P(big_exr), {"--tile-size", "8", "--overlap", "-1"}), 2, {"--overlap"});
  row("synthesize: epsilon 0", synthesize(P(big_exr), {"--tile-size", "8", "--epsilon", "0"}), 2, {"--epsilon"});
  row("synthesize: tries 0", synthesize(P(big_exr), {"--tile-size", "8", "--tries", "0"}), 2, {"--tries"});
  row("synthesize: output in a missing folder",
      {"synthesize", P(big_exr), "--out", P(out / "no" / "t.exr"), "--backend", "cpu", "--tile-size", "8", "--overlap",
       "1", "--tries", "2"},
      1, named(P(out / "no" / "t.exr"), "does not exist"));
  row("synthesize: report under a regular file",
      {"synthesize", P(big_exr), "--out", P(out / "new-tiles.exr"), "--backend", "cpu", "--tile-size", "8", "--overlap",
       "1", "--tries", "2", "--report", P(a_file / "r.json")},
      1, named(P(a_file / "r.json"), "cannot write"));

  // tile
  auto tile = [&](const std::string& file, const std::string& size) {
    return std::vector<std::string>{"tile", file, "--size", size, "--out", P(old_exr)};
  };
  row("tile: missing file", tile(missing, "16x16"), 1, named(missing, "does not exist"));
  row("tile: a compressed file (wrong kind)", tile(P(good_exr), "16x16"), 1, named(P(good_exr), "tile set"));
  row("tile: a PNG (wrong kind)", tile(png_file, "16x16"), 1, named(png_file, "not an OpenEXR file"));
  row("tile: truncated tile set", tile(tiles_cut, "16x16"), 1,
      named(tiles_cut, "cannot read (truncated or corrupt file?)"));
  row("tile: tile size not a power of two", tile(tiles_size, "16x16"), 1,
      named(tiles_size, "tile size 6 is not a power of two"));
  row("tile: size 0x0", tile(P(tiles), "0x0"), 1, named(P(old_exr), "out of range"));
  row("tile: size -16x16", tile(P(tiles), "-16x16"), 1, named(P(old_exr), "out of range"));
  row("tile: size 100000x100000", tile(P(tiles), "100000x100000"), 1, named(P(old_exr), "out of range"));
  row("tile: size text", tile(P(tiles), "big"), 2, {"--size"});
  row("tile: output under a regular file", {"tile", P(tiles), "--size", "16x16", "--out", P(a_file / "t.exr")}, 1,
      named(P(a_file / "t.exr"), "cannot write"));

  // render (rows after the material check start the GPU: lavapipe under the tests)
  auto render = [&](const std::string& material, std::vector<std::string> extra) {
    std::vector<std::string> a = {"render", "--material", material, "--size", "16x16", "--out", P(old_png)};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  row("render: missing material", render(missing, {}), 1, named(missing, "not found"));
  row("render: a DFMF material (wrong kind)", render(P(good_btf), {}), 1,
      named(P(good_btf), "not a vkbtf compressed BTF or tile set"));
  row("render: a PNG material (wrong kind)", render(png_file, {}), 1,
      named(png_file, "not a vkbtf compressed BTF or tile set"));
  row("render: truncated material", render(exr_cut_middle, {}), 1, named(exr_cut_middle, "OpenEXR header"));
  row("render: material one byte short", render(exr_cut_end, {}), 1,
      named(exr_cut_end, "weights part: cannot read (truncated or corrupt file?)"));
  row("render: truncated tile set", render(tiles_cut, {}), 1, named(tiles_cut, "truncated"));
  row("render: NaN weights", render(exr_nan, {}), 1, named(exr_nan, "non-finite"));
  row("render: a material of 2 views (cannot be triangulated)", render(P(good_exr), {}), 1,
      named(P(good_exr), "2 directions cannot be triangulated"));
  row("render: glTF without UVs, --mapping uv", render(P(big_exr), {"--mesh", gltf_no_uv, "--mapping", "uv"}), 1,
      named(gltf_no_uv, "TEXCOORD_0"));
  row("render: glTF with an index out of range", render(P(big_exr), {"--mesh", gltf_bad_index}), 1,
      named(gltf_bad_index, "index 7 at position 2 is out of range (3 vertices)"));
  row("render: glTF that is not JSON", render(P(big_exr), {"--mesh", gltf_not_json}), 1,
      named(gltf_not_json, "not a valid glTF"));
  row("render: missing glTF", render(P(big_exr), {"--mesh", P(in / "none.gltf")}), 1,
      named(P(in / "none.gltf"), "cannot open the mesh file"));
  row("render: unknown built-in mesh", render(P(big_exr), {"--mesh", "builtin:teapot"}), 1, {"teapot"});
  row("render: size 0x0", render(P(big_exr), {"--size", "0x0"}), 2, {"--size"});
  row("render: size -4x4", render(P(big_exr), {"--size", "-4x4"}), 2, {"--size"});
  row("render: camera distance 0", render(P(big_exr), {"--camera", "0,30,0"}), 1, {"camera distance"});
  row("render: light not numbers", render(P(big_exr), {"--light", "dir:up,high"}), 2, {"--light"});
  row("render: uv-scale 0", render(P(big_exr), {"--uv-scale", "0"}), 2, {"--uv-scale"});
  row("render: unknown output extension", {"render", "--material", P(big_exr), "--out", P(out / "x.jpg")}, 1,
      {P(out / "x.jpg")});
  row("render: output under a regular file",
      {"render", "--material", P(big_exr), "--size", "16x16", "--out", P(a_file / "x.png")}, 1,
      named(P(a_file / "x.png"), "cannot write"));

  // bench (the outputs are checked before the work)
  row("bench: table size 4", {"bench", "--compression-table", P(out / "t.md"), "--table-size", "4"}, 2,
      {"--table-size"});
  row("bench: JSON under a regular file", {"bench", "--quick", "--json", P(a_file / "b.json")}, 1,
      named(P(a_file / "b.json"), "cannot write"));
  row("bench: table in a missing folder", {"bench", "--compression-table", P(out / "no" / "t.md")}, 1,
      named(P(out / "no" / "t.md"), "does not exist"));
  row("bench: unknown option", {"bench", "--fast"}, 2, {"--fast"});

  REQUIRE(rows.size() >= 40);
  run_sweep_rows(rows, scratch.path());
}
