// The PostgreSQL engine behind storage::Connection, through libpq: a study is the schema that
// heads the connection's search_path in the database the URI names (`public` unless the URI
// says `options=-csearch_path%3Dname`), so one database can hold several studies.
//
// libpq's conventions hold: the URI (or `service=` in it) says where, ~/.pgpass or PGPASSFILE
// holds the password. Writers of one study queue on a transaction-level advisory lock of that
// study (SQLite's one-writer rule), waiting up to study_file::kBusyTimeoutMs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dataset/storage.h"
#include "schema/migrations.h"

namespace pairlab::storage {

// A connection to the server study at `uri`. A read-only one refuses writes at the server
// too (default_transaction_read_only). Throws storage::Error naming the server's reason.
std::unique_ptr<Connection> open_postgresql(const std::string& uri, bool writable);

// Makes the schema a new study: creates the schema if needed, refuses one that holds a study
// or other tables, applies `migrations` in one transaction. Returns the version reached.
int create_postgresql_study(Connection& connection,
                            const std::vector<schema::Migration>& migrations);

// Applies the migrations newer than the study's version, in one transaction under the
// study's write lock (another station may upgrade at the same moment). Returns the version.
int upgrade_postgresql_study(Connection& connection,
                             const std::vector<schema::Migration>& migrations);

// `?` and `?N` placeholders as PostgreSQL's `$N` (outside quotes); `count` gets the number of
// parameters. For tests of the translation.
std::string postgresql_placeholders(const std::string& sql, int* count = nullptr);

}  // namespace pairlab::storage
