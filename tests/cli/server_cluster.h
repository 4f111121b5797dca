// The PostgreSQL cluster of the ctest fixture (scripts/pg-cluster.sh), for the command-line
// tests that run against a server (postgresql.*OnAServer.*): where it is, and a schema of the
// test's own as a study location. PAIRLAB_TEST_POSTGRESQL names the cluster's folder.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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

// The output of SQL run as the cluster's administrator (psql -At: one value per line).
inline std::string cluster_admin_query(const TestCluster& cluster, const std::string& sql) {
  const std::string command = "PGPASSFILE='" + cluster.pgpass + "' psql '" + cluster.admin_uri +
                              "' -XAtq -c \"" + sql + "\" 2>/dev/null";
  std::string out;
  if (FILE* psql = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, psql)) > 0) out.append(buffer, n);
    ::pclose(psql);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// A cluster of the test's own (scripts/pg-cluster.sh), for a test that does to its server what
// no other client may see: freezing it. PAIRLAB_TEST_SOURCE_DIR must be defined where used.
class PrivateCluster {
 public:
  explicit PrivateCluster(const std::string& script) : script_(script) {
    std::random_device random;
    dir_ = (std::filesystem::temp_directory_path() /
            ("pairlab-private-pg-" + std::to_string(random()) + std::to_string(random())))
               .string();
    const int status = run("start");
    if (status == 3) {
      unavailable_ = "the PostgreSQL server programs are not installed";
      return;
    }
    if (status != 0) throw std::runtime_error(script + " could not start a cluster");
    const std::string env = dir_ + "/env";
    cluster_.admin_uri = cluster_env_value(env, "PAIRLAB_TEST_PG_URI");
    cluster_.pgpass = cluster_env_value(env, "PGPASSFILE");
    std::smatch m;
    if (!std::regex_match(cluster_.admin_uri, m,
                          std::regex(R"(postgresql://[^@]+@([^:/]+):(\d+)/(\w+))"))) {
      throw std::runtime_error(env + " names no server");
    }
    cluster_.host = m[1];
    cluster_.port = m[2];
    cluster_.database = m[3];
  }
  ~PrivateCluster() {
    thaw();
    run("stop");
  }
  PrivateCluster(const PrivateCluster&) = delete;
  PrivateCluster& operator=(const PrivateCluster&) = delete;

  const std::string& unavailable() const { return unavailable_; }
  const TestCluster& cluster() const { return cluster_; }

  // SIGSTOP to the postmaster and every process it started: the server stops answering while
  // its kernel still accepts connections and ACKs what clients send (a hung VM, a stalled disk).
  void freeze() { signal_server(SIGSTOP); }
  void thaw() { signal_server(SIGCONT); }
  // The server is gone (shut down as a crashed host's would be): clients cannot connect.
  bool stop() { return unavailable_.empty() && run("stop") == 0; }

 private:
  int run(const std::string& what) {
    const std::string command = "'" + script_ + "' " + what + " '" + dir_ + "' > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::vector<pid_t> server_processes() const {
    std::ifstream root_file(dir_ + "/root");
    std::string root;
    std::getline(root_file, root);
    std::ifstream pid_file(root + "/data/postmaster.pid");
    long long postmaster = 0;
    if (!(pid_file >> postmaster) || postmaster <= 0) return {};
    std::vector<pid_t> pids{static_cast<pid_t>(postmaster)};
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
      std::ifstream stat(entry.path() / "stat");
      std::string line;
      if (!std::getline(stat, line)) continue;
      const auto close = line.rfind(')');
      if (close == std::string::npos) continue;
      std::istringstream rest(line.substr(close + 1));
      std::string state;
      long long parent = 0;
      if (rest >> state >> parent && parent == postmaster) {
        pids.push_back(static_cast<pid_t>(std::stoll(entry.path().filename().string())));
      }
    }
    return pids;
  }
  void signal_server(int signal_number) {
    if (!unavailable_.empty()) return;
    for (pid_t pid : server_processes()) ::kill(pid, signal_number);
  }

  std::string script_;
  std::string dir_;
  std::string unavailable_;
  TestCluster cluster_;
};

}  // namespace pairlab::testing
