// kill -9 during `vkbtf generate`, `compress`, `synthesize` and `tile`, at several moments (early,
// as soon as the temporary appears, once it holds a tenth and half of the finished output's
// bytes): under the output's name there is the old output byte for byte (or nothing when there
// was none), never a partial one; the only other entry is the hidden stale temporary; and the
// next run removes it and writes a complete output. The moments are conditions on the temporary,
// not timings: an attempt that finishes before its moment is checked as a complete run and
// tried again (a moment must be hit within a few attempts).
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "btf/open_btf.hpp"
#include "compress/compressed_file.hpp"
#include "sweep_fixtures.hpp"
#include "synth/tileset_file.hpp"

namespace fs = std::filesystem;
using namespace vkbtf::test;

namespace {

pid_t start_cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv_s{VKBTF_CLI_PATH};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// Entries of `dir` whose name is one of `names` or starts with ".NAME." (outputs and temporaries).
std::vector<std::string> entries_for(const fs::path& dir, const std::vector<std::string>& names) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    for (const std::string& name : names)
      if (n == name || n.rfind("." + name + ".", 0) == 0) found.push_back(n);
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::uintmax_t bytes_under(const fs::path& p) {
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return fs::file_size(p, ec);
  std::uintmax_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(p, ec))
    if (e.is_regular_file(ec)) n += e.file_size(ec);
  return n;
}

enum class Moment { Early, TempAppears, TempTenth, TempHalf };
const char* moment_name(Moment m) {
  switch (m) {
    case Moment::Early: return "early (30 ms after the start)";
    case Moment::TempAppears: return "as soon as the temporary appears";
    case Moment::TempTenth: return "once the temporary holds a tenth of the output";
    case Moment::TempHalf: return "once the temporary holds half of the output";
  }
  return "";
}

// One command writing `name` in `dir` (plus `also`: files it writes beside it, e.g. pictures).
struct KillCase {
  fs::path dir;
  std::string name;
  std::vector<std::string> also;
  std::vector<std::string> old_args;  // writes the old outputs (empty: there are none)
  std::vector<std::string> args;      // the run to kill, and the next run
};

// Starts case.args and kills it at `moment`; false when it finished first (exit status checked).
bool run_and_kill(const KillCase& c, Moment moment, std::uintmax_t full_bytes, fs::path& temp) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = start_cli(c.args);
  temp = c.dir / ("." + c.name + ".tmp-" + std::to_string(pid));
  int status = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(300)) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      REQUIRE(WIFEXITED(status));
      REQUIRE(WEXITSTATUS(status) == 0);
      return false;
    }
    bool now = false;
    switch (moment) {
      case Moment::Early: now = std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(30); break;
      case Moment::TempAppears: now = fs::exists(temp); break;
      case Moment::TempTenth: now = fs::exists(temp) && bytes_under(temp) >= full_bytes / 10; break;
      case Moment::TempHalf: now = fs::exists(temp) && bytes_under(temp) >= full_bytes / 2; break;
    }
    if (now) break;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  REQUIRE(::kill(pid, SIGKILL) == 0);
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  if (WIFEXITED(status)) {  // it finished between the check and the kill
    REQUIRE(WEXITSTATUS(status) == 0);
    return false;
  }
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);
  return true;
}

// The state every kill must leave: the old outputs byte for byte (or nothing where there were
// none), and apart from them only this run's hidden temporaries.
void check_after_kill(const KillCase& c, const std::map<std::string, std::vector<unsigned char>>& old_state,
                      const fs::path& temp) {
  auto now = snapshot(c.dir);
  const std::string pid_suffix = temp.filename().string().substr(temp.filename().string().rfind(".tmp-"));
  for (auto it = now.begin(); it != now.end();) {
    const std::string top = fs::path(it->first).begin()->string();
    const bool this_temp = top.size() > pid_suffix.size() && top[0] == '.' &&
                           top.compare(top.size() - pid_suffix.size(), pid_suffix.size(), pid_suffix) == 0;
    it = this_temp ? now.erase(it) : std::next(it);
  }
  CHECK(now == old_state);
}

void check_complete_run(const KillCase& c) {
  std::vector<std::string> names = c.also;
  names.push_back(c.name);
  std::sort(names.begin(), names.end());
  CHECK(entries_for(c.dir, names) == names);  // no temporary left, every output present
  // The output opens as a whole and its last view reads back.
  const fs::path out = c.dir / c.name;
  if (vkbtf::synth::is_tile_set_file(out)) {
    const vkbtf::synth::TileSet tiles(out);
    CHECK(tiles.view_count() > 0);
  } else if (vkbtf::is_compressed_file(out)) {
    const vkbtf::CompressedBtf file(out);
    CHECK(file.read_view_pca(file.info().views.size() - 1).width == file.info().width);
  } else {
    auto source = vkbtf::open_btf(out);
    CHECK(source->read_view(source->info().views.size() - 1).size() == source->info().lights.size());
  }
}

void restore(const KillCase& c, const std::map<std::string, std::vector<unsigned char>>& old_state) {
  for (const auto& e : fs::directory_iterator(c.dir)) {
    const std::string n = e.path().filename().string();
    bool ours = n == c.name || n.rfind("." + c.name + ".", 0) == 0;
    for (const std::string& a : c.also) ours = ours || n == a || n.rfind("." + a + ".", 0) == 0;
    if (ours) fs::remove_all(e.path());
  }
  for (const auto& [rel, bytes] : old_state) {
    if (bytes == std::vector<unsigned char>{'<', 'd', 'i', 'r', '>'}) fs::create_directories(c.dir / rel);
    else {
      fs::create_directories((c.dir / rel).parent_path());
      write_bytes(c.dir / rel, bytes);
    }
  }
}

// For each moment: kill (a few attempts until one lands before the end), check the state, run
// again and check that the stale temporary is gone and the output complete.
void kill_at_every_moment(const KillCase& c) {
  if (!c.old_args.empty()) {
    const CliResult old_run = run_cli(c.old_args);
    INFO(old_run.err);
    REQUIRE(old_run.exit_code == 0);
  }
  const auto old_state = snapshot(c.dir);
  // A complete run gives the size the moments are measured against.
  const CliResult reference = run_cli(c.args);
  INFO(reference.err);
  REQUIRE(reference.exit_code == 0);
  check_complete_run(c);
  const std::uintmax_t full_bytes = bytes_under(c.dir / c.name);
  REQUIRE(full_bytes > 0);
  restore(c, old_state);
  REQUIRE(snapshot(c.dir) == old_state);

  for (const Moment m : {Moment::Early, Moment::TempAppears, Moment::TempTenth, Moment::TempHalf}) {
    INFO("kill " << moment_name(m) << " of: " << c.args[0] << " -> " << c.name);
    bool landed = false;
    for (int attempt = 0; attempt < 4 && !landed; ++attempt) {
      fs::path temp;
      landed = run_and_kill(c, m, full_bytes, temp);
      if (!landed) {
        check_complete_run(c);
        restore(c, old_state);
        continue;
      }
      check_after_kill(c, old_state, temp);
      if (m != Moment::Early) CHECK(fs::exists(temp));  // the kill did land mid-write
      const CliResult again = run_cli(c.args);
      INFO(again.err);
      REQUIRE(again.exit_code == 0);
      check_complete_run(c);  // the stale temporary is gone
      restore(c, old_state);
    }
    CHECK(landed);
  }
}

}  // namespace

TEST_CASE("kill -9 during generate of an image folder keeps the old folder and the next run cleans up", "[kill][cli]") {
  ScratchDir dir("kill-folder");
  const std::string out = (dir / "material").string();
  const std::vector<std::string> base = {"generate", "--material", "weave", "--backend", "cpu",
                                         "--format", "png",        "--out", out};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), base.begin(), base.end());
    return extra;
  };
  kill_at_every_moment({dir.path(),
                        "material",
                        {},
                        with({"--sampling", "test13", "--size", "8", "--seed", "7"}),
                        with({"--sampling", "bonn81", "--size", "16", "--seed", "8"})});
}

TEST_CASE("kill -9 during generate of a .btf keeps the old file and the next run cleans up", "[kill][cli]") {
  ScratchDir dir("kill-btf");
  const std::string out = (dir / "material.btf").string();
  const std::vector<std::string> base = {"generate", "--material", "weave", "--backend", "cpu",
                                         "--format", "btf",        "--out", out};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), base.begin(), base.end());
    return extra;
  };
  kill_at_every_moment({dir.path(),
                        "material.btf",
                        {},
                        with({"--sampling", "test13", "--size", "8", "--seed", "7"}),
                        with({"--sampling", "bonn81", "--size", "32", "--seed", "8"})});
}

namespace {

// The inputs of the compress, synthesize and tile cases: a 32 x 32 bonn81 DFMF, its compressed
// file (C = 4) and a tile set of it (T = 16), all written by the CLI on the CPU.
struct KillInputs {
  ScratchDir scratch{"kill-inputs"};
  fs::path btf = scratch / "in.btf", compressed = scratch / "in.exr", tiles = scratch / "tiles.exr";
  KillInputs() {
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"generate", "--material", "leather", "--sampling", "bonn81", "--size", "32", "--backend", "cpu",
              "--format", "btf", "--out", btf.string()},
             {"compress", btf.string(), "-c", "4", "--backend", "cpu", "--out", compressed.string()},
             {"synthesize", compressed.string(), "--tile-size", "16", "--overlap", "2", "--tries", "4", "--backend",
              "cpu", "--out", tiles.string()}}) {
      const CliResult r = run_cli(args);
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
    }
  }
};

}  // namespace

TEST_CASE("kill -9 during compress keeps the old file (or leaves none) and the next run cleans up", "[kill][cli]") {
  const KillInputs inputs;
  ScratchDir dir("kill-compress");
  const std::string out = (dir / "material.exr").string();
  const std::vector<std::string> args = {"compress", inputs.btf.string(), "-c",    "6",     "--backend",
                                         "cpu",      "--storage",         "float", "--out", out};
  kill_at_every_moment({dir.path(),
                        "material.exr",
                        {},
                        {"compress", inputs.btf.string(), "-c", "2", "--backend", "cpu", "--out", out},
                        args});
  ScratchDir fresh("kill-compress-fresh");
  std::vector<std::string> fresh_args = args;
  fresh_args.back() = (fresh / "material.exr").string();
  kill_at_every_moment({fresh.path(), "material.exr", {}, {}, fresh_args});  // no old file: nothing or all of it
}

TEST_CASE("kill -9 during synthesize keeps the old tile set and pictures and the next run cleans up", "[kill][cli]") {
  const KillInputs inputs;
  ScratchDir dir("kill-synthesize");
  const std::string out = (dir / "tiles.exr").string();
  auto synthesize = [&](const char* seed) {
    return std::vector<std::string>{"synthesize",  inputs.compressed.string(),
                                    "--tile-size", "16",
                                    "--overlap",   "2",
                                    "--tries",     "16",
                                    "--seed",      seed,
                                    "--backend",   "cpu",
                                    "--out",       out};
  };
  kill_at_every_moment({dir.path(),
                        "tiles.exr",
                        {"tiles.atlas.png", "tiles.seams.png", "tiles.preview.png"},
                        synthesize("3"),
                        synthesize("4")});
}

TEST_CASE("kill -9 during tile keeps the old file and the next run cleans up", "[kill][cli]") {
  const KillInputs inputs;
  ScratchDir dir("kill-tile");
  const std::string out = (dir / "tiled.exr").string();
  kill_at_every_moment({dir.path(),
                        "tiled.exr",
                        {},
                        {"tile", inputs.tiles.string(), "--size", "24x24", "--seed", "5", "--out", out},
                        {"tile", inputs.tiles.string(), "--size", "96x96", "--seed", "6", "--out", out}});
}
