#include "dataset/study_integrity.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include "dataset/study.h"

namespace pairlab {

std::vector<std::string> study_integrity_problems(const std::filesystem::path& path) {
  std::vector<std::string> problems;
  try {
    SQLite::Database db(path.string(), SQLite::OPEN_READONLY, 10000);
    SQLite::Statement check(db, "PRAGMA integrity_check");
    while (check.executeStep()) {
      const std::string line = check.getColumn(0).getString();
      if (line != "ok") problems.push_back(line);
    }
  } catch (const SQLite::Exception& e) {
    throw StudyError("integrity check of " + path.string() + ": " + e.what());
  }
  return problems;
}

}  // namespace pairlab
