// How a file becomes a study file: recognising one, creating one and upgrading it. Study
// (study.h) uses these with the build's migrations; tests use them with their own list to
// exercise an upgrade from an older version.
//
// Recognition never writes: the file is first read as bytes (an SQLite header?), then opened
// read-only to read PRAGMA application_id and user_version. Only a file that passes is
// opened for writing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "schema/migrations.h"

namespace pairlab::study_file {

// PRAGMA application_id of every PairLab study: "PLAB" in ASCII.
inline constexpr std::int32_t kApplicationId = 0x504C4142;

// Throws StudyError unless `path` is an existing PairLab study whose version is at most
// `latest_version`; returns its version (0..latest). The file is not modified.
int check(const std::filesystem::path& path, int latest_version);

// Creates a new study file with the application id, WAL mode and `migrations` applied;
// refuses an existing path. Returns the version reached.
int create(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations);

// Applies the migrations newer than the file's version, all in one IMMEDIATE transaction
// (an error leaves the file at its old version). Call after check(). Returns the new version.
int upgrade(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations);

}  // namespace pairlab::study_file
