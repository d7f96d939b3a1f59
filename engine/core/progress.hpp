// Progress of long work: a bar with rate and time left when stderr is a terminal, plain lines
// (every 10 % or 5 s) otherwise. Thread-safe: workers call advance() from any thread.
#pragma once
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace vkbtf {

class Progress {
 public:
  // `unit` names what is counted ("images", "views"). A quiet Progress prints nothing.
  Progress(std::string label, std::size_t total, std::string unit = "items", bool quiet = false);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::size_t n = 1);
  void finish();  // prints the final line (also done by the destructor)

  [[nodiscard]] std::size_t done() const { return done_.load(); }

  // Globally silence every Progress (tests, --quiet).
  static void set_quiet(bool quiet);

  // A function told (label, done, total) after every advance() and at finish(), from the thread
  // that advanced (an embedding host's progress report, e.g. the Python module's callback);
  // empty: none. Called whether or not the Progress prints.
  using Observer = std::function<void(const std::string& label, std::size_t done, std::size_t total)>;
  static void set_observer(Observer observer);

 private:
  void draw(bool final_line);
  void notify();
  std::string label_, unit_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  bool quiet_, tty_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int last_decile_ = -1;
  std::mutex mutex_;
};

}  // namespace vkbtf
