#include "dataset/study_vfs.h"

#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "dataset/fault_vfs.h"
#include "dataset/study.h"

namespace pairlab {

std::string study_connection_vfs() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* plan = std::getenv("PAIRLAB_FAULT_VFS");
    if (!plan || !*plan) return;
    try {
      const fault_vfs::Plan parsed = fault_vfs::parse_plan(plan);
      fault_vfs::install();
      fault_vfs::arm(parsed);
    } catch (const std::exception& e) {
      throw StudyError(std::string("PAIRLAB_FAULT_VFS: ") + e.what());
    }
  });
  return fault_vfs::installed() ? fault_vfs::kName : "";
}

}  // namespace pairlab
