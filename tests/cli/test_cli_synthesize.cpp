// `vkbtf synthesize` and `vkbtf tile` end to end: the tile set, the report (table and JSON) and the
// pictures; the tiled compressed BTF; bad inputs give clear errors, the documented exit codes and
// no output.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "compress/compressed_file.hpp"
#include "io/image_io.hpp"
#include "support.hpp"
#include "synth/synth_files.hpp"
#include "synth/tileset_file.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

TEST_CASE("cli synthesize: tile set, JSON report, pictures, tile writes a compressed BTF", "[cli][synth]") {
  const fs::path input = test::compressed_material("leather");
  test::ScratchDir dir("cli-synth");
  const fs::path tiles = dir / "tiles.exr", report = dir / "report.json";
  const auto started = std::chrono::steady_clock::now();
  const auto r = run_cli({"--quiet", "synthesize", input.string(), "--out", tiles.string(), "--tile-size", "16",
                          "--overlap", "2", "--tries", "32", "--seed", "5", "--backend", "cpu", "--view-weights",
                          "solid-angle", "--report", report.string()});
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("seam boundary-gradient ratio") != std::string::npos);
  const synth::TileSet set(tiles);
  CHECK(set.tile_size() == 16);
  CHECK(set.seed() == 5);
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["search"]["tries"] == 32);
  CHECK(j["view_weights"] == "solid-angle");
  REQUIRE(j["overlaps"].size() == 16);
  for (const auto& o : j["overlaps"]) {
    CHECK(o["d"].get<double>() >= 0);
    CHECK(o["d_max"].get<double>() > 0);
    CHECK(o["seam_cost"].get<double>() >= 0);
    if (j["search"]["accepted"].get<bool>()) CHECK(o["d"].get<double>() < o["d_max"].get<double>());
  }
  // The stages are timed one after another inside the total, and the total inside the command's run.
  double stages = 0;
  for (const char* stage : {"features", "search", "seams", "interiors", "atlas", "write", "quality", "pictures"})
    stages += j["seconds"][stage].get<double>();
  const double total = j["seconds"]["total"].get<double>();
  CHECK(j["seconds"]["search"].get<double>() > 0);  // 32 sets were scored
  CHECK(stages <= total * 1.0001);
  CHECK(total <= wall_seconds);
  CHECK(j["quality"]["pairs"] == 16);
  // Every tile has its own interior; the report states the random-pair epsilon and the sets drawn.
  CHECK(j["interiors"].size() == 16);
  CHECK(j["search"]["random_pair_epsilon"].get<double>() > 0);
  CHECK(j["search"]["drawn"].get<int>() >= 32);
  for (const char* name : {"tiles.atlas.png", "tiles.seams.png", "tiles.preview.png"}) {
    INFO(name);
    CHECK(fs::exists(dir / name));
  }
  CHECK(read_image_file(dir / "tiles.atlas.png").width == 64);
  // The atlas picture's 24 interior tile edges (3 boundaries × 4 tiles, each way), worst first;
  // the first worst_edges (1 to 4) drawn in yellow over the seams picture, on both sides of the edge.
  REQUIRE(j["tile_edges"].size() == 24);
  const auto off = [](const nlohmann::json& e) { return std::abs(e["gradient_ratio"].get<double>() - 1.0); };
  for (std::size_t i = 1; i < 24; ++i) CHECK(off(j["tile_edges"][i - 1]) >= off(j["tile_edges"][i]));
  const std::size_t marked = j["worst_edges"].get<std::size_t>();
  CHECK(marked >= 1);
  CHECK(marked <= 4);
  const Image seams = read_image_file(dir / "tiles.seams.png");
  const nlohmann::json& worst = j["tile_edges"][0];
  const bool vertical = worst["orientation"] == "vertical";
  const int ex = worst["x"].get<int>(), ey = worst["y"].get<int>();
  for (int i = 0; i < 16; ++i)
    for (int side = -1; side <= 0; ++side) {
      const float* p = vertical ? seams.at(ex + side, ey + i) : seams.at(ex + i, ey + side);
      CHECK((p[0] > 0.99f && p[1] > 0.99f && p[2] < 0.01f));
    }
  CHECK(r.out.find("tile edges of the atlas picture") != std::string::npos);
  CHECK(read_image_file(dir / "tiles.preview.png").width == 64 + 4 + 64);

  const fs::path tiled = dir / "tiled.exr";
  const auto t = run_cli({"--quiet", "tile", tiles.string(), "--size", "48x32", "--out", tiled.string()});
  INFO(t.out << t.err);
  REQUIRE(t.exit_code == 0);
  const CompressedBtf file(tiled);
  CHECK(file.info().width == 48);
  CHECK(file.info().height == 32);
  CHECK(file.components() == 5);

  SECTION("tile: bad inputs") {
    auto bad = run_cli({"--quiet", "tile", input.string(), "--size", "8x8", "--out", (dir / "x.exr").string()});
    CHECK(bad.exit_code == 1);
    CHECK(bad.err.find("is a compressed BTF, not a tile set") != std::string::npos);
    bad = run_cli({"--quiet", "tile", tiles.string(), "--size", "8by8", "--out", (dir / "x.exr").string()});
    CHECK(bad.exit_code == 2);
    bad = run_cli({"--quiet", "tile", tiles.string(), "--size", "0x8", "--out", (dir / "x.exr").string()});
    CHECK(bad.exit_code == 1);
    CHECK(bad.err.find("out of range") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "x.exr"));
  }
}

TEST_CASE("cli synthesize: bad inputs give clear errors and leave no output", "[cli][synth]") {
  const fs::path input = test::compressed_material("leather");
  test::ScratchDir dir("cli-synth-bad");
  const fs::path out = dir / "tiles.exr";
  struct Case {
    std::vector<std::string> extra;
    int code;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"--tile-size", "24"}, 2, "power of two"},
      {{"--tile-size", "128"}, 1, "cannot hold"},
      {{"--epsilon", "0"}, 2, ""},
      {{"--epsilon", "-0.5"}, 2, ""},
      {{"--tile-size", "16", "--overlap", "4"}, 1, "less than T/4"},
      {{"--tries", "0"}, 2, ""},
      {{"--view-weights", "area"}, 2, ""},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"--quiet", "synthesize", input.string(), "--out", out.string(), "--backend", "cpu"};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const auto r = run_cli(args);
    INFO(c.extra[0] << " " << c.extra[1] << ": " << r.err);
    CHECK(r.exit_code == c.code);
    if (!c.message.empty()) CHECK(r.err.find(c.message) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
    CHECK_FALSE(fs::exists(dir / "tiles.atlas.png"));
  }
  // Not a compressed file: a PNG, a missing file.
  test::write_bytes(dir / "junk.exr", {0, 1, 2, 3});
  auto r = run_cli({"--quiet", "synthesize", (dir / "junk.exr").string(), "--out", out.string(), "--backend", "cpu"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find((dir / "junk.exr").string() + ":") != std::string::npos);
  r = run_cli({"--quiet", "synthesize", (dir / "none.exr").string(), "--out", out.string(), "--backend", "cpu"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("does not exist") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  std::size_t left = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) left += e.path().filename() != "junk.exr";
  CHECK(left == 0);
}

TEST_CASE("cli synthesize: T = 8 on a 32^2 exemplar keeps the tile set and says which quality figure is not measurable",
          "[cli][synth]") {
  const fs::path input = test::compressed_material("leather", 32);
  test::ScratchDir dir("cli-synth-t8");
  const fs::path tiles = dir / "tiles.exr", report = dir / "report.json";
  const auto r =
      run_cli({"--quiet", "synthesize", input.string(), "--out", tiles.string(), "--tile-size", "8", "--overlap", "1",
               "--tries", "8", "--seed", "2", "--backend", "cpu", "--report", report.string()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const synth::TileSet set(tiles);
  CHECK(set.tile_size() == 8);
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& q = j["quality"];
  REQUIRE(q["notes"].is_array());
  REQUIRE_FALSE(q["notes"].empty());
  // Every figure left null has its note (table, stderr and JSON); the others are numbers.
  int unmeasured = 0;
  for (const char* figure : {"seam_gradient_ratio", "edge_gradient_ratio"}) {
    INFO(figure);
    const std::string name = std::string(figure) == "seam_gradient_ratio" ? "seam boundary-gradient ratio"
                                                                          : "tile-edge boundary-gradient ratio";
    if (q[figure].is_null()) {
      ++unmeasured;
      CHECK(r.out.find(name + " not measurable:") != std::string::npos);
      CHECK(r.err.find("note: " + name + " not measurable:") != std::string::npos);
      CHECK(r.out.find("not measurable (see the note)") != std::string::npos);
    } else {
      CHECK(q[figure]["mean"].get<double>() > 0);
    }
  }
  CHECK(unmeasured >= 1);
  CHECK(static_cast<int>(q["notes"].size()) >= unmeasured);
  CHECK(q["histogram_distance"]["mean"].get<double>() >= 0);
  CHECK(q["autocorrelation_lag_T"]["mean"].is_number());
}

TEST_CASE("cli synthesize and tile: file names that are not UTF-8 reach the JSON report and settings as U+FFFD",
          "[cli][synth]") {
  test::ScratchDir dir("cli-synth-utf8");
  const fs::path input = dir / std::string("leather-\xfd.exr");
  fs::copy_file(test::compressed_material("leather", 32), input);
  const fs::path tiles = dir / std::string("tiles-\xff.exr"), report = dir / "report.json";
  const auto r = run_cli({"--quiet", "synthesize", input.string(), "--out", tiles.string(), "--tile-size", "8",
                          "--overlap", "1", "--tries", "4", "--backend", "cpu", "--report", report.string()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["output"] == (dir / "tiles-\xef\xbf\xbd.exr").string());
  CHECK(j["input"] == (dir / "leather-\xef\xbf\xbd.exr").string());
  // The tile set's text attributes are UTF-8 (its reader refuses anything else).
  CHECK(synth::TileSet(tiles).header().source == (dir / "leather-\xef\xbf\xbd.exr").string());
  const fs::path tiled = dir / std::string("tiled-\xfe.exr");
  const auto t = run_cli({"--quiet", "tile", tiles.string(), "--size", "16x16", "--out", tiled.string()});
  INFO(t.out << t.err);
  REQUIRE(t.exit_code == 0);
  const CompressedBtf file(tiled);
  const nlohmann::json settings = nlohmann::json::parse(file.header().settings);
  CHECK(settings["tile_set"] == (dir / "tiles-\xef\xbf\xbd.exr").string());
  CHECK(nlohmann::json::parse(file.summary_json())["path"] == (dir / "tiled-\xef\xbf\xbd.exr").string());
}

TEST_CASE(
    "cli synthesize: a failure after the atlas is written (a picture cannot be written) leaves no tile set and no "
    "picture",
    "[cli][synth]") {
  const fs::path input = test::compressed_material("leather");
  test::ScratchDir dir("cli-synth-late-failure");
  const fs::path tiles = dir / "tiles.exr";
  // The preview's name is taken by a folder: found only when the pictures are written, after the
  // quality stage; the tile set is complete by then but not yet under its name.
  fs::create_directories(dir / "tiles.preview.png" / "inside");
  const auto r = run_cli({"--quiet", "synthesize", input.string(), "--out", tiles.string(), "--tile-size", "16",
                          "--overlap", "2", "--tries", "8", "--backend", "cpu"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("tiles.preview.png") != std::string::npos);
  CHECK_FALSE(fs::exists(tiles));
  CHECK_FALSE(fs::exists(dir / "tiles.atlas.png"));
  CHECK_FALSE(fs::exists(dir / "tiles.seams.png"));
  CHECK(fs::is_directory(dir / "tiles.preview.png" / "inside"));  // untouched
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    entries += e.path().filename() == "tiles.preview.png" ? 0 : 1;
  CHECK(entries == 0);  // no temporary left either
}

TEST_CASE("cli synthesize: with no options every built-in material at 64^2 and 128^2 synthesizes without a warning",
          "[cli][synth][gpu]") {
  test::ScratchDir dir("cli-synth-defaults");
  for (const int size : {64, 128})
    for (const char* material : {"knit", "leather", "pebbles", "weave"}) {
      const fs::path input = test::compressed_material(material, size);
      const std::string name = std::string(material) + "-" + std::to_string(size);
      const fs::path tiles = dir / (name + ".exr"), report = dir / (name + ".json");
      const auto r = run_cli({"synthesize", input.string(), "--out", tiles.string(), "--report", report.string()});
      INFO(name << "\n" << r.out << r.err);
      REQUIRE(r.exit_code == 0);
      CHECK(r.err.find("warning") == std::string::npos);
      CHECK(r.out.find("warning") == std::string::npos);
      CHECK(r.out.find("(auto: the 0.25 quantile") != std::string::npos);
      std::ifstream in(report);
      const nlohmann::json j = nlohmann::json::parse(in);
      // T: the largest power of two ≤ 64 and ≤ half the side; overlap T/8.
      const int expected_tile = size == 64 ? 32 : 64;
      CHECK(j["settings"]["tile_size"] == expected_tile);
      CHECK(j["settings"]["overlap"] == expected_tile / 8);
      const nlohmann::json& e = j["epsilon"];
      CHECK(e["auto"] == true);
      CHECK(e["quantile"] == 0.25);
      CHECK(e["tries"] == 256);
      const double share = e["accepted_share"].get<double>();
      CHECK(share == Approx(e["accepted_count"].get<double>() / 256));
      CHECK(share >= 0.2);
      CHECK(share <= 0.3);
      CHECK(j["search"]["accepted"] == true);
      CHECK(j["search"]["warning"] == "");
      const double epsilon = e["value"].get<double>();
      CHECK(epsilon > 0);
      CHECK(j["settings"]["epsilon"] == epsilon);
      // The kept set meets the ε used, overlap by overlap.
      for (const auto& o : j["overlaps"]) {
        CHECK(o["d"].get<double>() < o["d_max"].get<double>());
        CHECK(o["d_max"].get<double>() > 0);
      }
      // The tile-set header records the ε used and the resolved sizes.
      const synth::TileSet set(tiles);
      CHECK(set.header().epsilon == epsilon);
      CHECK(set.tile_size() == expected_tile);
      CHECK(set.header().overlap == expected_tile / 8);
      CHECK(set.header().settings.find("\"epsilon_rule\": \"auto\"") != std::string::npos);
    }
}

TEST_CASE("cli synthesize: a tile size alone takes the overlap T/8, and a given epsilon is used as given",
          "[cli][synth]") {
  const fs::path input = test::compressed_material("pebbles");
  test::ScratchDir dir("cli-synth-given");
  const fs::path tiles = dir / "tiles.exr", report = dir / "report.json";
  const auto r = run_cli({"--quiet", "synthesize", input.string(), "--out", tiles.string(), "--tile-size", "32",
                          "--epsilon", "2.5", "--tries", "16", "--backend", "cpu", "--report", report.string()});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["settings"]["tile_size"] == 32);
  CHECK(j["settings"]["overlap"] == 4);
  CHECK(j["epsilon"]["auto"] == false);
  CHECK(j["epsilon"]["value"] == 2.5);
  CHECK(j["epsilon"]["quantile"].is_null());
  CHECK(synth::TileSet(tiles).header().epsilon == 2.5);
  CHECK(r.out.find("epsilon 2.5 (given)") != std::string::npos);
  const auto bad =
      run_cli({"--quiet", "synthesize", input.string(), "--out", (dir / "x.exr").string(), "--epsilon", "often"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("epsilon often is neither auto nor a number") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "x.exr"));
}
