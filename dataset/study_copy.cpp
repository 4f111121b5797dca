#include "dataset/study_copy.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "dataset/storage_postgresql.h"
#include "dataset/storage_sqlite.h"
#include "dataset/study.h"
#include "dataset/study_failure.h"
#include "dataset/study_file.h"
#include "dataset/study_integrity.h"
#include "schema/migrations.h"

namespace pairlab {
namespace {

// The tables in an order that satisfies every reference, with their primary key, and whether
// a row can change after it was written (then DST's row is brought up to date).
struct Table {
  const char* name;
  const char* key;
  bool mutable_rows;
};

// Left out: tables_left_out() below.
constexpr Table kTables[] = {
    {"study", "id", true},
    {"participant", "id", true},
    {"pairing", "id", false},
    {"plan_cell", "id", true},
    {"split", "id", false},
    {"training_run", "id", true},
    {"pending_run", "id", true},
    {"model", "id", false},
    {"take", "id", true},
    {"live_partner", "take_id", false},
    {"frame", "take_id, idx", false},
    {"frame_version", "take_id, version", false},
    {"version_frame", "take_id, version, idx", false},
    {"frames_in_use", "id", false},
    {"annotation", "id", false},
    {"cleaning_step", "id", false},
    {"split_member", "split_id, take_id", false},
    {"metric", "id", true},
    {"setting", "key", true},
};

constexpr const char* kIncomplete = kUnfinishedCopy;

std::unique_ptr<storage::Connection> raw(const StudyLocation& where, bool writable) {
  try {
    if (where.is_server()) return storage::open_postgresql(where.uri(), writable);
    return storage::open_sqlite(where.file(), writable);
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(), "cannot open '" + where.text() + "': " + e.what());
  }
}

// Column names, in the table's order (the same names in both engines' schemas).
std::vector<std::string> columns_of(storage::Connection& db, const std::string& table) {
  auto& q = db.prepare("SELECT * FROM " + table + " LIMIT 0");
  q.step();
  std::vector<std::string> names;
  for (int i = 0; i < q.column_count(); ++i) names.push_back(q.column_name(i));
  q.reset();
  return names;
}

std::string joined(const std::vector<std::string>& parts, const std::string& between) {
  std::string out;
  for (const auto& part : parts) out += (out.empty() ? "" : between) + part;
  return out;
}

std::string hex(const void* data, std::size_t size) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  out.reserve(size * 2);
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    out += digits[bytes[i] >> 4];
    out += digits[bytes[i] & 15];
  }
  return out;
}

std::string spelled(storage::Statement& q, int i) {
  switch (q.column_kind(i)) {
    case storage::Kind::Null:
      return "NULL";
    case storage::Kind::Integer:
      return std::to_string(q.column_int64(i));
    case storage::Kind::Real: {
      char buffer[40];
      std::snprintf(buffer, sizeof buffer, "%.17g", q.column_double(i));
      return buffer;
    }
    case storage::Kind::Blob: {
      const auto [data, size] = q.column_blob(i);
      return "x'" + hex(data, size) + "'";
    }
    case storage::Kind::Text:
      break;
  }
  return "'" + q.column_text(i) + "'";
}

void bind_same(storage::Statement& from, int i, storage::Statement& to, int index) {
  switch (from.column_kind(i)) {
    case storage::Kind::Null:
      to.bind(index);
      break;
    case storage::Kind::Integer:
      to.bind(index, static_cast<std::int64_t>(from.column_int64(i)));
      break;
    case storage::Kind::Real:
      to.bind(index, from.column_double(i));
      break;
    case storage::Kind::Blob: {
      const auto [data, size] = from.column_blob(i);
      to.bind_blob(index, data, size);
      break;
    }
    case storage::Kind::Text:
      to.bind(index, from.column_text(i));
      break;
  }
}

// INSERT of one row of `table`: kept when its key is there already, or brought up to date.
std::string insert_sql(const Table& table, const std::vector<std::string>& columns) {
  std::vector<std::string> marks(columns.size(), "?");
  std::string sql = "INSERT INTO " + std::string(table.name) + " (" + joined(columns, ", ") +
                    ") VALUES (" + joined(marks, ", ") + ") ON CONFLICT (" + table.key + ") ";
  if (!table.mutable_rows) return sql + "DO NOTHING";
  std::vector<std::string> sets;
  for (const auto& c : columns) sets.push_back(c + " = excluded." + c);
  return sql + "DO UPDATE SET " + joined(sets, ", ");
}

// Copies the rows `select` yields (bound by `bind`) in one transaction of DST.
void copy_rows(storage::Connection& from, storage::Connection& to, const Table& table,
               const std::vector<std::string>& columns, const std::string& where,
               const std::function<void(storage::Statement&)>& bind, StudyCopyReport& report) {
  auto& select = from.prepare("SELECT " + joined(columns, ", ") + " FROM " + table.name + where +
                              " ORDER BY " + table.key);
  auto& insert = to.prepare(insert_sql(table, columns));
  if (bind) bind(select);
  to.begin_write();
  try {
    while (select.step()) {
      for (int i = 0; i < static_cast<int>(columns.size()); ++i)
        bind_same(select, i, insert, i + 1);
      if (insert.exec() > 0) {
        ++report.rows_copied;
      } else {
        ++report.rows_kept;
      }
    }
    select.reset();
    to.exec("COMMIT");
  } catch (...) {
    select.reset();
    try {
      to.exec("ROLLBACK");
    } catch (...) {
    }
    throw;
  }
}

// Every row of every table, as study_rows spells them, read through `db` (in its snapshot when
// it is inside a transaction).
std::vector<std::string> rows_of(storage::Connection& db) {
  std::vector<std::string> rows;
  std::vector<Table> tables(std::begin(kTables), std::end(kTables));
  tables.push_back({"condition", "id", false});
  for (const Table& table : tables) {
    auto columns = columns_of(db, table.name);
    std::sort(columns.begin(), columns.end());  // engines may order added columns apart
    auto& q = db.prepare("SELECT " + joined(columns, ", ") + " FROM " + table.name + " ORDER BY " +
                         table.key);
    while (q.step()) {
      std::string line = std::string(table.name) + ":";
      for (int i = 0; i < static_cast<int>(columns.size()); ++i) {
        line += " " + columns[static_cast<std::size_t>(i)] + "=" + spelled(q, i);
      }
      rows.push_back(std::move(line));
    }
    q.reset();
  }
  return rows;
}

// Where the rows go: DST itself (a server, or a file that is an unfinished or an earlier copy
// of SRC: brought up to date in place, marked incomplete meanwhile), or for a new file a
// study built beside it under a temporary name, moved to DST's name only once it is whole.
struct Target {
  StudyLocation where;
  std::optional<std::filesystem::path> built;  // the file to publish as DST at the end
};

Target prepare_destination(const StudyLocation& source, const StudyLocation& destination) {
  Study src = Study::open(source.text(), StudyAccess::ReadOnly);
  const StudyInfo info = src.info();
  bool exists = false;
  if (destination.is_server()) {
    exists = raw(destination, false)->schema_version() >= 0;
  } else {
    std::error_code ec;
    exists = std::filesystem::exists(std::filesystem::symlink_status(destination.file(), ec));
  }
  if (!exists && !destination.is_server()) {
    // A private study's copy stays private; a server's study becomes an ordinary file.
    const auto built = study_file::temporary_beside(destination.file());
    study_file::create(built, schema::migrations(),
                       source.is_server()
                           ? std::nullopt
                           : std::optional(study_file::permissions_of(source.file())));
    return {StudyLocation(built), built};
  }
  if (!exists) {
    Study dst = Study::create(destination.text(), info);
    dst.set_setting(kIncomplete, source.text());
    return {destination, std::nullopt};
  }
  Study dst = Study::open(destination.text());
  const auto marker = dst.setting(kIncomplete);
  const bool same_study = dst.info().created_at == info.created_at && dst.info().name == info.name;
  if (!(marker && *marker == source.text()) && !same_study) {
    throw StudyError("'" + destination.text() + "' holds another study ('" + dst.info().name +
                     "', created " + dst.info().created_at + "); nothing was copied");
  }
  dst.set_setting(kIncomplete, source.text());
  return {destination, std::nullopt};
}

// Why a copy stopped, in the words that help: a damaged source is not cured by copying again.
std::string why_stopped(const StudyLocation& source, const std::string& what) {
  if (!source.is_server()) {
    std::vector<std::string> problems;
    try {
      problems = study_integrity_problems(source.file());
    } catch (const StudyError& e) {
      problems.push_back(e.what());
    }
    if (!problems.empty()) {
      return "'" + source.text() + "' is damaged (" + problems.front() +
             "), so it cannot be copied; run 'pairlab check " + source.text() +
             "' for the full report, and copy its backup instead";
    }
  }
  return what + " (run the same copy again to finish it)";
}

}  // namespace

StudyCopyReport copy_study(const StudyLocation& source, const StudyLocation& destination,
                           const std::function<void(const std::string&)>& progress) {
  if (source.text() == destination.text()) {
    throw StudyError("'" + source.text() + "' is both the source and the destination");
  }
  const Target target = prepare_destination(source, destination);
  const auto discard = [&] {
    if (target.built) study_file::remove_unfinished(*target.built);
  };
  StudyCopyReport report;
  try {
    auto from = raw(source, false);
    auto to = raw(target.where, true);
    // One snapshot of SRC for the whole copy and its comparison: a station writing meanwhile
    // cannot leave an annotation of a take that the copy had passed already, nor make the copy
    // differ from what it was copied from.
    from->exec(from->dialect() == storage::Dialect::PostgreSQL
                   ? "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY"
                   : "BEGIN");
    for (const Table& table : kTables) {
      if (progress) progress(table.name);
      const auto columns = columns_of(*from, table.name);
      if (std::string(table.name) != "frame") {
        copy_rows(*from, *to, table, columns, "", {}, report);
        continue;
      }
      // One take per transaction: an interrupted copy keeps every take it finished.
      std::vector<Id> takes;
      {
        auto& q = from->prepare("SELECT id FROM take ORDER BY id");
        while (q.step()) takes.push_back(q.column_int64(0));
        q.reset();
      }
      for (Id take : takes) {
        copy_rows(
            *from, *to, table, columns, " WHERE take_id = ?",
            [take](storage::Statement& s) { s.bind(1, static_cast<std::int64_t>(take)); }, report);
        ++report.takes;
      }
    }
    if (to->dialect() == storage::Dialect::PostgreSQL) {
      // Rows came with their ids: the next id each table hands out follows the largest.
      for (const Table& table : kTables) {
        if (std::string(table.key) != "id" || std::string(table.name) == "study") continue;
        to->exec(std::string("SELECT setval(pg_get_serial_sequence('") + table.name +
                 "', 'id'), COALESCE(MAX(id), 0) + 1, false) FROM " + table.name);
      }
    }
    // DST is whole when it holds exactly SRC's snapshot (its marker aside, removed next).
    auto& done = to->prepare("DELETE FROM setting WHERE key = ?");
    to->begin_write();
    done.bind(1, std::string(kIncomplete));
    done.exec();
    const auto copied = rows_of(*to);
    const auto original = rows_of(*from);
    if (copied != original) {
      to->exec("ROLLBACK");
      throw StudyError("the copy at '" + destination.text() + "' differs from '" + source.text() +
                       "' (" + std::to_string(copied.size()) + " and " +
                       std::to_string(original.size()) +
                       " rows in one snapshot); it was not finished");
    }
    to->exec("COMMIT");
    from->exec("COMMIT");
    report.rows_compared = static_cast<long long>(copied.size());
  } catch (const storage::Error& e) {
    discard();
    throw_study_error(e.kind(), "copying '" + source.text() + "' to '" + destination.text() +
                                    "' stopped: " + why_stopped(source, e.what()));
  } catch (...) {
    discard();
    throw;
  }
  if (target.built) {
    try {
      study_file::publish(*target.built, destination.file());
    } catch (...) {
      discard();
      throw;
    }
  }
  return report;
}

std::vector<std::string> copied_tables() {
  std::vector<std::string> names;
  for (const Table& table : kTables) names.emplace_back(table.name);
  return names;
}

const std::vector<TableLeftOut>& tables_left_out() {
  static const std::vector<TableLeftOut> left_out = {
      {"condition", "the condition grid is made by the schema itself, the same in every study"},
      {"pairlab_study",
       "the server's record of its schema version (an SQLite file keeps it in its header), "
       "written by the migrations that make the destination"},
  };
  return left_out;
}

std::vector<std::string> study_rows(const StudyLocation& location) {
  {
    Study::open(location.text(), StudyAccess::ReadOnly);
  }  // a study, of a version this build reads
  auto db = raw(location, false);
  try {
    return rows_of(*db);
  } catch (const storage::Error& e) {
    throw_study_error(e.kind(), "reading '" + location.text() + "' failed: " + e.what());
  }
}

}  // namespace pairlab
