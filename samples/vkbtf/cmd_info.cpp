// `vkbtf info`: the Vulkan device and the limits the engine relies on (--device), or a summary of
// a BTF (image folder, Bonn .btf, compressed file) or of a tile set.
#include <cstdio>
#include <filesystem>

#include "compress/compressed_file.hpp"
#include "compress/open_input.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "synth/tileset_file.hpp"

namespace fs = std::filesystem;

namespace vkbtf::cli {

namespace {

std::string sampling_name(const DirectionSet& set) {
  for (const char* name : {"bonn81", "ubo151", "test13"})
    if (set == sampling_by_name(name)) return name;
  return "custom";
}

void print_directions(const char* what, const DirectionSet& set) {
  std::printf("%-8s %zu directions (%s)", what, set.size(), sampling_name(set).c_str());
  double max_theta = 0;
  for (const auto& d : set) max_theta = std::max(max_theta, d.theta_deg);
  std::printf(", θ up to %.1f°\n", max_theta);
}

}  // namespace

int run_info(const InfoOptions& o) {
  if (o.device) {
    auto ctx = gpu::Context::create();
    std::fputs(ctx->device_report().c_str(), stdout);
  }
  if (!o.file.empty()) {
    if (synth::is_tile_set_file(o.file)) {
      std::fputs(synth::TileSet(o.file).summary_text().c_str(), stdout);
      return 0;
    }
    const BtfFileKind kind = detect_btf_kind(o.file);
    if (kind == BtfFileKind::Compressed) {
      std::fputs(CompressedBtf(o.file).summary_text().c_str(), stdout);
      return 0;
    }
    auto source = open_btf_input(o.file);
    const BtfInfo& info = source->info();
    std::printf("file     %s\n", o.file.c_str());
    std::printf("kind     %s\n", to_string(kind).c_str());
    std::printf("size     %d x %d texels\n", info.width, info.height);
    print_directions("views", info.views);
    print_directions("lights", info.lights);
    std::printf("images   %zu\n", info.image_count());
  }
  return 0;
}

}  // namespace vkbtf::cli
