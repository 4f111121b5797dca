#include "dataset/study_file.h"

#include <SQLiteCpp/Backup.h>
#include <SQLiteCpp/SQLiteCpp.h>
#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <stdio.h>  // renameat2
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>
#include <set>

#include "dataset/study.h"

namespace pairlab::study_file {
namespace {

std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

std::string hex(std::int32_t value) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%08X", static_cast<unsigned>(value));
  return buffer;
}

void check_contiguous(const std::vector<schema::Migration>& migrations) {
  for (std::size_t i = 0; i < migrations.size(); ++i) {
    if (migrations[i].version != static_cast<int>(i) + 1) {
      throw StudyError("schema migration " + migrations[i].name + " has version " +
                       std::to_string(migrations[i].version) + ", expected " +
                       std::to_string(i + 1));
    }
  }
}

int apply(SQLite::Database& db, const std::filesystem::path& path,
          const std::vector<schema::Migration>& migrations) {
  check_contiguous(migrations);
  db.exec("BEGIN IMMEDIATE");
  try {
    // Read again under the write lock: another process may have upgraded meanwhile.
    int version = db.execAndGet("PRAGMA user_version").getInt();
    for (const auto& migration : migrations) {
      if (migration.version <= version) continue;
      try {
        db.exec(migration.sql);
      } catch (const SQLite::Exception& e) {
        throw StudyError("upgrading " + quoted(path) + " with migration " + migration.name +
                         " failed: " + e.what());
      }
      db.exec("PRAGMA user_version = " + std::to_string(migration.version));
      version = migration.version;
    }
    db.exec("COMMIT");
    return version;
  } catch (...) {
    db.exec("ROLLBACK");
    throw;
  }
}

}  // namespace

std::string dangling_link_problem(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) ||
      !std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec))) {
    return {};
  }
  return quoted(path) + " is a symbolic link to " +
         quoted(std::filesystem::read_symlink(path, ec)) +
         ", which does not exist; point the link at the study, or remove the link and create "
         "the study with: pairlab init " +
         path.string();
}

int check(const std::filesystem::path& path, int latest_version) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (const std::string link = dangling_link_problem(path); !link.empty()) throw StudyError(link);
  if (!std::filesystem::exists(status)) throw StudyError("no study file at " + quoted(path));
  if (std::filesystem::is_directory(status)) {
    throw StudyError(quoted(path) + " is a folder, not a study file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    // A FIFO or a device would block or never end; a study is always a plain file.
    throw StudyError(quoted(path) + " is not a regular file, not a PairLab study");
  }
  if (std::filesystem::file_size(path, ec) == 0 && !ec) {
    throw StudyError(quoted(path) + " is empty, not a PairLab study");
  }
  std::int32_t application_id = 0;
  int version = 0;
  try {
    // Through SQLite, never std::ifstream: see the rule in study_file.h.
    auto db = connect(path, false);
    application_id = db.execAndGet("PRAGMA application_id").getInt();
    version = db.execAndGet("PRAGMA user_version").getInt();
  } catch (const SQLite::Exception& e) {
    if (e.getErrorCode() == SQLITE_NOTADB) {
      throw StudyError(quoted(path) + " is not a PairLab study (not an SQLite database)");
    }
    throw StudyError(quoted(path) + " cannot be read as a study: " + e.what());
  }
  if (application_id != kApplicationId) {
    throw StudyError(quoted(path) +
                     " is an SQLite database but not a PairLab study (application_id " +
                     hex(application_id) + ", a study has " + hex(kApplicationId) + ")");
  }
  if (version > latest_version) {
    throw StudyError(quoted(path) + " was written by a newer PairLab (study schema version " +
                     std::to_string(version) + "; this build reads up to version " +
                     std::to_string(latest_version) + ")");
  }
  return version;
}

unsigned permissions_of(const std::filesystem::path& path) {
  struct stat file {};
  return ::stat(path.c_str(), &file) == 0 ? (file.st_mode & 0777) : 0644;
}

namespace {

// The empty file SQLite then treats as a new database. O_EXCL: never take over a file that
// appeared meanwhile. SQLite gives the -wal and -shm the file's mode.
void create_empty(const std::filesystem::path& path, std::optional<unsigned> exact_mode) {
  const auto mode = static_cast<mode_t>(exact_mode.value_or(0644));
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, mode);
  if (fd < 0) {
    if (errno == EEXIST) {
      if (const std::string link = dangling_link_problem(path); !link.empty()) {
        throw StudyError(link);
      }
      throw StudyError(quoted(path) + " already exists; not overwriting it");
    }
    throw StudyError("cannot create " + quoted(path) + ": " + std::strerror(errno));
  }
  // What the umask took away: a private study's copy stays private, a shared one shared.
  const int chmod_error = exact_mode && ::fchmod(fd, mode) != 0 ? errno : 0;
  ::close(fd);  // no connection to the new file exists yet, so no lock can be dropped
  if (chmod_error != 0) {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
    throw StudyError("cannot give " + quoted(path) +
                     " its permissions: " + std::strerror(chmod_error));
  }
}

}  // namespace

int create(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations,
           std::optional<unsigned> exact_mode) {
  create_empty(path, exact_mode);
  try {
    auto db = connect(path, true);
    db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
    db.exec("PRAGMA journal_mode = WAL");
    return apply(db, path, migrations);
  } catch (const SQLite::Exception& e) {
    remove_unfinished(path);
    throw StudyError("cannot create " + quoted(path) + ": " + e.what());
  } catch (...) {
    remove_unfinished(path);
    throw;
  }
}

int upgrade(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations) {
  try {
    require_writable(path);
    auto db = connect(path, true);
    return apply(db, path, migrations);
  } catch (const SQLite::Exception& e) {
    throw StudyError("cannot upgrade " + quoted(path) + ": " + e.what());
  }
}

void require_writable(const std::filesystem::path& path) {
  if (::access(path.c_str(), W_OK) != 0) {
    throw StudyError(quoted(path) + " is read-only (" + std::strerror(errno) +
                     "); commands that only read it (info, report, export, check) still work");
  }
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (::access(folder.c_str(), W_OK) != 0) {
    throw StudyError(quoted(path) + " is in a read-only folder " + quoted(folder) +
                     " (SQLite keeps its -wal and -shm beside the study); commands that only "
                     "read it still work");
  }
}

namespace {

// An immutable connection takes no locks and creates no -shm: only for a file that nobody can
// be writing, or SQLite could read a page torn by a writer's checkpoint.
SQLite::Database immutable_connection(const std::filesystem::path& path) {
  std::string uri = "file:";  // percent-encode what a URI would misread
  for (const char c : std::filesystem::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", static_cast<unsigned char>(c));
      uri += buffer;
    } else {
      uri += c;
    }
  }
  uri += "?immutable=1";
  return SQLite::Database(uri, SQLite::OPEN_READONLY | SQLite::OPEN_URI, kBusyTimeoutMs);
}

}  // namespace

SQLite::Database connect(const std::filesystem::path& path, bool writable) {
  if (writable) {
    return SQLite::Database(path.string(), SQLite::OPEN_READWRITE, kBusyTimeoutMs);
  }
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  const auto wal_size = std::filesystem::file_size(path.string() + "-wal", ec);
  const bool wal_has_frames = !ec && wal_size > 0;
  struct statvfs volume {};
  struct stat file {};
  const bool read_only_medium =
      ::statvfs(folder.c_str(), &volume) == 0 && (volume.f_flag & ST_RDONLY);
  const bool write_protected = ::stat(path.c_str(), &file) == 0 && (file.st_mode & 0222) == 0;
  // Nobody can be writing it: a read-only medium, or a file without write permission for anyone
  // (reading it normally would leave a -shm with its permissions behind, blocking writers once
  // it is made writable again).
  if (!wal_has_frames && (read_only_medium || write_protected)) return immutable_connection(path);
  // The normal, live read: shares the -shm with writers in other processes.
  SQLite::Database db(path.string(), SQLite::OPEN_READONLY, kBusyTimeoutMs);
  try {
    db.exec("SELECT 1 FROM sqlite_master LIMIT 1");  // opens the -wal and -shm now
    return db;
  } catch (const SQLite::Exception&) {
    // A folder this process cannot write and no writer's -shm to share (SQLite cannot create
    // one): no writer is at work, so the file is read as it is.
    if (wal_has_frames || ::access(folder.c_str(), W_OK) == 0) throw;
  }
  return immutable_connection(path);
}

void remove_unfinished(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::filesystem::remove(path.string() + "-wal", ec);
  std::filesystem::remove(path.string() + "-shm", ec);
}

namespace {

// "<name>.partial-<pid>-..." beside `path`, with its -wal and -shm, left by a process that is
// gone (killed while it built the study): nobody else knows of it, so nobody has it open.
void remove_stale_partials(const std::filesystem::path& path) {
  const auto folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::string prefix = path.filename().string() + ".partial-";
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) {
      continue;
    }
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    std::filesystem::remove(it->path(), ignored);
  }
}

}  // namespace

std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  remove_stale_partials(path);
  static std::atomic<unsigned> counter{0};
  std::random_device random;
  return path.string() + ".partial-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++) + "-" + std::to_string(random());
}

void publish(const std::filesystem::path& built, const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::file_size(built.string() + "-wal", ec) > 0 && !ec) {
    throw StudyError("cannot move the new study " + quoted(built) + " to " + quoted(path) +
                     ": its WAL still holds pages (is it still open?)");
  }
  std::filesystem::remove(built.string() + "-wal", ec);
  std::filesystem::remove(built.string() + "-shm", ec);
  if (::renameat2(AT_FDCWD, built.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) != 0) {
    const int error = errno;
    if (error == EEXIST) {
      throw StudyError(quoted(path) +
                       " appeared while the new study was being made; it was "
                       "left as it is, and the new study was not kept");
    }
    throw StudyError("cannot move the new study " + quoted(built) + " to " + quoted(path) + ": " +
                     std::strerror(error));
  }
}

void backup(const std::filesystem::path& path, const std::filesystem::path& dest) {
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(dest, ec))) {
    throw StudyError(quoted(dest) + " already exists; not overwriting it");
  }
  const auto built = temporary_beside(dest);
  // The copy is as private as the study (a 600 study stays 600).
  create_empty(built, permissions_of(path));
  try {
    {
      SQLite::Database source = connect(path, false);
      SQLite::Database copy(built.string(), SQLite::OPEN_READWRITE, kBusyTimeoutMs);
      SQLite::Backup step(copy, source);
      // All pages in one step: one read snapshot of the source, so the copy is consistent.
      while (step.executeStep(-1) != SQLITE_DONE) {
        ::usleep(50 * 1000);  // BUSY or LOCKED: a writer is checkpointing; try again
      }
      std::vector<std::string> problems;
      SQLite::Statement check(copy, "PRAGMA quick_check");
      while (check.executeStep()) {
        if (check.getColumn(0).getString() != "ok")
          problems.push_back(check.getColumn(0).getString());
      }
      if (!problems.empty()) {
        throw StudyError("the copy of " + quoted(path) + " is damaged: " + problems.front());
      }
    }
    publish(built, dest);
  } catch (const SQLite::Exception& e) {
    remove_unfinished(built);
    throw StudyError("cannot back up " + quoted(path) + " to " + quoted(dest) + ": " + e.what());
  } catch (...) {
    remove_unfinished(built);
    throw;
  }
}

std::vector<std::string> quick_check_once(SQLite::Database& db, const std::filesystem::path& path) {
  static std::mutex mutex;
  static std::set<std::string> passed;
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(path, ec).string();
  {
    std::lock_guard lock(mutex);
    if (passed.count(key)) return {};
  }
  std::vector<std::string> problems;
  try {
    SQLite::Statement check(db, "PRAGMA quick_check");
    while (check.executeStep()) {
      const std::string line = check.getColumn(0).getString();
      if (line != "ok") problems.push_back(line);
    }
  } catch (const SQLite::Exception& e) {
    problems.push_back(e.what());  // damage bad enough that the check itself stops
  }
  if (problems.empty()) {
    std::lock_guard lock(mutex);
    passed.insert(key);
  }
  return problems;
}

}  // namespace pairlab::study_file
