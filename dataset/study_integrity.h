// SQLite's own consistency check of a study file (PRAGMA integrity_check), for the crash tests
// and for `pairlab info`-style diagnostics. Lives in dataset/ because only dataset speaks SQL.
// A free function over the path (its own read-only connection) so the Study class is untouched;
// the integrator may fold it into Study as Study::integrity_check().
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pairlab {

// The problems SQLite reports; empty when the file is intact ("ok"). Throws StudyError when
// the file cannot be opened.
std::vector<std::string> study_integrity_problems(const std::filesystem::path& path);

}  // namespace pairlab
