// Internals shared by the study_*.cpp files: the connection (dataset/storage.h, whichever
// engine holds the study) and the transaction depth. Not part of the public API.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dataset/storage.h"
#include "dataset/study.h"
#include "dataset/study_failure.h"
#include "dataset/study_location.h"

namespace pairlab {

// A cached prepared statement in use. Resetting it when the scope ends matters: a statement
// left mid-way keeps a read transaction open, which would pin an old WAL snapshot and make
// the next write of this connection fail instead of waiting.
class Query {
 public:
  explicit Query(storage::Statement& statement) : statement_(statement) {}
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  ~Query() {
    try {
      statement_.reset();
      statement_.clearBindings();
    } catch (...) {
    }
  }
  storage::Statement* operator->() { return &statement_; }
  storage::Statement& operator*() { return statement_; }
  bool step() { return statement_.step(); }
  // For an INSERT ... RETURNING id: runs it and gives the new row's id.
  Id returning_id() {
    if (!statement_.step()) throw storage::Error("the new row's id was not returned");
    return statement_.getColumn(0).getInt64();
  }

 private:
  storage::Statement& statement_;
};

struct Study::Impl {
  Impl(const StudyLocation& where, std::unique_ptr<storage::Connection> connection, bool writable);
  ~Impl();

  StudyLocation location;
  std::filesystem::path path;  // the file, or the server's URI, for messages
  bool writable;
  std::unique_ptr<storage::Connection> db;
  std::string token;  // this connection as a recording writer (recording_owner.h)
  int depth = 0;      // transaction nesting

  Query query(const std::string& sql);
  // BEGIN IMMEDIATE at depth 0, a SAVEPOINT inside: a nested failure undoes only its part
  // when the caller catches it, and everything when it propagates.
  void transaction(const std::function<void()>& work);
};

// "2026-12-13T03:40:00.123Z"
std::string now_iso();

// Bind an optional value or NULL.
void bind_optional(storage::Statement& statement, int index, const std::optional<long long>& value);
void bind_optional(storage::Statement& statement, int index, const std::optional<int>& value);
void bind_optional_text(storage::Statement& statement, int index,
                        const std::optional<std::string>& value);
std::optional<long long> column_optional_id(storage::Statement& statement, int index);
std::optional<int> column_optional_int(storage::Statement& statement, int index);

// Refuses a run (or a pending run) with no method, a missing split or hyper-parameters that
// are not JSON; `what` names it in the message.
void check_run(Study::Impl& impl, const TrainingRun& run, const std::string& what);

// Whether `text` is valid JSON (what SQLite's json_valid accepts), checked before writing so
// every engine refuses the same values with the same message.
bool json_valid(const std::string& text);

// Runs a read and turns engine failures into StudyError naming `what`.
template <typename F>
auto reading(const Study::Impl& impl, const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(),
                      "reading " + what + " from '" + impl.path.string() + "' failed: " + e.what());
  }
}

// Every row of `sql`, its `?` bound to `keys` in order, each made by `read`.
template <typename Read, typename... Keys>
auto read_rows(Study::Impl& impl, const std::string& sql, Read read, const Keys&... keys) {
  auto q = impl.query(sql);
  int index = 0;
  (q->bind(++index, static_cast<int64_t>(keys)), ...);
  std::vector<decltype(read(*q))> out;
  while (q.step()) out.push_back(read(*q));
  return out;
}

// The row of `sql` (one `?`: the id), or a StudyError "<what> <id> does not exist".
template <typename Read>
auto read_row(Study::Impl& impl, const std::string& sql, Id id, const std::string& what,
              Read read) {
  auto q = impl.query(sql);
  q->bind(1, static_cast<int64_t>(id));
  if (!q.step()) throw StudyError(what + " " + std::to_string(id) + " does not exist");
  return read(*q);
}

}  // namespace pairlab
