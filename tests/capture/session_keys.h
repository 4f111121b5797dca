// An operator at `pairlab session`'s terminal: keys written to its stdin, each next step taken
// when the session's output says it may, never after a fixed sleep (a slow or sanitized build
// needs longer for pre-flight to turn green).
#pragma once

#include <chrono>
#include <string>
#include <thread>

#include "tests/support/pairlab_process.h"

namespace pairlab::capture::testing {

// Reads lines into `output` until one contains `wanted`; false at the end of the output.
inline bool read_until(test_support::PairlabProcess& child, const std::string& wanted,
                       std::string& output, std::string* found = nullptr) {
  std::string line;
  while (child.read_line(line)) {
    output += line + "\n";
    if (line.find(wanted) != std::string::npos) {
      if (found) *found = line;
      return true;
    }
  }
  return false;
}

// Presses Start until pre-flight lets the take begin (the performers need a moment to walk in),
// then reads on until the recording is under way.
inline bool start_take(test_support::PairlabProcess& child, std::string& output) {
  std::string line;
  for (int attempt = 0; attempt < 600; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    child.write_line("s");
    while (child.read_line(line)) {
      output += line + "\n";
      if (line.find("[countdown]") != std::string::npos ||
          line.find("[recording]") != std::string::npos) {
        return line.find("[recording]") != std::string::npos ||
               read_until(child, "[recording]", output);
      }
      if (line.find("not ready") != std::string::npos) break;
    }
  }
  return false;
}

}  // namespace pairlab::capture::testing
