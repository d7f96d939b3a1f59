// Progress bar / plain progress lines on stderr.
#include "core/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace vkbtf {

namespace {
std::atomic<bool> g_quiet{false};
std::mutex g_observer_mutex;
Progress::Observer g_observer;

std::string format_duration(double s) {
  if (s < 0 || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}
}  // namespace

void Progress::set_quiet(bool quiet) { g_quiet.store(quiet); }

void Progress::set_observer(Observer observer) {
  std::lock_guard lock(g_observer_mutex);
  g_observer = std::move(observer);
}

void Progress::notify() {
  Observer observer;
  {
    std::lock_guard lock(g_observer_mutex);
    observer = g_observer;
  }
  if (observer) observer(label_, std::min(done_.load(), total_), total_);
}

Progress::Progress(std::string label, std::size_t total, std::string unit, bool quiet)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      quiet_(quiet || g_quiet.load()),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::advance(std::size_t n) {
  done_.fetch_add(n);
  notify();
  if (quiet_) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;  // another thread is drawing
  draw(false);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  notify();
  if (!quiet_) draw(true);
}

void Progress::draw(bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  const std::size_t done = std::min(done_.load(), total_);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : -1.0;
  const int percent = total_ ? static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total_)) : 100;
  if (tty_) {
    if (!final_line && std::chrono::duration<double>(now - last_draw_).count() < 0.1) return;
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %3d%% %zu/%zu %s  %.1f %s/s  %s %s\033[K", label_.c_str(), bar.c_str(), percent,
                 done, total_, unit_.c_str(), rate, unit_.c_str(), final_line ? "took" : "left",
                 format_duration(final_line ? elapsed : left).c_str());
    if (final_line) std::fputc('\n', stderr);
  } else {
    const int decile = percent / 10;
    const bool time_due = std::chrono::duration<double>(now - last_draw_).count() >= 5.0;
    if (!final_line && decile == last_decile_ && !time_due) return;
    last_decile_ = decile;
    if (final_line)
      std::fprintf(stderr, "%s: %zu/%zu %s done in %s (%.1f %s/s)\n", label_.c_str(), done, total_, unit_.c_str(),
                   format_duration(elapsed).c_str(), rate, unit_.c_str());
    else
      std::fprintf(stderr, "%s: %d%% (%zu/%zu %s, %.1f %s/s, %s left)\n", label_.c_str(), percent, done, total_,
                   unit_.c_str(), rate, unit_.c_str(), format_duration(left).c_str());
  }
  std::fflush(stderr);
  last_draw_ = now;
}

}  // namespace vkbtf
