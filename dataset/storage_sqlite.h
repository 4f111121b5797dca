// The SQLite engine behind storage::Connection: a study file, opened through study_file.h
// (the one door to study files) with WAL, foreign keys and the busy timeout.
#pragma once

#include <filesystem>
#include <memory>

#include "dataset/storage.h"

namespace pairlab::storage {

// A connection for reading or writing the study file at `path` (already checked by
// study_file::check). Throws storage::Error when SQLite cannot open it.
std::unique_ptr<Connection> open_sqlite(const std::filesystem::path& path, bool writable);

}  // namespace pairlab::storage
