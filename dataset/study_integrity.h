// Is a study intact? SQLite's own check of the file (PRAGMA integrity_check, foreign keys)
// plus PairLab's invariants, each problem located (table, take, annotator, split). For
// `pairlab check`, the crash tests and the multi-process torture test. In dataset/ because
// only dataset speaks SQL; a free function over the path with its own read-only connection,
// so it can look at a file another process is writing.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pairlab {

struct StudyCheck {
  std::vector<std::string> sqlite;      // integrity_check and foreign_key_check lines
  std::vector<std::string> invariants;  // PairLab's own rules, one located line each
  int takes = 0;
  long long frames = 0;
  int annotations = 0;
  bool ok() const { return sqlite.empty() && invariants.empty(); }
};

// The setting in which `pairlab check` leaves the damage it found in a study file whose pages
// SQLite finds sound (a frame that does not decode, a broken invariant), one line each: every
// writer reads it on opening (one row, where a check of every frame would read the whole file)
// and refuses the study in these same words. The next check that finds the study intact
// removes it.
inline constexpr const char* kDamageFoundByCheck = "pairlab-check/damage";

// Reads the whole file. Throws StudyError when it is not a study or cannot be opened. On a
// writable file, leaves (or clears) kDamageFoundByCheck.
StudyCheck check_study(const std::filesystem::path& path);

// SQLite's integrity_check alone: the problems, empty when intact.
std::vector<std::string> study_integrity_problems(const std::filesystem::path& path);

}  // namespace pairlab
