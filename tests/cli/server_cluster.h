// The PostgreSQL cluster of the ctest fixture (scripts/pg-cluster.sh), for the command-line
// tests that run against a server (postgresql.*OnAServer.*): where it is, and a schema of the
// test's own as a study location. PAIRLAB_TEST_POSTGRESQL names the cluster's folder.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>

namespace pairlab::testing {

struct TestCluster {
  std::string admin_uri;  // postgresql://pairlab_admin@127.0.0.1:PORT/postgres
  std::string host, port, database;
  std::string pgpass;  // the administrator's password file (PGPASSFILE)

  // The study in schema `schema`, as the administrator, and as a location naming no user
  // (the station's PGUSER says who connects).
  std::string admin_study(const std::string& schema) const {
    return admin_uri + "?options=-csearch_path%3D" + schema;
  }
  std::string study(const std::string& schema) const {
    return "postgresql://" + host + ":" + port + "/" + database + "?options=-csearch_path%3D" +
           schema;
  }
};

inline std::string cluster_env_value(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  }
  return "";
}

// The cluster, or nothing with `skip` saying why the test cannot run here.
inline std::optional<TestCluster> test_cluster(std::string& skip) {
  const char* dir = std::getenv("PAIRLAB_TEST_POSTGRESQL");
  if (!dir || !*dir) {
    skip = "runs against a server as postgresql.* (ctest starts the cluster)";
    return std::nullopt;
  }
  const std::string env = std::string(dir) + "/env";
  skip = cluster_env_value(env, "PAIRLAB_TEST_PG_UNAVAILABLE");
  if (!skip.empty()) return std::nullopt;
  TestCluster c;
  c.admin_uri = cluster_env_value(env, "PAIRLAB_TEST_PG_URI");
  c.pgpass = cluster_env_value(env, "PGPASSFILE");
  std::smatch m;
  if (!std::regex_match(c.admin_uri, m, std::regex(R"(postgresql://[^@]+@([^:/]+):(\d+)/(\w+))"))) {
    throw std::runtime_error(env + " names no server");
  }
  c.host = m[1];
  c.port = m[2];
  c.database = m[3];
  return c;
}

// Runs SQL as the cluster's administrator through psql's standard input (no secret on a
// command line); true when every statement succeeded.
inline bool as_cluster_admin(const TestCluster& cluster, const std::string& sql) {
  const std::string command = "PGPASSFILE='" + cluster.pgpass + "' psql '" + cluster.admin_uri +
                              "' -Xq -v ON_ERROR_STOP=1 >/dev/null";
  FILE* psql = ::popen(command.c_str(), "w");
  if (!psql) return false;
  std::fputs(("SET client_min_messages TO warning;\n" + sql).c_str(), psql);
  const int status = ::pclose(psql);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace pairlab::testing
