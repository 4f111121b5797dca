// libpairlab_fault_vfs_preload.so: preloaded into a `pairlab` a test runs (fault_vfs.h,
// environment()), it installs the fault VFS as SQLite's default before main and arms the plan
// in PAIRLAB_FAULT_VFS. A bad plan ends the process before it touches any study.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "tests/fault_vfs/fault_vfs.h"

namespace {

__attribute__((constructor)) void arm_from_environment() {
  const char* plan = std::getenv("PAIRLAB_FAULT_VFS");
  if (!plan || !*plan) return;
  try {
    const auto parsed = pairlab::fault_vfs::parse_plan(plan);
    pairlab::fault_vfs::install();
    pairlab::fault_vfs::arm(parsed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "PAIRLAB_FAULT_VFS: %s\n", e.what());
    ::_exit(2);
  }
}

}  // namespace
