#include "dataset/study_file.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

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

int check(const std::filesystem::path& path, int latest_version) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw StudyError("no study file at " + quoted(path));
  if (std::filesystem::is_directory(path, ec)) {
    throw StudyError(quoted(path) + " is a folder, not a study file");
  }
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw StudyError("cannot read " + quoted(path));
    std::array<char, 16> header{};
    in.read(header.data(), header.size());
    if (in.gcount() == 0) throw StudyError(quoted(path) + " is empty, not a PairLab study");
    if (in.gcount() < 16 || std::memcmp(header.data(), "SQLite format 3", 16) != 0) {
      throw StudyError(quoted(path) + " is not a PairLab study (not an SQLite database)");
    }
  }
  std::int32_t application_id = 0;
  int version = 0;
  try {
    // A busy timeout here too: a reader of a WAL file can meet a writer's checkpoint or recovery.
    SQLite::Database db(path.string(), SQLite::OPEN_READONLY, 10000);
    application_id = db.execAndGet("PRAGMA application_id").getInt();
    version = db.execAndGet("PRAGMA user_version").getInt();
  } catch (const SQLite::Exception& e) {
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

int create(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations) {
  // O_EXCL: never take over a file that appeared meanwhile. SQLite treats the empty file as a
  // new database.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) throw StudyError(quoted(path) + " already exists; not overwriting it");
    throw StudyError("cannot create " + quoted(path) + ": " + std::strerror(errno));
  }
  ::close(fd);
  try {
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
    db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
    db.exec("PRAGMA journal_mode = WAL");
    return apply(db, path, migrations);
  } catch (const SQLite::Exception& e) {
    std::filesystem::remove(path);
    throw StudyError("cannot create " + quoted(path) + ": " + e.what());
  } catch (...) {
    std::filesystem::remove(path);
    throw;
  }
}

int upgrade(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations) {
  try {
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE, 10000);
    return apply(db, path, migrations);
  } catch (const SQLite::Exception& e) {
    throw StudyError("cannot upgrade " + quoted(path) + ": " + e.what());
  }
}

}  // namespace pairlab::study_file
