// Atomic export folders (export_folder.h).
#include "dataset/export_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "dataset/study.h"
#include "dataset/study_failure.h"

namespace pairlab {
namespace fs = std::filesystem;
namespace {

// An existing destination is replaced only when it is empty or an earlier export of the
// format. Anything else - a link, a stray file - is refused, so an export can never delete a
// user's folder or write through a planted link.
void check_destination(const fs::path& folder, const ExportFolderRules& rules) {
  std::error_code ec;
  const auto status = fs::symlink_status(folder, ec);
  if (ec || status.type() == fs::file_type::not_found) return;
  if (status.type() == fs::file_type::symlink) {
    throw StudyError(folder.string() +
                     " is a symbolic link; export writes only into a real folder (remove the "
                     "link or choose another folder)");
  }
  if (status.type() != fs::file_type::directory) {
    throw StudyError(folder.string() + " exists and is not a folder");
  }
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    const auto type = entry.symlink_status().type();
    if (type == fs::file_type::symlink) {
      throw StudyError(entry.path().string() +
                       " is a symbolic link; export never writes through links (remove it or "
                       "export into a new folder)");
    }
    if (!rules.earlier_export_file) {
      throw StudyError("export folder " + folder.string() +
                       " already exists and is not empty; name a new folder");
    }
    if (type != fs::file_type::regular || !rules.earlier_export_file(name)) {
      throw StudyError(folder.string() + " holds '" + name +
                       "', which is not a file of a PairLab export; export into a new or empty "
                       "folder");
    }
  }
}

// Folders a killed export left beside the destination, removed once their process is gone.
void remove_stale_incomplete(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)) continue;
    fs::remove_all(entry.path(), ec);
  }
}

// A new, empty folder of ours beside the destination (same file system, so rename is atomic).
fs::path make_incomplete_folder(const fs::path& parent, const std::string& prefix) {
  static std::atomic<int> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path path =
        parent / (prefix + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)));
    if (::mkdir(path.c_str(), 0777) == 0) return path;
    if (errno != EEXIST) {
      throw_study_error(kind_of_errno(errno), "cannot create a folder in " + parent.string() +
                                                  ": " + std::strerror(errno));
    }
  }
  throw StudyError("cannot create a folder in " + parent.string() + ": too many exports at once");
}

// Puts the complete `ready` folder at `folder`: a plain no-replace rename when there is
// nothing there, else an atomic exchange with what is there (empty, or an earlier export),
// which is then deleted.
void publish(const fs::path& ready, const fs::path& folder, const ExportFolderRules& rules) {
  const int dir = AT_FDCWD;
  if (::renameat2(dir, ready.c_str(), dir, folder.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno == EINVAL && !fs::exists(fs::symlink_status(folder)) &&
      ::rename(ready.c_str(), folder.c_str()) == 0) {
    return;  // a file system without renameat2 flags
  }
  if (errno == EEXIST || errno == ENOTEMPTY) {
    check_destination(folder, rules);  // whatever appeared meanwhile must still be ours
    if (::renameat2(dir, ready.c_str(), dir, folder.c_str(), RENAME_EXCHANGE) == 0) {
      std::error_code ec;
      fs::remove_all(ready, ec);  // now what was there before
      return;
    }
  }
  throw_study_error(kind_of_errno(errno),
                    "cannot move the export into " + folder.string() + ": " + std::strerror(errno));
}

// "out/" and "out" name the same destination; its parent is where the work folder goes.
fs::path destination_of(const fs::path& given) {
  std::string text = given.string();
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  if (text.empty() || text == "/" || text == "." || text == "..") {
    throw StudyError("export needs a folder of its own, not '" + given.string() + "'");
  }
  return fs::path(text);
}

// Every file of the export on disk before the rename makes it visible: a crash right after
// must not leave a complete-looking folder with empty files.
void sync_files(const fs::path& folder) {
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const int fd = ::open(entry.path().c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) continue;
    const int status = ::fsync(fd);
    ::close(fd);
    if (status != 0) {
      throw_study_error(kind_of_errno(errno),
                        "could not write " + entry.path().string() + ": " + std::strerror(errno));
    }
  }
}

}  // namespace

void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void write_export_folder(const fs::path& given, const ExportFolderRules& rules,
                         const std::function<void(const fs::path&)>& write) {
  const fs::path folder = destination_of(given);
  check_destination(folder, rules);
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw StudyError("cannot create folder " + parent.string() + ": " + ec.message());
  const std::string prefix = "." + folder.filename().string() + rules.incomplete_marker;
  remove_stale_incomplete(parent, prefix);
  const fs::path work = make_incomplete_folder(parent, prefix);
  try {
    write(work);
    sync_files(work);
    sync_folder(work);
    publish(work, folder, rules);
    sync_folder(parent);
  } catch (const StudyError& e) {
    fs::remove_all(work, ec);
    throw_study_error(kind_of(e), "export to " + folder.string() +
                                      " failed and changed nothing there: " + e.what());
  } catch (...) {
    fs::remove_all(work, ec);
    throw;
  }
}

}  // namespace pairlab
