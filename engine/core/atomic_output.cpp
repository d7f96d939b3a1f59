// Atomic outputs: temporary names, rename into place, cleanup on failure, signals and stale runs
// (any dead process's temporaries in the target's folder).
#include "core/atomic_output.hpp"

#include <array>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>
#include <unistd.h>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

void fatal(const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "vkbtf: fatal: %s:%d: %s\n", file, line, message.c_str());
  std::fflush(stderr);
  std::abort();
}

namespace {

// Fixed table the signal handler can read without allocating.
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
struct Slot {
  std::atomic<bool> used{false};
  std::atomic<bool> is_file{true};
  char path[kPathMax];
};
std::array<Slot, kSlots> g_slots;

int claim_slot(const fs::path& p, bool is_file) {
  const std::string s = p.string();
  if (s.size() + 1 > kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_slots[i].used.compare_exchange_strong(expected, true)) {
      std::memcpy(g_slots[i].path, s.c_str(), s.size() + 1);
      g_slots[i].is_file.store(is_file);
      return i;
    }
  }
  return -1;
}

void release_slot(int i) {
  if (i >= 0) g_slots[i].used.store(false);
}

extern "C" void cleanup_on_signal(int sig) {
  for (auto& slot : g_slots) {
    // Folders cannot be removed recursively here; the next run removes them as stale.
    if (slot.used.load() && slot.is_file.load()) ::unlink(slot.path);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

bool process_alive(long pid) {
  if (pid <= 0) return false;
  if (pid == static_cast<long>(::getpid())) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// Cleans up after dead processes in `dir`: removes every `.NAME.tmp-PID` (unfinished work, for any
// NAME) and `.NAME.old-PID` (an old folder moved aside by a commit) whose process is gone. A run
// killed between moving the old folder aside and renaming the new one in leaves no NAME: then the
// old folder is put back instead of removed.
void remove_stale(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> stale_tmp, stale_old;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string n = entry.path().filename().string();
    if (n.size() < 2 || n[0] != '.') continue;
    for (const char* tag : {".tmp-", ".old-"}) {
      const std::size_t at = n.rfind(tag);
      if (at == std::string::npos || at < 2) continue;  // ".NAME" before the tag, NAME not empty
      const std::string pid_text = n.substr(at + 5);
      if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos)
        continue;
      if (process_alive(std::stol(pid_text))) continue;
      (tag[1] == 't' ? stale_tmp : stale_old).push_back(entry.path());
    }
  }
  for (const auto& p : stale_tmp) fs::remove_all(p, ec);
  for (const auto& p : stale_old) {
    const std::string n = p.filename().string();
    const fs::path target = dir / n.substr(1, n.rfind(".old-") - 1);
    if (!fs::exists(target, ec)) fs::rename(p, target, ec);
    else fs::remove_all(p, ec);
  }
}

}  // namespace

AtomicOutput::AtomicOutput(fs::path target, Kind kind) : target_(std::move(target)), kind_(kind) {
  VKBTF_CHECK(!target_.empty(), "output path is empty");
  if (target_.filename().empty()) target_ = target_.parent_path();  // "dir/" -> "dir"
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw file_error(target_,
                     "cannot write: " + dir.string() + (fs::exists(dir, ec) ? " is not a folder" : " does not exist"));
  if (::access(dir.c_str(), W_OK) != 0)
    throw file_error(target_, "cannot write: folder " + dir.string() + " is not writable");
  if (kind_ == Kind::File && fs::is_directory(target_, ec)) throw file_error(target_, "cannot write: it is a folder");
  if (kind_ == Kind::Directory && fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw file_error(target_, "cannot write a folder: a file of that name exists");
  const std::string name = target_.filename().string();
  remove_stale(dir);
  temp_ = dir / ("." + name + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(temp_, ec);
  slot_ = claim_slot(temp_, kind_ == Kind::File);
  if (kind_ == Kind::Directory) {
    fs::create_directory(temp_, ec);
    if (ec) throw file_error(target_, "cannot create temporary folder: " + ec.message());
  }
}

AtomicOutput::~AtomicOutput() {
  if (!done_) abandon();
  release_slot(slot_);
}

void AtomicOutput::abandon() {
  std::error_code ec;
  fs::remove_all(temp_, ec);
  done_ = true;
}

void AtomicOutput::commit() {
  VKBTF_CHECK(!done_, target_.string() << ": output committed twice");
  std::error_code ec;
  if (kind_ == Kind::File) {
    VKBTF_CHECK(fs::is_regular_file(temp_, ec), target_.string() << ": nothing was written");
    int fd = ::open(temp_.c_str(), O_RDONLY);
    if (fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
    fs::rename(temp_, target_, ec);
    if (ec) {
      abandon();
      throw file_error(target_, "cannot rename the finished output into place: " + ec.message());
    }
  } else {
    fs::path old;
    if (fs::exists(target_, ec)) {
      old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + std::to_string(::getpid()));
      fs::remove_all(old, ec);
      fs::rename(target_, old, ec);
      if (ec) {
        abandon();
        throw file_error(target_, "cannot move the old folder aside: " + ec.message());
      }
    }
    fs::rename(temp_, target_, ec);
    if (ec) {
      if (!old.empty()) fs::rename(old, target_, ec);
      abandon();
      throw file_error(target_, "cannot rename the finished folder into place");
    }
    if (!old.empty()) fs::remove_all(old, ec);
  }
  done_ = true;
}

void install_output_cleanup_handlers() {
  struct sigaction sa {};
  sa.sa_handler = cleanup_on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

void write_file_atomically(const fs::path& target, const void* data, std::size_t size) {
  AtomicOutput out(target);
  std::FILE* f = std::fopen(out.temp_path().c_str(), "wb");
  if (!f) throw file_error(target, std::string("cannot open for writing: ") + std::strerror(errno));
  const bool ok = std::fwrite(data, 1, size, f) == size;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw file_error(target, "write failed (disk full?)");
  out.commit();
}

}  // namespace vkbtf
