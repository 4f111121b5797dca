#include "dataset/storage_postgresql.h"

#include <libpq-fe.h>

#include <cstdlib>
#include <cstring>
#include <optional>
#include <unordered_map>

#include "dataset/study_file.h"

namespace pairlab::storage {
namespace {

// libpq's own messages run over several lines ("... unexpectedly\n\tThis probably means ...");
// an error is one line.
std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\t' || c == '\r') c = ' ';
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The server's own words, one line: "duplicate key value violates unique constraint ...".
std::string server_message(const PGresult* result, PGconn* connection) {
  const char* primary = result ? PQresultErrorField(result, PG_DIAG_MESSAGE_PRIMARY) : nullptr;
  std::string text = primary ? primary : PQerrorMessage(connection);
  if (text.rfind("ERROR:  ", 0) == 0) text.erase(0, 8);
  text = one_line(text);
  if (text.empty()) text = "the server gave no reason";
  if (PQstatus(connection) == CONNECTION_BAD)
    return "lost the connection to the server (" + text + ")";
  return text;
}

using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;

Result checked(PGconn* connection, PGresult* raw) {
  Result result(raw, &PQclear);
  const auto status = result ? PQresultStatus(result.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
    throw Error(server_message(result.get(), connection));
  }
  return result;
}

std::string quote_identifier(PGconn* connection, const std::string& name) {
  char* quoted = PQescapeIdentifier(connection, name.c_str(), name.size());
  if (!quoted) throw Error(PQerrorMessage(connection));
  std::string out = quoted;
  PQfreemem(quoted);
  return out;
}

class PgStatement final : public Statement {
 public:
  PgStatement(PGconn* connection, std::string name, const std::string& sql)
      : connection_(connection), name_(std::move(name)) {
    int count = 0;
    const std::string translated = postgresql_placeholders(sql, &count);
    checked(connection_, PQprepare(connection_, name_.c_str(), translated.c_str(), 0, nullptr));
    values_.resize(static_cast<std::size_t>(count));
    blobs_.resize(values_.size());
  }
  // The prepared statement ends with the session (PQfinish); nothing to release here.

  void bind(int index, std::int64_t value) override { text(index) = std::to_string(value); }
  void bind(int index, double value) override {
    char buffer[40];
    // 17 significant digits: every double reads back as the same double.
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    text(index) = buffer;
  }
  void bind(int index, const std::string& value) override { text(index) = value; }
  void bind(int index) override {
    slot(index);
    values_[static_cast<std::size_t>(index - 1)].reset();
    blobs_[static_cast<std::size_t>(index - 1)] = {nullptr, 0};
  }
  void bind_blob(int index, const void* data, std::size_t size) override {
    slot(index);
    values_[static_cast<std::size_t>(index - 1)].reset();
    // A non-null pointer even for no bytes: NULL is bind(index).
    static const char empty = 0;
    blobs_[static_cast<std::size_t>(index - 1)] = {data ? data : &empty, size};
  }

  int exec() override {
    run();
    const char* changed = PQcmdTuples(result_.get());
    const int rows = (changed && *changed) ? std::atoi(changed) : 0;
    reset();
    return rows;
  }
  bool step() override {
    if (!result_) {
      run();
      row_ = -1;
    }
    if (PQresultStatus(result_.get()) != PGRES_TUPLES_OK) return false;
    ++row_;
    blob_.reset();
    return row_ < PQntuples(result_.get());
  }
  void reset() override {
    result_.reset();
    blob_.reset();
    row_ = -1;
  }
  void clearBindings() override {
    for (auto& v : values_) v.reset();
    for (auto& b : blobs_) b = {nullptr, 0};
  }

  int column_count() override { return result_ ? PQnfields(result_.get()) : 0; }
  std::string column_name(int index) override {
    const char* name = result_ ? PQfname(result_.get(), index) : nullptr;
    return name ? name : "";
  }
  Kind column_kind(int index) override {
    if (PQgetisnull(current(), row_, index)) return Kind::Null;
    switch (PQftype(result_.get(), index)) {  // type oids of pg_type.h
      case 20:                                // int8
      case 21:                                // int2
      case 23:                                // int4
        return Kind::Integer;
      case 700:  // float4
      case 701:  // float8
        return Kind::Real;
      case 17:  // bytea
        return Kind::Blob;
      default:
        return Kind::Text;
    }
  }
  bool column_is_null(int index) override { return PQgetisnull(current(), row_, index) != 0; }
  std::int64_t column_int64(int index) override {
    return std::strtoll(PQgetvalue(current(), row_, index), nullptr, 10);
  }
  double column_double(int index) override {
    return std::strtod(PQgetvalue(current(), row_, index), nullptr);
  }
  std::string column_text(int index) override {
    const PGresult* r = current();
    return std::string(PQgetvalue(r, row_, index),
                       static_cast<std::size_t>(PQgetlength(r, row_, index)));
  }
  std::pair<const void*, std::size_t> column_blob(int index) override {
    const PGresult* r = current();
    if (PQgetisnull(r, row_, index)) return {nullptr, 0};
    if (!blob_ || blob_column_ != index) {
      std::size_t size = 0;
      unsigned char* bytes = PQunescapeBytea(
          reinterpret_cast<const unsigned char*>(PQgetvalue(r, row_, index)), &size);
      if (!bytes) throw Error("cannot decode a blob from the server (out of memory)");
      blob_.emplace(bytes, bytes + size);
      PQfreemem(bytes);
      blob_column_ = index;
    }
    return {blob_->data(), blob_->size()};
  }

 private:
  void slot(int index) {
    if (index < 1 || static_cast<std::size_t>(index) > values_.size()) {
      throw Error("parameter " + std::to_string(index) + " is out of range (the statement has " +
                  std::to_string(values_.size()) + ")");
    }
  }
  std::string& text(int index) {
    slot(index);
    blobs_[static_cast<std::size_t>(index - 1)] = {nullptr, 0};
    auto& value = values_[static_cast<std::size_t>(index - 1)];
    value.emplace();
    return *value;
  }
  const PGresult* current() const {
    if (!result_ || row_ < 0 || row_ >= PQntuples(result_.get())) {
      throw Error("no current row to read");
    }
    return result_.get();
  }
  void run() {
    std::vector<const char*> values(values_.size());
    std::vector<int> lengths(values_.size(), 0);
    std::vector<int> formats(values_.size(), 0);
    for (std::size_t i = 0; i < values_.size(); ++i) {
      if (blobs_[i].first) {
        values[i] = static_cast<const char*>(blobs_[i].first);
        lengths[i] = static_cast<int>(blobs_[i].second);
        formats[i] = 1;  // bytes as they are: no escaping, no text round trip
      } else if (values_[i]) {
        values[i] = values_[i]->c_str();
      } else {
        values[i] = nullptr;
      }
    }
    result_ = checked(connection_,
                      PQexecPrepared(connection_, name_.c_str(), static_cast<int>(values.size()),
                                     values.data(), lengths.data(), formats.data(), 0));
  }

  PGconn* connection_;
  std::string name_;
  std::vector<std::optional<std::string>> values_;
  std::vector<std::pair<const void*, std::size_t>> blobs_;
  Result result_{nullptr, &PQclear};
  int row_ = -1;
  std::optional<std::vector<unsigned char>> blob_;
  int blob_column_ = -1;
};

void ignore_notice(void*, const char*) {}

// Unless the location sets them: a server that went away (switched off, cable pulled) is
// noticed within seconds rather than after TCP's quarter of an hour of retries, so a recorder
// on it ends its take instead of hanging (docs/server.md, "When the server goes away").
// Keywords before dbname are defaults the URI overrides (libpq processes them in order).
PGconn* connect(const std::string& uri) {
  const char* const keywords[] = {
      "connect_timeout",  "keepalives",       "keepalives_idle", "keepalives_interval",
      "keepalives_count", "tcp_user_timeout", "dbname",          nullptr};
  const char* const values[] = {"10", "1", "10", "5", "3", "20000", uri.c_str(), nullptr};
  return PQconnectdbParams(keywords, values, 1);
}

class PgConnection final : public Connection {
 public:
  PgConnection(const std::string& uri, bool writable) : connection_(connect(uri)) {
    if (!connection_) throw Error("out of memory connecting to the server");
    if (PQstatus(connection_) != CONNECTION_OK) {
      const std::string reason = one_line(PQerrorMessage(connection_));
      PQfinish(connection_);
      throw Error(reason);
    }
    // NOTICEs ("schema already exists, skipping") are not the user's business.
    PQsetNoticeProcessor(connection_, ignore_notice, nullptr);
    try {
      exec("SET client_encoding = 'UTF8'");
      exec("SET lock_timeout = '" + std::to_string(study_file::kBusyTimeoutMs) + "ms'");
      if (!writable) exec("SET default_transaction_read_only = on");
    } catch (...) {
      PQfinish(connection_);
      throw;
    }
  }
  ~PgConnection() override {
    statements_.clear();
    PQfinish(connection_);
  }

  Dialect dialect() const override { return Dialect::PostgreSQL; }
  Statement& prepare(const std::string& sql) override {
    auto& statement = statements_[sql];
    if (!statement) {
      statement =
          std::make_unique<PgStatement>(connection_, "pairlab_" + std::to_string(++prepared_), sql);
    }
    return *statement;
  }
  void exec(const std::string& sql) override {
    checked(connection_, PQexec(connection_, sql.c_str()));
  }
  void begin_write() override {
    exec("BEGIN");
    try {
      // One writer per study at a time, as SQLite's BEGIN IMMEDIATE: the checks a write makes
      // before it inserts (the next annotation version, a unique key) stay true until commit.
      exec("SELECT pg_advisory_xact_lock(1347174722, hashtext(current_schema()))");
    } catch (...) {
      PQclear(PQexec(connection_, "ROLLBACK"));
      throw;
    }
  }
  int schema_version() override {
    // Two statements: the server resolves every table of a statement before running it.
    auto exists =
        checked(connection_, PQexec(connection_, "SELECT to_regclass('pairlab_study') IS NULL"));
    if (PQntuples(exists.get()) != 1 || std::string(PQgetvalue(exists.get(), 0, 0)) == "t")
      return -1;
    auto r = checked(connection_, PQexec(connection_,
                                         "SELECT version FROM pairlab_study WHERE application_id = "
                                         "1347174722"));
    if (PQntuples(r.get()) != 1 || PQgetisnull(r.get(), 0, 0)) return -1;
    return std::atoi(PQgetvalue(r.get(), 0, 0));
  }
  std::vector<std::string> damage() override { return {}; }

  PGconn* raw() { return connection_; }

 private:
  PGconn* connection_;
  int prepared_ = 0;
  std::unordered_map<std::string, std::unique_ptr<PgStatement>> statements_;
};

PgConnection& postgresql(Connection& connection) {
  auto* pg = dynamic_cast<PgConnection*>(&connection);
  if (!pg) throw Error("not a connection to a PostgreSQL server");
  return *pg;
}

int apply(PgConnection& pg, const std::vector<schema::Migration>& migrations, int from) {
  int version = from;
  for (const auto& migration : migrations) {
    if (migration.version <= version) continue;
    try {
      pg.exec(migration.sql);
    } catch (const Error& e) {
      throw Error("migration " + migration.name + " failed: " + e.what());
    }
    pg.exec("UPDATE pairlab_study SET version = " + std::to_string(migration.version));
    version = migration.version;
  }
  return version;
}

}  // namespace

std::string postgresql_placeholders(const std::string& sql, int* count) {
  std::string out;
  out.reserve(sql.size() + 16);
  int highest = 0;
  char quote = 0;
  for (std::size_t i = 0; i < sql.size(); ++i) {
    const char c = sql[i];
    if (quote) {
      out += c;
      if (c == quote) quote = 0;  // a doubled quote closes and reopens: same result
      continue;
    }
    if (c == '\'' || c == '"') {
      quote = c;
      out += c;
      continue;
    }
    if (c != '?') {
      out += c;
      continue;
    }
    std::size_t digits = i + 1;
    while (digits < sql.size() && sql[digits] >= '0' && sql[digits] <= '9') ++digits;
    int number = 0;
    if (digits > i + 1) {
      number = std::atoi(sql.substr(i + 1, digits - i - 1).c_str());
      i = digits - 1;
    } else {
      number = highest + 1;  // SQLite: a bare ? is one more than the largest so far
    }
    if (number > highest) highest = number;
    out += "$" + std::to_string(number);
  }
  if (count) *count = highest;
  return out;
}

std::unique_ptr<Connection> open_postgresql(const std::string& uri, bool writable) {
  return std::make_unique<PgConnection>(uri, writable);
}

int create_postgresql_study(Connection& connection,
                            const std::vector<schema::Migration>& migrations) {
  PgConnection& pg = postgresql(connection);
  // The study's schema: the first of the search_path (current_schema() is NULL until it exists).
  auto path = checked(pg.raw(), PQexec(pg.raw(),
                                       "SELECT (current_schemas(false))[1], "
                                       "(SELECT setting FROM pg_settings WHERE name = "
                                       "'search_path')"));
  if (PQgetisnull(path.get(), 0, 0)) {
    std::string first = PQgetvalue(path.get(), 0, 1);
    first = first.substr(0, first.find(','));
    while (!first.empty() && first.front() == ' ') first.erase(0, 1);
    if (first.size() >= 2 && first.front() == '"' && first.back() == '"') {
      first = first.substr(1, first.size() - 2);
    }
    if (first.empty() || first == "$user") {
      throw Error("the connection has no schema to hold the study (search_path is '" +
                  std::string(PQgetvalue(path.get(), 0, 1)) + "')");
    }
    pg.exec("CREATE SCHEMA IF NOT EXISTS " + quote_identifier(pg.raw(), first));
  }
  pg.begin_write();
  try {
    if (pg.schema_version() >= 0)
      throw Error("it already holds a PairLab study; not overwriting it");
    auto tables = checked(pg.raw(), PQexec(pg.raw(),
                                           "SELECT count(*) FROM pg_tables WHERE schemaname = "
                                           "current_schema()"));
    if (std::atoi(PQgetvalue(tables.get(), 0, 0)) > 0) {
      throw Error("its schema holds other tables, so it is not a PairLab study; not touching it");
    }
    const int version = apply(pg, migrations, 0);
    pg.exec("COMMIT");
    return version;
  } catch (...) {
    PQclear(PQexec(pg.raw(), "ROLLBACK"));
    throw;
  }
}

int upgrade_postgresql_study(Connection& connection,
                             const std::vector<schema::Migration>& migrations) {
  PgConnection& pg = postgresql(connection);
  pg.begin_write();
  try {
    // Read again under the lock: another station may have upgraded meanwhile.
    const int version = apply(pg, migrations, pg.schema_version());
    pg.exec("COMMIT");
    return version;
  } catch (...) {
    PQclear(PQexec(pg.raw(), "ROLLBACK"));
    throw;
  }
}

}  // namespace pairlab::storage
