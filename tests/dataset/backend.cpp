#include "backend.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>

#include "dataset/study_copy.h"

namespace pairlab::testing {
namespace {

// One salt per test process, drawn before any fork, so schemas of earlier runs on a reused
// server never collide with this run's.
const std::string kSalt = [] {
  std::ostringstream out;
  out << std::hex << std::random_device{}();
  return out.str();
}();

struct Server {
  std::string uri;
  std::string unavailable;  // why every test is skipped; empty when the server is there
  std::filesystem::path own_cluster;
};

std::string read_env(const std::filesystem::path& dir, std::string& unavailable) {
  std::ifstream in(dir / "env");
  if (!in) throw std::runtime_error("no " + (dir / "env").string() + ": is the cluster started?");
  std::string line, uri;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "PAIRLAB_TEST_PG_URI") uri = value;
    if (key == "PGPASSFILE") ::setenv("PGPASSFILE", value.c_str(), 1);
    if (key == "PAIRLAB_TEST_PG_UNAVAILABLE")
      unavailable = value + ": the server backend was not tested";
  }
  if (uri.empty() && unavailable.empty())
    throw std::runtime_error((dir / "env").string() + " names no server");
  return uri;
}

std::string script() {
  return std::string(PAIRLAB_TEST_SOURCE_DIR) + "/scripts/pg-cluster.sh";
}

Server& server() {
  static Server s = [] {
    Server out;
    if (const char* uri = std::getenv("PAIRLAB_TEST_PG_URI"); uri && *uri) {
      out.uri = uri;
      return out;
    }
    const std::string mode = std::getenv("PAIRLAB_TEST_POSTGRESQL");
    if (mode != "start") {
      out.uri = read_env(mode, out.unavailable);
      return out;
    }
    if (std::system(("'" + script() + "' bindir > /dev/null 2>&1").c_str()) != 0) {
      out.unavailable =
          "the PostgreSQL server programs are not installed (scripts/install-deps.sh installs "
          "them): the server backend was not tested";
      return out;
    }
    out.own_cluster = std::filesystem::temp_directory_path() /
                      ("pairlab_pg_" + std::to_string(::getpid()) + "_" + kSalt);
    const std::string command =
        "'" + script() + "' start '" + out.own_cluster.string() + "' > /dev/null";
    const int status = std::system(command.c_str());
    if (status != 0) {
      throw std::runtime_error("scripts/pg-cluster.sh could not start a cluster (status " +
                               std::to_string(WEXITSTATUS(status)) + ")");
    }
    out.uri = read_env(out.own_cluster, out.unavailable);
    // Kept apart from `out`: exit handlers run after static objects are destroyed.
    static const pid_t owner = ::getpid();
    static const std::string* stop =
        new std::string("'" + script() + "' stop '" + out.own_cluster.string() + "'");
    std::atexit([] {
      // Forked children leave through _exit; a stray exit() of one must not stop the server.
      if (owner != ::getpid()) return;
      [[maybe_unused]] const int ignored = std::system(stop->c_str());
    });
    return out;
  }();
  return s;
}

class ServerEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (!on_server()) return;
    if (!server().unavailable.empty()) GTEST_SKIP() << server().unavailable;
    std::cout << "dataset suite on the PostgreSQL server " << server().uri << "\n";
  }
};

[[maybe_unused]] ::testing::Environment* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new ServerEnvironment);

}  // namespace

bool on_server() {
  const char* mode = std::getenv("PAIRLAB_TEST_POSTGRESQL");
  const char* uri = std::getenv("PAIRLAB_TEST_PG_URI");
  return (mode && *mode) || (uri && *uri);
}

std::filesystem::path study_at(const std::filesystem::path& path) {
  if (!on_server()) return path;
  const std::string& uri = server().uri;
  std::ostringstream schema;
  schema << "s_" << kSalt << "_" << std::hex
         << std::hash<std::string>{}(std::filesystem::absolute(path).lexically_normal().string());
  return uri + (uri.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3D" +
         schema.str();
}

std::string study_state(const std::filesystem::path& path) {
  if (!on_server()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("no study file " + path.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  std::string rows;
  for (const auto& row : study_rows(study_at(path).string())) rows += row + "\n";
  return rows;
}

}  // namespace pairlab::testing
