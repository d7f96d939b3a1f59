// One row of the `vkbtf bench` table (and of its JSON "rows"), and the clock and load figures the
// bench files read.
#pragma once
#include <chrono>
#include <cstddef>
#include <fstream>
#include <string>

namespace vkbtf::cli {

struct Row {
  std::string stage, config;
  double seconds = 0;
  double rate = 0;
  std::string unit;
  std::size_t peak_bytes = 0;  // peak resident memory of the process (reset before the row where possible)
};

inline double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The 1, 5 and 15 minute load averages of the machine (what else ran beside the figures).
inline std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

}  // namespace vkbtf::cli
