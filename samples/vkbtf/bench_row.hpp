// One row of the `vkbtf bench` table (and of its JSON "rows").
#pragma once
#include <cstddef>
#include <string>

namespace vkbtf::cli {

struct Row {
  std::string stage, config;
  double seconds = 0;
  double rate = 0;
  std::string unit;
  std::size_t peak_bytes = 0;  // peak resident memory of the process (reset before the row where possible)
};

}  // namespace vkbtf::cli
