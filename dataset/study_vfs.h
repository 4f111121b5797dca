// Which SQLite VFS the study connections (Study::Impl) open with: "" (SQLite's default) unless
// the fault VFS (fault_vfs.h) is installed - by a test, or on first use when the environment
// says PAIRLAB_FAULT_VFS=<plan> (full-after:N, ioerr-after:N, full-while:PATH, ...), which arms
// that plan for the whole process. A bad plan is refused with a StudyError naming it.
#pragma once

#include <string>

namespace pairlab {

std::string study_connection_vfs();

}  // namespace pairlab
