// The storage seam under the typed Study API: one connection to one study and its prepared
// statements, whatever engine holds the study (an SQLite file, a PostgreSQL server). The
// study_*.cpp files speak SQL only through this; each engine's file (storage_sqlite.cpp, ...)
// is the only code that calls its client library. Not part of the public API.
//
// SQL given to prepare() is written once for every engine: `?` placeholders (`?N` to reuse
// parameter N), `RETURNING id` for new rows, COALESCE, ON CONFLICT, integers for flags. The
// few statements that cannot be spelled the same (dialect()) choose their text themselves.
// See docs/decisions/2026-12-21-storage-backends.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dataset/errors.h"

namespace pairlab::storage {

enum class Dialect { SQLite, PostgreSQL };

// What a value of the current row holds (a copy between engines binds it as the same kind).
enum class Kind { Null, Integer, Real, Text, Blob };

// A failure of the engine (a constraint, a lost connection, a full disk): its own words and
// its kind (RefusedInput unless the disk or the server failed). Study turns it into a
// StudyError of the same kind that names the study and what was being done.
class Error : public pairlab::Error {
 public:
  explicit Error(const std::string& what, ErrorKind kind = ErrorKind::RefusedInput)
      : pairlab::Error(kind, what) {}
};

class Statement;

// One value of the current row of a Statement.
class Column {
 public:
  Column(Statement& statement, int index) : statement_(&statement), index_(index) {}
  bool isNull() const;
  int getInt() const { return static_cast<int>(getInt64()); }
  std::int64_t getInt64() const;
  double getDouble() const;
  std::string getString() const;  // "" for NULL
  // A blob's bytes, valid until the statement steps again or is reset.
  const void* getBlob() const;
  int getBytes() const;

 private:
  Statement* statement_;
  int index_;
};

// A prepared statement of one connection. Parameters are numbered from 1, columns from 0.
// After the last row (or exec) call reset() before binding again: a statement left mid-way
// may hold a read snapshot open.
class Statement {
 public:
  virtual ~Statement() = default;
  virtual void bind(int index, std::int64_t value) = 0;
  virtual void bind(int index, double value) = 0;
  virtual void bind(int index, const std::string& value) = 0;
  void bind(int index, int value) { bind(index, static_cast<std::int64_t>(value)); }
  void bind(int index, const char* value) { bind(index, std::string(value)); }
  virtual void bind(int index) = 0;  // NULL
  // The bytes must stay valid until the statement has run (exec or first step).
  virtual void bind_blob(int index, const void* data, std::size_t size) = 0;
  // Runs a statement that returns no rows; the number of rows it changed.
  virtual int exec() = 0;
  // The next row of the result (running the statement on the first call); false after the last.
  virtual bool step() = 0;
  virtual void reset() = 0;
  virtual void clearBindings() = 0;
  Column getColumn(int index) { return Column(*this, index); }

  // The result's columns, known once the statement has run (step() may return false).
  virtual int column_count() = 0;
  virtual std::string column_name(int index) = 0;
  virtual Kind column_kind(int index) = 0;
  virtual bool column_is_null(int index) = 0;
  virtual std::int64_t column_int64(int index) = 0;
  virtual double column_double(int index) = 0;
  virtual std::string column_text(int index) = 0;
  virtual std::pair<const void*, std::size_t> column_blob(int index) = 0;
};

// One connection to one study. Not thread-safe: one per thread, as Study says.
class Connection {
 public:
  virtual ~Connection() = default;
  virtual Dialect dialect() const = 0;
  // The statement for `sql`, prepared once per connection and kept.
  virtual Statement& prepare(const std::string& sql) = 0;
  // Statements without parameters or results (SAVEPOINT, COMMIT, ...).
  virtual void exec(const std::string& sql) = 0;
  // Starts the transaction of a write. Writers of one study queue here, one at a time (as
  // SQLite's BEGIN IMMEDIATE does), waiting up to the busy timeout for the one before.
  virtual void begin_write() = 0;
  // The study's schema version (0 for a new, empty one).
  virtual int schema_version() = 0;
  // Damage the engine can see before anything is written (SQLite's quick_check); empty when
  // intact or when the engine guards itself (a server).
  virtual std::vector<std::string> damage() = 0;
};

inline bool Column::isNull() const {
  return statement_->column_is_null(index_);
}
inline std::int64_t Column::getInt64() const {
  return statement_->column_int64(index_);
}
inline double Column::getDouble() const {
  return statement_->column_double(index_);
}
inline std::string Column::getString() const {
  return statement_->column_text(index_);
}
inline const void* Column::getBlob() const {
  return statement_->column_blob(index_).first;
}
inline int Column::getBytes() const {
  return static_cast<int>(statement_->column_blob(index_).second);
}

}  // namespace pairlab::storage
