// Atomic outputs: whole file or nothing, old file untouched on failure, stale temporaries of dead
// processes cleaned (any name in the folder), living ones kept.
#include <catch2/catch.hpp>

#include <csignal>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using vkbtf::AtomicOutput;

static std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

static std::size_t count_entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST_CASE("atomic output: commit replaces the target, abandon leaves it untouched", "[core]") {
  vkbtf::test::ScratchDir dir("atomic");
  const fs::path target = dir / "out.txt";
  std::ofstream(target) << "old";
  {
    AtomicOutput out(target);
    std::ofstream(out.temp_path()) << "new but unfinished";
    CHECK(read_text(target) == "old");
    // destroyed without commit: as if the work failed
  }
  CHECK(read_text(target) == "old");
  CHECK(count_entries(dir.path()) == 1);
  {
    AtomicOutput out(target);
    std::ofstream(out.temp_path()) << "new";
    out.commit();
  }
  CHECK(read_text(target) == "new");
  CHECK(count_entries(dir.path()) == 1);
}

TEST_CASE("atomic output: a folder is replaced whole", "[core]") {
  vkbtf::test::ScratchDir dir("atomic-dir");
  const fs::path target = dir / "folder";
  fs::create_directory(target);
  std::ofstream(target / "stale.txt") << "x";
  {
    AtomicOutput out(target, AtomicOutput::Kind::Directory);
    std::ofstream(out.temp_path() / "a.txt") << "a";
    out.commit();
  }
  CHECK(fs::exists(target / "a.txt"));
  CHECK_FALSE(fs::exists(target / "stale.txt"));
  CHECK(count_entries(dir.path()) == 1);
}

TEST_CASE("atomic output: stale temporaries of dead processes are removed, of any name", "[core]") {
  vkbtf::test::ScratchDir dir("atomic-stale");
  const fs::path target = dir / "out.bin";
  // PID 999999999 is above the kernel's pid_max: no such process can exist.
  const fs::path stale = dir / ".out.bin.tmp-999999999";
  std::ofstream(stale) << "partial";
  const fs::path other = dir / ".other.bin.tmp-999999999";  // a dead run that wrote another file
  std::ofstream(other) << "someone else's";
  const fs::path other_folder = dir / ".tiles.tmp-999999999";  // and a folder
  fs::create_directory(other_folder);
  std::ofstream(other_folder / "part.png") << "x";
  const fs::path dotted = dir / ".a.tmp-1.tmp-999999999";  // the last tag decides
  std::ofstream(dotted) << "x";
  vkbtf::write_file_atomically(target, "abc", 3);
  CHECK_FALSE(fs::exists(stale));
  CHECK_FALSE(fs::exists(other));
  CHECK_FALSE(fs::exists(other_folder));
  CHECK_FALSE(fs::exists(dotted));
  CHECK(read_text(target) == "abc");
  CHECK(count_entries(dir.path()) == 1);
}

TEST_CASE("atomic output: temporaries of living processes and other hidden files stay", "[core]") {
  vkbtf::test::ScratchDir dir("atomic-alive");
  // A child that sleeps until it is killed: a living process that is not this one.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::pause();
    ::_exit(0);
  }
  const fs::path of_child = dir / (".busy.exr.tmp-" + std::to_string(child));
  const fs::path of_parent = dir / (".busy2.exr.tmp-" + std::to_string(::getppid()));
  const fs::path of_self = dir / (".busy3.exr.tmp-" + std::to_string(::getpid()));
  const std::vector<fs::path> kept = {of_child,
                                      of_parent,
                                      of_self,
                                      dir / ".hidden",
                                      dir / ".x.tmp-",
                                      dir / ".x.tmp-12a",
                                      dir / ".tmp-999999999",
                                      dir / "x.tmp-999999999"};
  for (const fs::path& p : kept) std::ofstream(p) << "in use";
  vkbtf::write_file_atomically(dir / "out.bin", "abc", 3);
  for (const fs::path& p : kept) {
    INFO(p.filename().string());
    CHECK(fs::exists(p));
  }
  // Once the child is gone its temporary is stale, and the next write there removes it.
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  vkbtf::write_file_atomically(dir / "out2.bin", "abc", 3);
  CHECK_FALSE(fs::exists(of_child));
  CHECK(fs::exists(of_parent));
  CHECK(fs::exists(of_self));
}

TEST_CASE("atomic output: an old folder of another name left by a killed commit is put back", "[core]") {
  vkbtf::test::ScratchDir dir("atomic-old-other");
  fs::create_directory(dir / ".views.old-999999999");
  std::ofstream(dir / ".views.old-999999999" / "old.txt") << "old";
  vkbtf::write_file_atomically(dir / "unrelated.bin", "abc", 3);
  CHECK(read_text(dir / "views" / "old.txt") == "old");
  CHECK_FALSE(fs::exists(dir / ".views.old-999999999"));
}

TEST_CASE("atomic output: an old folder moved aside by a killed commit is put back", "[core]") {
  vkbtf::test::ScratchDir dir("atomic-old");
  const fs::path target = dir / "folder";
  // What a kill -9 between "move the old folder aside" and "rename the new one in" leaves behind.
  fs::create_directory(dir / ".folder.old-999999999");
  std::ofstream(dir / ".folder.old-999999999" / "old.txt") << "old";
  fs::create_directory(dir / ".folder.tmp-999999999");
  {
    AtomicOutput out(target, AtomicOutput::Kind::Directory);
    CHECK(read_text(target / "old.txt") == "old");  // restored before any new work
    CHECK_FALSE(fs::exists(dir / ".folder.tmp-999999999"));
    std::ofstream(out.temp_path() / "new.txt") << "new";
    // destroyed without commit: the restored old folder stays
  }
  CHECK(read_text(target / "old.txt") == "old");
  CHECK(count_entries(dir.path()) == 1);
}

TEST_CASE("atomic output: a missing or unwritable folder is a clear error", "[core]") {
  vkbtf::test::ScratchDir dir("atomic-bad");
  try {
    AtomicOutput out(dir / "no-such-folder" / "x.exr");
    FAIL("expected an error");
  } catch (const vkbtf::Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("x.exr") && Catch::Contains("does not exist"));
  }
  CHECK_THROWS_AS(AtomicOutput(dir.path()), vkbtf::Error);  // a folder where a file should go
}
