#include "dataset/storage_sqlite.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <sqlite3.h>

#include <sstream>
#include <unordered_map>

#include "dataset/side_files.h"
#include "dataset/study_file.h"
#include "dataset/study_integrity.h"

namespace pairlab::storage {
namespace {

// Why the connection refused its last commit (side files changed), empty when it did not.
using Refusal = std::string;

// Every SQLiteCpp failure leaves as storage::Error with SQLite's own words, or with ours when
// the commit hook refused the commit (SQLite would only say "constraint failed").
template <typename F>
auto guarded(F&& f, const Refusal* refusal = nullptr) -> decltype(f()) {
  try {
    return f();
  } catch (const SQLite::Exception& e) {
    if (refusal && !refusal->empty() && e.getExtendedErrorCode() == SQLITE_CONSTRAINT_COMMITHOOK) {
      throw Error(*refusal);
    }
    const int code = e.getErrorCode() & 0xff;
    const bool disk = code == SQLITE_FULL || code == SQLITE_IOERR;
    throw Error(e.what(), disk ? ErrorKind::Disk : ErrorKind::RefusedInput);
  }
}

class SqliteStatement final : public Statement {
 public:
  SqliteStatement(SQLite::Database& db, const std::string& sql, const Refusal& refusal)
      : statement_(guarded([&] { return SQLite::Statement(db, sql); })), refusal_(refusal) {}

  void bind(int index, std::int64_t value) override {
    guarded([&] { statement_.bind(index, static_cast<int64_t>(value)); });
  }
  void bind(int index, double value) override {
    guarded([&] { statement_.bind(index, value); });
  }
  void bind(int index, const std::string& value) override {
    guarded([&] { statement_.bind(index, value); });
  }
  void bind(int index) override {
    guarded([&] { statement_.bind(index); });
  }
  void bind_blob(int index, const void* data, std::size_t size) override {
    guarded([&] { statement_.bindNoCopy(index, data, static_cast<int>(size)); });
  }
  // Ready to run again at once, as the PostgreSQL statement is (bindings are kept).
  int exec() override {
    return guarded(
        [&] {
          const int changed = statement_.exec();
          statement_.reset();
          return changed;
        },
        &refusal_);
  }
  bool step() override {
    return guarded([&] { return statement_.executeStep(); }, &refusal_);
  }
  void reset() override {
    guarded([&] { statement_.reset(); });
  }
  void clearBindings() override {
    guarded([&] { statement_.clearBindings(); });
  }
  int column_count() override { return statement_.getColumnCount(); }
  std::string column_name(int index) override {
    return guarded([&] { return std::string(statement_.getColumnName(index)); });
  }
  Kind column_kind(int index) override {
    return guarded([&] {
      switch (statement_.getColumn(index).getType()) {
        case SQLITE_INTEGER:
          return Kind::Integer;
        case SQLITE_FLOAT:
          return Kind::Real;
        case SQLITE_BLOB:
          return Kind::Blob;
        case SQLITE_NULL:
          return Kind::Null;
        default:
          return Kind::Text;
      }
    });
  }
  bool column_is_null(int index) override {
    return guarded([&] { return statement_.getColumn(index).isNull(); });
  }
  std::int64_t column_int64(int index) override {
    return guarded([&] { return statement_.getColumn(index).getInt64(); });
  }
  double column_double(int index) override {
    return guarded([&] { return statement_.getColumn(index).getDouble(); });
  }
  std::string column_text(int index) override {
    return guarded([&] { return statement_.getColumn(index).getString(); });
  }
  std::pair<const void*, std::size_t> column_blob(int index) override {
    return guarded([&] {
      const SQLite::Column column = statement_.getColumn(index);
      return std::pair<const void*, std::size_t>(column.getBlob(),
                                                 static_cast<std::size_t>(column.getBytes()));
    });
  }

 private:
  SQLite::Statement statement_;
  const Refusal& refusal_;
};

class SqliteConnection final : public Connection {
 public:
  SqliteConnection(const std::filesystem::path& path, bool writable)
      : path_(path), db_(guarded([&] { return study_file::connect(path, writable); })) {
    guarded([&] {
      db_.exec("PRAGMA foreign_keys = ON");
      if (writable) {
        db_.exec("PRAGMA journal_mode = WAL");
        db_.exec("PRAGMA synchronous = NORMAL");
      }
    });
    // Both files are open now (the statements above read the study).
    study_file::report_bus_errors_on_shm();
    side_files_ = study_file::SideFiles(path);
    if (writable) ::sqlite3_commit_hook(db_.getHandle(), &SqliteConnection::before_commit, this);
  }
  ~SqliteConnection() override {
    statements_.clear();  // finalised before the database closes
    if (!side_files_.changed().empty()) {
      // The last connection's close would checkpoint the -wal through this process's stale
      // index and delete it: what other processes saved meanwhile, through the new -shm, would
      // go with it. Leave both files to the next opener, which rebuilds the index from the -wal.
      ::sqlite3_db_config(db_.getHandle(), SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
      int persist = 1;
      ::sqlite3_file_control(db_.getHandle(), "main", SQLITE_FCNTL_PERSIST_WAL, &persist);
    }
  }

  Dialect dialect() const override { return Dialect::SQLite; }
  Statement& prepare(const std::string& sql) override {
    auto& statement = statements_[sql];
    if (!statement) statement = std::make_unique<SqliteStatement>(db_, sql, refusal_);
    return *statement;
  }
  void exec(const std::string& sql) override {
    guarded([&] { db_.exec(sql); }, &refusal_);
  }
  void begin_write() override {
    // IMMEDIATE: the write lock now, waiting for the busy timeout, instead of a deadlock error
    // when two readers both try to upgrade.
    exec("BEGIN IMMEDIATE");
  }
  int schema_version() override {
    return guarded([&] { return db_.execAndGet("PRAGMA user_version").getInt(); });
  }
  // SQLite's quick_check (once per process), then what the last `pairlab check` found that
  // SQLite does not see (study_integrity.h): one row, whatever the study's size.
  std::vector<std::string> damage() override {
    auto problems = study_file::quick_check_once(db_, path_);
    if (!problems.empty()) return problems;
    return guarded([&] {
      SQLite::Statement q(db_, "SELECT value FROM setting WHERE key = ?");
      q.bind(1, kDamageFoundByCheck);
      if (!q.executeStep()) return problems;
      std::stringstream lines(q.getColumn(0).getString());
      for (std::string line; std::getline(lines, line);) problems.push_back(line);
      return problems;
    });
  }

 private:
  // Every commit of this connection, whichever statement makes it, passes here first: a commit
  // through a -wal or -shm that is no longer the study's would be acknowledged and then lost.
  // Non-zero turns the COMMIT into a ROLLBACK.
  static int before_commit(void* self) {
    auto& connection = *static_cast<SqliteConnection*>(self);
    const std::string changed = connection.side_files_.changed();
    if (changed.empty()) return 0;
    const std::string study = connection.path_.string();
    connection.refusal_ = changed +
                          "; this change was not saved and this program saves nothing more to it "
                          "(what it reported saved before stays in the study). Close every "
                          "program using the study, then run 'pairlab check " +
                          study + "'";
    return 1;
  }

  std::filesystem::path path_;
  SQLite::Database db_;
  study_file::SideFiles side_files_;
  Refusal refusal_;
  std::unordered_map<std::string, std::unique_ptr<SqliteStatement>> statements_;
};

}  // namespace

std::unique_ptr<Connection> open_sqlite(const std::filesystem::path& path, bool writable) {
  return std::make_unique<SqliteConnection>(path, writable);
}

}  // namespace pairlab::storage
