// The bad-input sweep, part 1: a table of broken inputs across `vkbtf generate` and `vkbtf info`
// (which opens image folders and DFMF files through the library readers); part 2, the other
// subcommands, is test_bad_input_sweep_commands.cpp. Every row must exit 1 (2 for
// usage errors) without a signal, with a message naming the file (or option) and the problem, and
// must leave the scratch tree exactly as it was: no output left behind, no existing output touched.
// A second case sends inputs that `info` does not read (later images, U rows) to the readers.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <zlib.h>

#include "core/error.hpp"
#include "io/image_io.hpp"
#include "io/rgbe.hpp"
#include "sweep_fixtures.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using namespace vkbtf::test;

namespace {

const char* const kNames[4] = {"tl000_pl000_tv000_pv000", "tl045_pl180_tv000_pv000", "tl000_pl000_tv030_pv090",
                               "tl045_pl180_tv030_pv090"};

// A flat folder of the four images of tiny_info(); `first` replaces the bytes of the first one.
fs::path image_folder(const fs::path& dir, const std::string& ext = ".png") {
  fs::create_directories(dir);
  for (const char* n : kNames) {
    const fs::path p = dir / (std::string(n) + ext);
    if (ext == ".exr") write_exr(p, ramp_image(4, 4, 1.0f));
    else write_png(p, ramp_image(4, 4, 1.0f), 8, 1);
  }
  return dir;
}

fs::path first_image(const fs::path& dir, const std::string& ext = ".png") { return dir / (kNames[0] + ext); }

// A PNG whose IHDR declares `width` x 4 (CRC recomputed, so only the size is wrong).
std::vector<unsigned char> png_declaring_width(const fs::path& scratch, std::uint32_t width) {
  const fs::path p = scratch / "tmp.png";
  write_png(p, ramp_image(4, 4, 1.0f), 8, 1);
  auto b = read_bytes(p);
  fs::remove(p);
  for (int i = 0; i < 4; ++i) b[16 + i] = static_cast<unsigned char>(width >> (24 - 8 * i));
  const uLong crc = crc32(0, b.data() + 12, 17);
  for (int i = 0; i < 4; ++i) b[29 + i] = static_cast<unsigned char>(crc >> (24 - 8 * i));
  return b;
}

}  // namespace

TEST_CASE("sweep: broken inputs to every subcommand exit 1 or 2 with a message and leave nothing behind",
          "[sweep][cli]") {
  ScratchDir scratch("sweep");
  const fs::path in = scratch / "in", out = scratch / "out";
  fs::create_directories(in);
  fs::create_directories(out);
  auto P = [](const fs::path& p) { return p.string(); };

  // Existing outputs that failed commands must not damage.
  const auto dfmf = tiny_dfmf(scratch.path());
  const DfmfLayout L = dfmf_layout(dfmf);
  write_bytes(out / "existing.btf", dfmf);
  image_folder(out / "existing_folder");
  write_bytes(out / "a_file.txt", text_bytes("not a folder\n"));

  std::vector<SweepRow> rows;
  auto dfmf_case = [&](const std::string& name, std::vector<unsigned char> bytes, std::vector<std::string> problem) {
    const fs::path p = in / (name + ".btf");
    write_bytes(p, bytes);
    problem.insert(problem.begin(), P(p) + ": ");
    rows.push_back({"dfmf " + name, {"info", P(p)}, 1, problem});
  };
  auto patched = [&](auto&& edit) {
    auto b = dfmf;
    edit(b);
    return b;
  };

  // DFMF truncated at many offsets, across every part of the layout.
  for (std::size_t at : {std::size_t{4}, std::size_t{9}, std::size_t{12}, std::size_t{100}, std::size_t{262},
                         L.views_count + 2, L.width, L.components + 10, L.channel[0] + 3, L.s_values + 2,
                         L.u_values + 30, L.sxv_values + 100, L.channel[1], L.channel[2] + 200, dfmf.size() - 1})
    dfmf_case("truncated at " + std::to_string(at), {dfmf.begin(), dfmf.begin() + static_cast<long>(at)},
              {at < 9 ? "signature" : "truncated"});
  dfmf_case("empty", {}, {"empty"});
  auto longer = dfmf;
  longer.push_back(0);
  dfmf_case("one byte too many", longer, {"unexpected bytes after the last channel"});
  // Wrong signatures.
  dfmf_case("unknown signature", patched([](auto& b) { b[3] = 'X'; }), {"unknown signature"});
  dfmf_case("text file", text_bytes("hello, this is not a BTF at all\n"), {"unknown signature"});
  dfmf_case("PVF signature", patched([](auto& b) { std::memcpy(b.data(), "!PVF06FC", 8); }), {"PVF"});
  dfmf_case("BDIF signature", patched([](auto& b) { std::memcpy(b.data(), "!BDIF06R2!", 10); }), {"BDIF"});
  // Flipped bytes and huge or zero declared sizes.
  dfmf_case("meta size too small", patched([&](auto& b) { put_u32(b, L.meta_size, 3); }), {"meta block"});
  dfmf_case("meta size huge", patched([&](auto& b) { put_u32(b, L.meta_size, 0xfffffff0u); }), {"meta block"});
  dfmf_case("view count huge", patched([&](auto& b) { put_u32(b, L.views_count, 0xffffffffu); }), {"view count"});
  dfmf_case("view count zero", patched([&](auto& b) { put_u32(b, L.views_count, 0); }), {"view count 0"});
  dfmf_case("light count huge", patched([&](auto& b) { put_u32(b, L.views_count + 12, 0x40000000u); }),
            {"light count"});
  dfmf_case("width zero", patched([&](auto& b) { put_u32(b, L.width, 0); }), {"empty size 0x4"});
  dfmf_case("width huge", patched([&](auto& b) { put_u32(b, L.width, 0x10000000u); }), {"268435456"});
  dfmf_case("height huge", patched([&](auto& b) { put_u32(b, L.height, 0xffffffffu); }), {"4294967295"});
  dfmf_case("scalar size 3", patched([&](auto& b) { b[L.channel[0]] = 3; }), {"scalar size 3"});
  dfmf_case("k zero", patched([&](auto& b) { put_u32(b, L.channel[1] + 1, 0); }), {"no components"});
  dfmf_case("k huge", patched([&](auto& b) { put_u32(b, L.channel[0] + 1, 0x7fffffffu); }), {"channel 0"});
  dfmf_case("rows huge", patched([&](auto& b) { put_u32(b, L.channel[2] + 5, 0xffffffffu); }), {"channel 2"});
  dfmf_case("rows and cols swapped",
            patched([&](auto& b) { put_u32(b, L.channel[0] + 5, 16), put_u32(b, L.channel[0] + 9, 4); }),
            {"transposed"});
  dfmf_case("theta beyond 90", patched([&](auto& b) { put_f32(b, L.views_count + 4, 2.0f); }), {"outside [0, 90]"});
  dfmf_case("theta NaN", patched([&](auto& b) { put_f32(b, L.views_count + 4, std::nanf("")); }), {"NaN"});
  dfmf_case("S is Inf", patched([&](auto& b) { put_f32(b, L.s_values + 4, std::numeric_limits<float>::infinity()); }),
            {"S contains NaN/Inf"});
  dfmf_case("SxV is NaN", patched([&](auto& b) { put_f32(b, L.sxv_values + 8, std::nanf("")); }),
            {"SxV contains NaN/Inf"});

  // Image folders (info reads the names and the first image).
  auto folder_case = [&](const std::string& name, const fs::path& dir, const fs::path& named,
                         std::vector<std::string> problem) {
    problem.insert(problem.begin(), P(named) + ": ");
    rows.push_back({"folder " + name, {"info", P(dir)}, 1, problem});
  };
  fs::create_directories(in / "f_empty");
  folder_case("empty", in / "f_empty", in / "f_empty", {"no images named"});
  fs::create_directories(in / "f_other");
  write_bytes(in / "f_other" / "readme.txt", text_bytes("tl000_pl000_tv000_pv000\n"));
  write_bytes(in / "f_other" / "picture.png", png_declaring_width(scratch.path(), 4));
  folder_case("no BTF names", in / "f_other", in / "f_other", {"no images named"});
  fs::remove(image_folder(in / "f_missing") / (std::string(kNames[3]) + ".png"));
  folder_case("missing image", in / "f_missing", in / "f_missing",
              {"missing image for view (θ 30, φ 90) light (θ 45, φ 180)"});
  fs::copy_file(first_image(image_folder(in / "f_dup")), in / "f_dup" / "copy_tl0_pl0_tv0_pv0.png");
  folder_case("duplicate image", in / "f_dup", in / "f_dup", {"two images for view (θ 0, φ 0) light (θ 0, φ 0)"});
  image_folder(in / "f_theta");
  write_png(in / "f_theta" / "tl095_pl000_tv000_pv000.png", ramp_image(4, 4, 1.0f), 8, 1);
  folder_case("light theta 95", in / "f_theta", in / "f_theta" / "tl095_pl000_tv000_pv000.png", {"outside [0, 90]"});
  {
    const fs::path d = image_folder(in / "f_cut");
    const auto b = read_bytes(first_image(d));
    write_bytes(first_image(d), {b.begin(), b.begin() + 40});
    folder_case("truncated PNG", d, first_image(d), {"corrupt PNG (file is truncated)"});
  }
  {
    const fs::path d = image_folder(in / "f_flip");
    auto b = read_bytes(first_image(d));
    b[b.size() / 2] ^= 0xff;  // inside the compressed data: the chunk CRC no longer matches
    write_bytes(first_image(d), b);
    folder_case("flipped PNG byte", d, first_image(d), {"corrupt PNG"});
  }
  {
    const fs::path d = image_folder(in / "f_huge_png");
    write_bytes(first_image(d), png_declaring_width(scratch.path(), 100000));
    folder_case("PNG declaring 100000 wide", d, first_image(d), {"100000"});
  }
  {
    const fs::path d = image_folder(in / "f_huge_hdr");
    fs::remove(first_image(d));
    write_bytes(first_image(d, ".hdr"), text_bytes("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n"));
    folder_case("HDR declaring 100000 x 100000", d, first_image(d, ".hdr"), {"100000"});
  }
  {
    const fs::path d = image_folder(in / "f_nan_exr", ".exr");
    Image nan_img = ramp_image(4, 4, 1.0f);
    nan_img.rgb[7] = std::nanf("");
    write_exr(first_image(d, ".exr"), nan_img);
    folder_case("EXR with a NaN pixel", d, first_image(d, ".exr"), {"contains NaN/Inf at (2,0)"});
  }
  {
    const fs::path d = image_folder(in / "f_inf_exr", ".exr");
    Image inf_img = ramp_image(4, 4, 1.0f);
    inf_img.rgb[3 * 13] = std::numeric_limits<float>::infinity();
    write_exr(first_image(d, ".exr"), inf_img);
    folder_case("EXR with an Inf pixel", d, first_image(d, ".exr"), {"contains NaN/Inf at (1,3)"});
  }
  {
    const fs::path d = image_folder(in / "f_not_image");
    write_bytes(first_image(d), text_bytes("plain text with a .png name\n"));
    folder_case("text named .png", d, first_image(d), {"unknown image format"});
  }
  rows.push_back(
      {"info: missing path", {"info", P(in / "nothing-here")}, 1, {P(in / "nothing-here") + ": ", "no such file"}});

  // generate: zero, negative and absurd parameters (usage errors), and unwritable outputs.
  const std::vector<std::string> gen = {"generate", "--material", "knit", "--sampling", "test13", "--backend", "cpu"};
  auto gen_case = [&](const std::string& name, std::vector<std::string> extra, int code,
                      std::vector<std::string> message) {
    std::vector<std::string> args = gen;
    args.insert(args.end(), extra.begin(), extra.end());
    rows.push_back({"generate " + name, args, code, message});
  };
  const std::string new_out = P(out / "new_folder");
  gen_case("size 0", {"--size", "0", "--out", new_out}, 2, {"--size"});
  gen_case("size -8", {"--size", "-8", "--out", new_out}, 2, {"--size"});
  gen_case("size 3", {"--size", "3", "--out", new_out}, 2, {"--size"});
  gen_case("size 5000", {"--size", "5000", "--out", new_out}, 2, {"--size"});
  gen_case("size text", {"--size", "big", "--out", new_out}, 2, {"--size"});
  gen_case("seed -1", {"--size", "8", "--seed", "-1", "--out", new_out}, 2, {"--seed"});
  gen_case("unknown material", {"--size", "8", "--material", "wood", "--out", new_out}, 2, {"--material"});
  gen_case("unknown format", {"--size", "8", "--format", "jpg", "--out", new_out}, 2, {"--format"});
  gen_case("no --out", {"--size", "8"}, 2, {"--out"});
  gen_case("btf to a .png name", {"--size", "8", "--format", "btf", "--out", P(out / "x.png")}, 1,
           {P(out / "x.png") + ": ", "FILE.btf"});
  gen_case("into a missing folder", {"--size", "8", "--out", P(out / "no" / "such" / "dir")}, 1,
           {P(out / "no" / "such")});
  gen_case("under a regular file", {"--size", "8", "--format", "btf", "--out", P(out / "a_file.txt" / "x.btf")}, 1,
           {P(out / "a_file.txt")});
  gen_case("folder over a regular file", {"--size", "8", "--out", P(out / "a_file.txt")}, 1, {P(out / "a_file.txt")});
  gen_case("btf over a folder", {"--size", "8", "--format", "btf", "--out", P(out / "existing_folder.btf")}, 1,
           {P(out / "existing_folder.btf")});
  fs::create_directories(out / "existing_folder.btf");
  write_bytes(out / "existing_folder.btf" / "keep.txt", text_bytes("keep\n"));
  rows.push_back({"unknown subcommand", {"compres", "x"}, 2, {"unknown subcommand 'compres'"}});
  rows.push_back({"info without arguments", {"info"}, 2, {"give --device or a file"}});
  rows.push_back({"info with an unknown option", {"info", "--bogus", P(out / "existing.btf")}, 2, {"--bogus"}});

  REQUIRE(rows.size() >= 40);
  run_sweep_rows(rows, scratch.path());
}

TEST_CASE("sweep: broken data that info does not read is refused by the readers, naming the file", "[sweep]") {
  ScratchDir scratch("sweep-lib");
  auto error_of = [](auto&& fn) -> std::string {
    try {
      fn();
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  SECTION("an image of another size in a folder") {
    const fs::path d = image_folder(scratch / "mixed");
    const fs::path odd = d / (std::string(kNames[3]) + ".png");
    write_png(odd, ramp_image(5, 4, 1.0f), 8, 1);
    ImageFolderSource src(d);
    (void)src.read_view(0);
    CHECK(error_of([&] { (void)src.read_view(1); }) == odd.string() + ": is 5x4, expected 4x4");
  }
  SECTION("a NaN pixel in a later EXR") {
    const fs::path d = image_folder(scratch / "later-nan", ".exr");
    const fs::path bad = d / (std::string(kNames[2]) + ".exr");
    Image img = ramp_image(4, 4, 1.0f);
    img.rgb[0] = std::nanf("");
    write_exr(bad, img);
    ImageFolderSource src(d);
    CHECK(error_of([&] { (void)src.read_view(1); }) == bad.string() + ": contains NaN/Inf at (0,0)");
  }
  SECTION("an RGBE file whose EXPOSURE makes a pixel overflow") {
    Image bright(2, 1);
    bright.rgb = {3e38f, 1, 1, 1, 1, 1};
    auto bytes = encode_rgbe(bright);
    std::string text(bytes.begin(), bytes.end());
    text.insert(text.find("\n\n"), "\nEXPOSURE=0.001");
    const fs::path p = scratch / "bright.hdr";
    write_bytes(p, text_bytes(text));
    CHECK_THAT(error_of([&] { (void)read_image_file(p); }),
               Catch::StartsWith(p.string() + ": ") && Catch::Contains("NaN/Inf"));
  }
  SECTION("a NaN in the U rows of one view of a DFMF") {
    auto bytes = tiny_dfmf(scratch.path());
    const DfmfLayout L = dfmf_layout(bytes);
    put_f32(bytes, L.u_values + 4 * (2 * 4 + 1), std::nanf(""));  // channel 0, row 2 (view 1, light 0)
    const fs::path p = scratch / "nan-u.btf";
    write_bytes(p, bytes);
    DfmfSource src(p);
    (void)src.read_view(0);
    CHECK_THAT(error_of([&] { (void)src.read_view(1); }),
               Catch::StartsWith(p.string() + ": channel 0: U contains NaN/Inf"));
  }
}
