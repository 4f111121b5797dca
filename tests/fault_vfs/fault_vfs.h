// Faults below SQLite: a VFS of ours, a shim over SQLite's default "unix" VFS, that makes
// writes fail the way a full disk or a failing drive does, so a recording can meet one in a
// test. Test-only: no release binary contains it. A test in the same process calls install()
// and arm(); a test that runs the real `pairlab` preloads libpairlab_fault_vfs_preload.so
// (preload.cpp, environment() below), which arms PAIRLAB_FAULT_VFS=<plan> for that process.
// Installed, it is SQLite's default VFS, so PairLab opens studies through it without knowing.
// Without an armed fault every call passes straight through.
// Design: docs/decisions/2026-12-16-fault-vfs.md and 2026-12-24-errors-by-kind.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pairlab::fault_vfs {

inline constexpr const char* kName = "pairlab-fault";

enum class Fault {
  Full,     // a write that would grow a file fails with SQLITE_FULL; overwriting in place works
  IoError,  // every write fails with SQLITE_IOERR_WRITE
};

struct Plan {
  Fault fault = Fault::Full;
  long long after_writes = 0;          // writes that still succeed before the fault starts
  std::filesystem::path while_exists;  // if set: the fault holds exactly while this file exists
};

// "full-after:N", "ioerr-after:N", "full-while:PATH" or "ioerr-while:PATH"; throws
// std::invalid_argument saying what is wrong with `text`.
Plan parse_plan(const std::string& text);

// Registers the VFS under kName as SQLite's default (once; later calls do nothing). No fault
// is armed.
void install();
bool installed();

// Arms `plan` from now on (counting writes from zero), or disarms: space returns.
void arm(const Plan& plan);
void disarm();

// Writes passed through and writes refused since install().
long long writes_passed();
long long writes_refused();

// The environment for a `pairlab` child that meets `plan` ("full-while:PATH", ...): the
// preload library and the plan (and, under gcc's AddressSanitizer, leave to load it first).
std::vector<std::string> environment(const std::string& plan);

}  // namespace pairlab::fault_vfs
