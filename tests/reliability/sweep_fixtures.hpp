// Fixtures of the bad-input sweep: a small valid DFMF (DfmfWriter) with the offsets of its fields,
// small valid image folders, byte patches, a snapshot of a folder tree (names and bytes) to prove
// that a failed command changed nothing, and the runner of a table of rows.
#pragma once
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "btf/dfmf.hpp"
#include "btf/image_folder.hpp"
#include "support.hpp"

namespace vkbtf::test {

// Every entry under `root` (relative path -> bytes; folders map to "<dir>").
inline std::map<std::string, std::vector<unsigned char>> snapshot(const std::filesystem::path& root) {
  std::map<std::string, std::vector<unsigned char>> s;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const std::string rel = std::filesystem::relative(e.path(), root).string();
    if (e.is_directory()) s[rel] = {'<', 'd', 'i', 'r', '>'};
    else s[rel] = read_bytes(e.path());
  }
  return s;
}

// One command line of the sweep: the exit code it must give and the texts its stderr must hold.
struct SweepRow {
  std::string name;
  std::vector<std::string> args;
  int exit_code;
  std::vector<std::string> message;  // each must appear in stderr
};

// Runs every row through the built `vkbtf`: no signal, the exit code, each message, no uncaught
// exception text, and the whole tree under `root` byte-identical afterwards.
inline void run_sweep_rows(const std::vector<SweepRow>& rows, const std::filesystem::path& root) {
  const auto before = snapshot(root);
  for (const auto& row : rows) {
    const CliResult r = run_cli(row.args);
    INFO("row: " << row.name << "\nstderr: " << r.err << "stdout: " << r.out);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == row.exit_code);
    for (const auto& m : row.message) CHECK_THAT(r.err, Catch::Contains(m));
    CHECK(r.err.find("terminate") == std::string::npos);
    CHECK(snapshot(root) == before);
  }
}

inline std::vector<unsigned char> text_bytes(const std::string& s) { return {s.begin(), s.end()}; }

inline Image ramp_image(int w, int h, float scale) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = scale * static_cast<float>(i % 17) / 16.0f;
  return img;
}

// 2 views x 2 lights, 4 x 4 texels: rows 4 <= cols 16, so U is the 4 x 4 identity and SxV holds the values.
inline BtfInfo tiny_info() {
  BtfInfo info;
  info.width = info.height = 4;
  info.views = DirectionSet("sweep views", {{0, 0}, {30, 90}});
  info.lights = DirectionSet("sweep lights", {{0, 0}, {45, 180}});
  return info;
}

inline std::vector<unsigned char> tiny_dfmf(const std::filesystem::path& scratch) {
  const auto file = scratch / "tiny-source.btf";
  {
    const BtfInfo info = tiny_info();
    DfmfWriter w(file, info);
    for (std::size_t v = 0; v < 2; ++v) w.write_view(v, {ramp_image(4, 4, 1.0f + v), ramp_image(4, 4, 2.0f + v)});
    w.finish();
  }
  auto bytes = read_bytes(file);
  std::filesystem::remove(file);
  return bytes;
}

inline std::uint32_t u32_at(const std::vector<unsigned char>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
inline void put_u32(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v) {
  std::memcpy(b.data() + at, &v, 4);
}
inline void put_f32(std::vector<unsigned char>& b, std::size_t at, float v) { std::memcpy(b.data() + at, &v, 4); }

// Offsets inside tiny_dfmf's bytes (signature "!DFMF08FC", no rotations), counted back from the
// end: each channel is u8 + 3 u32 + S[4] + U[4 x 4] + SxV[16 x 4] floats = 349 bytes; before the
// channels come nComponents, colorModel, colorMean[3], colorTransform[9] (56 bytes), before them
// width and height, before them the directions (nViews, then 2 x (θ, φ, nLights, 2 x (θ, φ))).
struct DfmfLayout {
  std::size_t meta_size = 9, version = 13, views_count = 0, width = 0, height = 0, components = 0;
  std::size_t channel[3] = {0, 0, 0};                      // each channel's scalar-size byte
  std::size_t s_values = 0, u_values = 0, sxv_values = 0;  // channel 0's first S, U and SxV values
};

inline DfmfLayout dfmf_layout(const std::vector<unsigned char>& b) {
  constexpr std::size_t kChannel = 1 + 12 + 4 * (4 + 16 + 64);
  DfmfLayout l;
  for (int c = 0; c < 3; ++c) l.channel[c] = b.size() - (3 - c) * kChannel;
  l.components = l.channel[0] - 56;
  l.width = l.components - 8;
  l.height = l.width + 4;
  l.views_count = l.width - (4 + 2 * (8 + 4 + 2 * 8));
  l.s_values = l.channel[0] + 13;
  l.u_values = l.s_values + 16;
  l.sxv_values = l.u_values + 64;
  return l;
}

}  // namespace vkbtf::test
