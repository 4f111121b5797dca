// The machine a benchmark ran on, printed beside its figures (these machines are shared and
// differ: a number means little without the CPU it came from).
#pragma once

#include <fstream>
#include <string>

namespace pairlab::bench {

inline std::string cpu_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

}  // namespace pairlab::bench
