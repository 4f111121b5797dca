// The -wal and -shm beside a study file, as a connection found them when it opened, so each of
// its commits can first make sure they are still the files in use. A cleanup script or a sync
// client that deletes or replaces the -shm while a study is open makes the next process build a
// second, separate index of the same -wal: both then write as if alone and acknowledged changes
// vanish (issue 27). The files are never opened here (the rule of study_file.h): what the
// connection holds is read from /proc/self/fd, the names on the disk with stat(2).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace pairlab::study_file {

class SideFiles {
 public:
  SideFiles() = default;
  // Call once the connection has read the study (SQLite opens both files on the first read).
  explicit SideFiles(const std::filesystem::path& study);

  // Empty while every -wal and -shm this process holds for the study is still the file at its
  // name; else one line saying which was deleted or replaced, naming it.
  std::string changed() const;

 private:
  struct Held {
    std::string name;  // "<study>-wal" or "<study>-shm", resolved as SQLite resolves it
    dev_t device = 0;
    ino_t inode = 0;
    bool deleted = false;  // the process holds a file that no longer has a name
  };
  std::vector<Held> held_;
};

// Once per process: a bus error on a mapped study -shm (another program truncated it) prints
// one line naming the study and ends the process with exit code 1, instead of dying with
// SIGBUS and no word. Any other bus error is left to the default action.
void report_bus_errors_on_shm();

}  // namespace pairlab::study_file
