// The study file's schema as ordered migrations: migration N takes PRAGMA user_version from
// N-1 to N. The SQL lives in schema/NNNN_name.sql and is embedded at build time.
#pragma once

#include <string>
#include <vector>

namespace pairlab::schema {

struct Migration {
  int version;       // the user_version after applying it
  std::string name;  // file name without extension, e.g. "0001_foundation"
  std::string sql;
};

// In ascending version order, versions 1, 2, 3, ... without gaps.
const std::vector<Migration>& migrations();

// The same steps in PostgreSQL's dialect (schema/postgresql/NNNN_name.sql): the same versions
// and names as migrations(), so a study has one schema version whatever engine holds it.
const std::vector<Migration>& postgresql_migrations();

}  // namespace pairlab::schema
