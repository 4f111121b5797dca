// How `pairlab` ends when a command fails: each kind of failure (dataset/errors.h) its own
// exit code and wording, so a script can tell bad input from a full disk, a lost server, a
// failed sensor or a bug in PairLab (docs/cli.md, "Exit codes").
#pragma once

#include <exception>
#include <string>

namespace pairlab::cli {

inline constexpr int kExitRefused = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitDisk = 3;
inline constexpr int kExitServer = 4;
inline constexpr int kExitDevice = 5;
inline constexpr int kExitInternal = 70;  // sysexits' EX_SOFTWARE

struct Failure {
  int exit_code = kExitInternal;
  std::string message;  // the line after "pairlab: ", not yet made one line
};

// What to say about `failure`, an exception a command let out.
Failure failure_of(std::exception_ptr failure);

// "internal error in pairlab 0.1.0 (COMMIT): WHAT; this is a bug, ...: please report it ..."
std::string internal_error_message(const std::string& what);

// From now on a crash (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, std::terminate) first writes
// the internal-error line naming the version, then ends the process as the signal would.
void report_crashes();

}  // namespace pairlab::cli
