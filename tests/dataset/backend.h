// Which engine the dataset suite runs against. By default every study is an SQLite file; with
// PAIRLAB_TEST_POSTGRESQL set, every study a test makes is a schema on a PostgreSQL server:
//   PAIRLAB_TEST_POSTGRESQL=DIR    the cluster scripts/pg-cluster.sh started in DIR (ctest's
//                                  fixture does that), or
//   PAIRLAB_TEST_POSTGRESQL=start  a private cluster of this process, stopped at its end,
//   and PAIRLAB_TEST_PG_URI (with PGPASSFILE) instead names a server someone else runs.
// Without the server programs every test of that run is skipped, saying so; any other
// failure to reach the server fails the tests.
#pragma once

#include <filesystem>
#include <string>

#include "dataset/study_location.h"

namespace pairlab::testing {

bool on_server();

// Where the test's study `path` lives in this run: the path itself, or the server schema that
// stands for it as a postgresql:// URI (the same one for the same path, in this process and
// its forks), which Study::open and create read as the server study.
std::filesystem::path study_at(const std::filesystem::path& path);

// Everything the study at study_at(path) holds, to compare before and after a refused change:
// the file's bytes, or on the server every row of the study (study_rows), since a server
// study has no bytes of its own to compare.
std::string study_state(const std::filesystem::path& path);

}  // namespace pairlab::testing
