#include "dataset/storage_postgresql.h"

#include <libpq-fe.h>
#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "dataset/study_file.h"
#include "dataset/timeouts.h"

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

// Whose failure a refused statement is: the server's when the connection is gone or the server
// is shutting down or out of resources (SQLSTATE classes 08, 57, 53), the input's otherwise.
ErrorKind server_kind(const PGresult* result, PGconn* connection) {
  if (PQstatus(connection) == CONNECTION_BAD) return ErrorKind::Server;
  const char* state = result ? PQresultErrorField(result, PG_DIAG_SQLSTATE) : nullptr;
  if (!state) return ErrorKind::Server;  // no answer from the server at all
  const std::string_view code(state);
  const bool server = code.starts_with("08") || code.starts_with("57") || code.starts_with("53");
  return server ? ErrorKind::Server : ErrorKind::RefusedInput;
}

using Result = std::unique_ptr<PGresult, decltype(&PQclear)>;

// One session with the server. Every statement is sent without waiting and its answer awaited
// with a deadline (kServerReplyTimeout): a frozen server keeps its TCP connection alive, so
// neither keepalives nor tcp_user_timeout ever end a wait for it; only a deadline does.
struct Link {
  PGconn* pg = nullptr;
  std::string server;    // "host:port", for messages
  std::string xid;       // the write transaction's id, once begin_write has it
  std::string given_up;  // why the session was given up; every later statement says so
};

std::string seconds_text(std::chrono::milliseconds ms) {
  const long long s = (ms.count() + 999) / 1000;
  return std::to_string(s) + " s";
}

// The server did not answer in time: the session is cut (shutdown, not close: libpq still owns
// the socket, and every later call on it fails at once), so the server, when it runs again,
// ends the session and rolls back whatever transaction it had not been told to commit.
[[noreturn]] void give_up(Link& link, bool commit, bool in_transaction) {
  ::shutdown(PQsocket(link.pg), SHUT_RDWR);
  const std::string waited = seconds_text(scaled(kServerReplyTimeout));
  std::string why = "the server " + link.server + " did not answer ";
  if (commit) {
    why += "the COMMIT within " + waited +
           ", so whether the transaction was saved is unknown until the server answers again; "
           "look at the study then before doing it again";
    if (!link.xid.empty())
      why += " (on the server, SELECT pg_xact_status('" + link.xid + "') tells)";
  } else {
    why += "within " + waited + " (frozen or overloaded?); the statement was not acknowledged";
    if (in_transaction) why += " and nothing of its transaction is saved";
  }
  link.given_up = "gave up the connection to the server " + link.server +
                  " after it did not answer within " + waited;
  throw Error(why, ErrorKind::Server);
}

bool wait_for_socket(PGconn* pg, bool writing, std::chrono::steady_clock::time_point deadline) {
  pollfd fd{PQsocket(pg), static_cast<short>(POLLIN | (writing ? POLLOUT : 0)), 0};
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    const int ready = ::poll(&fd, 1, static_cast<int>(left.count()));
    if (ready > 0) return true;
    if (ready < 0 && errno != EINTR) return true;  // libpq's next call reports the failure
  }
}

bool succeeded(const PGresult* result) {
  const auto status = PQresultStatus(result);
  return status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK;
}

// Awaits the results of what `send` handed to libpq; the first failing result, else the last.
// `sent` is false when libpq refused to send at all (it says why in PQerrorMessage).
Result await(Link& link, bool sent, bool commit, bool in_transaction) {
  PGconn* pg = link.pg;
  Result kept(nullptr, &PQclear);
  if (!sent) return kept;
  const auto deadline = std::chrono::steady_clock::now() + scaled(kServerReplyTimeout);
  bool flushing = true;
  while (true) {
    if (flushing) {
      const int flushed = PQflush(pg);
      if (flushed < 0) break;
      flushing = flushed == 1;
    }
    if (!PQconsumeInput(pg)) break;
    bool finished = false;
    while (!PQisBusy(pg)) {
      PGresult* raw = PQgetResult(pg);
      if (!raw) {
        finished = true;
        break;
      }
      // A migration sends several statements: its first failure is the one to report.
      if (!kept || succeeded(kept.get())) {
        kept.reset(raw);
      } else {
        PQclear(raw);
      }
    }
    if (finished) return kept;
    if (!wait_for_socket(pg, flushing, deadline)) give_up(link, commit, in_transaction);
  }
  // The connection failed: libpq has its error result ready without waiting.
  while (PGresult* raw = PQgetResult(pg)) {
    if (!kept) {
      kept.reset(raw);
    } else {
      PQclear(raw);
    }
    if (PQstatus(pg) == CONNECTION_BAD && kept) break;
  }
  return kept;
}

Result checked(Link& link, Result result) {
  const auto status = result ? PQresultStatus(result.get()) : PGRES_FATAL_ERROR;
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
    throw Error(server_message(result.get(), link.pg), server_kind(result.get(), link.pg));
  }
  return result;
}

void usable(const Link& link) {
  if (!link.given_up.empty()) {
    throw Error(link.given_up + "; open the study again", ErrorKind::Server);
  }
}

bool in_transaction(const Link& link) {
  const auto state = PQtransactionStatus(link.pg);
  return state == PQTRANS_INTRANS || state == PQTRANS_INERROR;
}

// A statement without parameters (several, for a migration), its results checked.
Result run_text(Link& link, const std::string& sql) {
  usable(link);
  // A BEGIN not answered opened nothing the server could commit: as inside a transaction.
  const bool inside = in_transaction(link) || sql == "BEGIN";
  return checked(link,
                 await(link, PQsendQuery(link.pg, sql.c_str()) == 1, sql == "COMMIT", inside));
}

// ROLLBACK after a failure, which may itself fail: the session is then gone, and the server
// rolls back on its own.
void roll_back(Link& link) {
  try {
    run_text(link, "ROLLBACK");
  } catch (const Error&) {
  }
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
  PgStatement(Link& link, std::string name, const std::string& sql)
      : link_(link), name_(std::move(name)) {
    int count = 0;
    const std::string translated = postgresql_placeholders(sql, &count);
    usable(link_);
    const bool inside = in_transaction(link_);
    checked(
        link_,
        await(link_, PQsendPrepare(link_.pg, name_.c_str(), translated.c_str(), 0, nullptr) == 1,
              false, inside));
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
    usable(link_);
    const bool inside = in_transaction(link_);
    const bool sent = PQsendQueryPrepared(link_.pg, name_.c_str(), static_cast<int>(values.size()),
                                          values.data(), lengths.data(), formats.data(), 0) == 1;
    result_ = checked(link_, await(link_, sent, false, inside));
  }

  Link& link_;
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

std::string server_name(PGconn* pg) {
  const char* host = PQhost(pg);
  const char* port = PQport(pg);
  std::string name = host && *host ? host : "localhost";
  if (port && *port) name += ":" + std::string(port);
  return name;
}

class PgConnection final : public Connection {
 public:
  PgConnection(const std::string& uri, bool writable) {
    link_.pg = connect(uri);
    if (!link_.pg) throw Error("out of memory connecting to the server");
    if (PQstatus(link_.pg) != CONNECTION_OK) {
      const std::string reason = one_line(PQerrorMessage(link_.pg));
      PQfinish(link_.pg);
      throw Error(reason, ErrorKind::Server);
    }
    link_.server = server_name(link_.pg);
    // NOTICEs ("schema already exists, skipping") are not the user's business.
    PQsetNoticeProcessor(link_.pg, ignore_notice, nullptr);
    try {
      // Sending never waits for the server either (a frozen one stops reading).
      if (PQsetnonblocking(link_.pg, 1) != 0) throw Error(one_line(PQerrorMessage(link_.pg)));
      exec("SET client_encoding = 'UTF8'");
      exec("SET lock_timeout = '" + std::to_string(study_file::kBusyTimeoutMs) + "ms'");
      if (!writable) exec("SET default_transaction_read_only = on");
    } catch (...) {
      PQfinish(link_.pg);
      throw;
    }
  }
  ~PgConnection() override {
    statements_.clear();
    PQfinish(link_.pg);
  }

  Dialect dialect() const override { return Dialect::PostgreSQL; }
  Statement& prepare(const std::string& sql) override {
    auto& statement = statements_[sql];
    if (!statement) {
      statement =
          std::make_unique<PgStatement>(link_, "pairlab_" + std::to_string(++prepared_), sql);
    }
    return *statement;
  }
  void exec(const std::string& sql) override { run_text(link_, sql); }
  void begin_write() override {
    link_.xid.clear();
    exec("BEGIN");
    try {
      // One writer per study at a time, as SQLite's BEGIN IMMEDIATE: the checks a write makes
      // before it inserts (the next annotation version, a unique key) stay true until commit.
      // The transaction's id comes in the same round trip: a COMMIT the server never answers
      // can be looked up by it (give_up).
      auto r = run_text(link_,
                        "SELECT pg_advisory_xact_lock(1347174722, hashtext(current_schema())), "
                        "pg_current_xact_id()");
      if (PQntuples(r.get()) == 1) link_.xid = PQgetvalue(r.get(), 0, 1);
    } catch (...) {
      roll_back(link_);
      throw;
    }
  }
  int schema_version() override {
    // Two statements: the server resolves every table of a statement before running it.
    auto exists = run_text(link_, "SELECT to_regclass('pairlab_study') IS NULL");
    if (PQntuples(exists.get()) != 1 || std::string(PQgetvalue(exists.get(), 0, 0)) == "t")
      return -1;
    auto r = run_text(link_, "SELECT version FROM pairlab_study WHERE application_id = 1347174722");
    if (PQntuples(r.get()) != 1 || PQgetisnull(r.get(), 0, 0)) return -1;
    return std::atoi(PQgetvalue(r.get(), 0, 0));
  }
  std::vector<std::string> damage() override { return {}; }

  Link& link() { return link_; }

 private:
  Link link_;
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
  auto path = run_text(pg.link(),
                       "SELECT (current_schemas(false))[1], "
                       "(SELECT setting FROM pg_settings WHERE name = 'search_path')");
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
    pg.exec("CREATE SCHEMA IF NOT EXISTS " + quote_identifier(pg.link().pg, first));
  }
  pg.begin_write();
  try {
    if (pg.schema_version() >= 0)
      throw Error("it already holds a PairLab study; not overwriting it");
    auto tables =
        run_text(pg.link(), "SELECT count(*) FROM pg_tables WHERE schemaname = current_schema()");
    if (std::atoi(PQgetvalue(tables.get(), 0, 0)) > 0) {
      throw Error("its schema holds other tables, so it is not a PairLab study; not touching it");
    }
    const int version = apply(pg, migrations, 0);
    pg.exec("COMMIT");
    return version;
  } catch (...) {
    roll_back(pg.link());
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
    roll_back(pg.link());
    throw;
  }
}

}  // namespace pairlab::storage
