// How a file becomes a study file: recognising one, creating one, upgrading it and opening
// connections to it. Study (study.h) uses these with the build's migrations; tests use them
// with their own list to exercise an upgrade from an older version.
//
// THE RULE (docs/decisions/2026-12-16-one-door-to-study-files.md): this file is the only place
// in PairLab that opens a study file, and it opens it only through SQLite. No std::ifstream,
// fopen, open(2), copy or remove of a study, its -wal or its -shm anywhere else, in any
// process that might hold a connection: on Linux close() of any descriptor of a file drops
// all of the process's POSIX locks on it, so another process believes it holds the last
// connection, checkpoints and deletes the WAL under the live one, and acknowledged writes
// vanish. SQLite's own unix VFS knows this and defers such closes; code of ours would not.
//
// Recognition never writes: the file is opened read-only through SQLite, and only a file
// that passes (application id, version) is opened for writing.
#pragma once

#include <SQLiteCpp/SQLiteCpp.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "schema/migrations.h"

namespace pairlab::study_file {

// PRAGMA application_id of every PairLab study: "PLAB" in ASCII.
inline constexpr std::int32_t kApplicationId = 0x504C4142;

// How long a connection waits for another connection's write before giving up (ms).
inline constexpr int kBusyTimeoutMs = 10000;

// When `path` is a symbolic link to nothing, what every command says of it (a study is
// neither opened nor created through such a link); otherwise "".
std::string dangling_link_problem(const std::filesystem::path& path);

// Throws StudyError unless `path` is an existing PairLab study whose version is at most
// `latest_version`; returns its version (0..latest). The file is not modified.
int check(const std::filesystem::path& path, int latest_version);

// Creates a new study file with the application id, WAL mode and `migrations` applied;
// refuses an existing path. With `exact_mode` (a copy of a study) the file gets exactly those
// permissions, whatever the umask; else 0644 narrowed by the umask. Its -wal and -shm get the
// file's. Returns the version reached.
int create(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations,
           std::optional<unsigned> exact_mode = std::nullopt);

// The permission bits of the study file at `path` (0644 when it cannot be read).
unsigned permissions_of(const std::filesystem::path& path);

// Applies the migrations newer than the file's version, all in one IMMEDIATE transaction
// (an error leaves the file at its old version). Call after check(). Returns the new version.
int upgrade(const std::filesystem::path& path, const std::vector<schema::Migration>& migrations);

// Whether this process may write the study: the file and its folder (where SQLite keeps the
// -wal and -shm) are writable. Throws StudyError naming what is read-only otherwise.
void require_writable(const std::filesystem::path& path);

// A connection for reading or writing. A read-only connection to a file this process cannot
// write (read-only media, a write-protected file) reads it as immutable when no writer left a
// WAL behind, so it creates no -shm (which would later block writers) and works in a
// read-only folder.
SQLite::Database connect(const std::filesystem::path& path, bool writable);

// Removes a study that create() made but that could not be finished (with its -wal, -shm).
// Only for a file no connection of any process has open.
void remove_unfinished(const std::filesystem::path& path);

// A new, unused name beside `path` for building a study that no other process knows of.
std::filesystem::path temporary_beside(const std::filesystem::path& path);

// Moves the finished, closed study `built` to `path` in one rename that never replaces an
// existing file (a study someone created meanwhile stays as it was: StudyError; the caller
// removes `built`). Refuses a `built` whose WAL still holds pages (they would stay behind).
void publish(const std::filesystem::path& built, const std::filesystem::path& path);

// A consistent copy of the study at `dest` while other processes may be writing it (SQLite's
// online backup: one snapshot; a file copy of a study in use can be torn). The copy is built
// beside `dest`, checked, and moved into place without replacing an existing file.
void backup(const std::filesystem::path& path, const std::filesystem::path& dest);

// PRAGMA quick_check through `db`, once per process for a file that passed (a study opened
// many times by one process, as the studio's workers do, is checked once): the problems,
// empty when intact.
std::vector<std::string> quick_check_once(SQLite::Database& db, const std::filesystem::path& path);

}  // namespace pairlab::study_file
