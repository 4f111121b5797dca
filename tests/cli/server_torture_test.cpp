// The recording day of the integrity torture test on a shared server study: every station a
// real `pairlab` process with its own login in its own role (scripts/pg-roles.sh), connected
// the libpq way (PGUSER and a password file, never a password on the command line): a
// recorder, a second recorder killed mid-take, three annotators, a trainer writing splits and
// a reader running `info` and `check`. Whatever any of them was told was saved must be on the
// server afterwards, the killed take must keep every frame it reported committed, and the
// study's invariants must hold.
//
// Runs as postgresql.IntegrityTortureOnAServer.* against the ctest fixture's cluster
// (PAIRLAB_TEST_POSTGRESQL=DIR); PAIRLAB_TORTURE_ROUNDS (2) and PAIRLAB_TORTURE_TAKE_SECONDS
// (2) as for the file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "dataset/study.h"
#include "dataset/study_integrity.h"
#include "tests/cli/acknowledged_writes.h"
#include "tests/cli/run_pairlab.h"
#include "tests/cli/server_cluster.h"

namespace pairlab {
namespace {

using test_support::PairlabProcess;
using testing::lost_annotations;
using testing::run_pairlab;
using testing::saved_annotation_in;
using testing::SavedAnnotation;
using testing::ScratchDir;
using testing::torture_setting;

std::string random_password() {
  std::random_device device;
  std::string password;
  for (int i = 0; i < 24; ++i) password += "abcdefghijkmnpqrstuvwxyz23456789"[device() % 32];
  return password;
}

// One station: a login of one role, reaching the study through PGUSER and the password file.
struct Station {
  std::string user;
  std::vector<std::string> environment() const {
    return {"PGUSER=" + user};  // PGPASSFILE is the test's, inherited
  }
};

testing::Run run_as(const Station& station, const std::string& arguments) {
  const std::string command = "env PGUSER=" + station.user + " " +
                              test_support::pairlab_program().string() + " " + arguments + " 2>&1";
  testing::Run run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string trouble_in(const std::string& output) {
  for (const char* word : {"permission denied", "could not", "terminat", "lock timeout", "deadlock",
                           "2nd reference", "is damaged"}) {
    if (output.find(word) != std::string::npos) return word;
  }
  return "";
}

// The study's schema and the stations' logins on the shared cluster, dropped at the end.
class ServerStudy {
 public:
  ServerStudy(const testing::TestCluster& cluster, const std::string& schema)
      : cluster_(cluster), schema_(schema), prefix_("pairlab_" + schema) {}
  ~ServerStudy() {
    std::string sql = "DROP SCHEMA IF EXISTS " + schema_ + " CASCADE;\n";
    for (const auto& user : users_) sql += "DROP ROLE IF EXISTS " + user + ";\n";
    for (const char* role : {"reader", "recorder", "annotator", "trainer"}) {
      sql += "DROP OWNED BY " + prefix_ + "_" + role + ";\nDROP ROLE IF EXISTS " + prefix_ + "_" +
             role + ";\n";
    }
    testing::as_cluster_admin(cluster_, sql);
  }
  const std::string& prefix() const { return prefix_; }
  void add_user(const std::string& user) { users_.push_back(user); }

 private:
  testing::TestCluster cluster_;
  std::string schema_, prefix_;
  std::vector<std::string> users_;
};

TEST(IntegrityTortureOnAServer, EveryAcknowledgedWriteSurvivesStationsWithTheirOwnRoles) {
  std::string skip;
  const auto cluster = testing::test_cluster(skip);
  if (!cluster) GTEST_SKIP() << skip;
  const std::string host = cluster->host, port = cluster->port;
  const std::string schema = "torture_" + std::to_string(::getpid());
  const std::string admin_study = cluster->admin_study(schema);
  // The stations' location names no user: each station's PGUSER says who it is.
  const std::string study_uri = cluster->study(schema);
  const std::string study = "'" + study_uri + "'";  // as the shell gets it

  ScratchDir dir("pairlab-server-torture");
  const int rounds = torture_setting("PAIRLAB_TORTURE_ROUNDS", 2);
  const int take_seconds = torture_setting("PAIRLAB_TORTURE_TAKE_SECONDS", 2);

  // The administrator's password file, plus one line per station written below.
  const std::string pgpass = dir / "pgpass";
  {
    std::ifstream in(cluster->pgpass);
    std::ofstream out(pgpass);
    out << in.rdbuf();
  }
  ::chmod(pgpass.c_str(), 0600);
  ::setenv("PGPASSFILE", pgpass.c_str(), 1);
  ::unsetenv("PGUSER");

  // The study made as a file (simulate builds files) and copied to the server by its owner.
  ServerStudy server(*cluster, schema);
  ASSERT_EQ(run_pairlab("simulate " + dir / "day.pairlab" + " --takes 3 --direct").exit_code, 0);
  const auto copied = run_pairlab("copy " + dir / "day.pairlab" + " '" + admin_study + "'");
  ASSERT_EQ(copied.exit_code, 0) << copied.output;
  const std::string roles = std::string(PAIRLAB_TEST_SOURCE_DIR) + "/scripts/pg-roles.sh '" +
                            admin_study + "' " + server.prefix() + " >/dev/null";
  ASSERT_EQ(std::system(roles.c_str()), 0) << roles;

  std::map<std::string, Station> stations;
  {
    std::string sql;
    std::ofstream out(pgpass, std::ios::app);
    for (const char* role : {"recorder", "annotator", "trainer", "reader"}) {
      const std::string user = std::string(role).substr(0, 4) + "_" + std::to_string(::getpid());
      const std::string password = random_password();
      sql += "CREATE ROLE " + user + " LOGIN PASSWORD '" + password + "' IN ROLE " +
             server.prefix() + "_" + role + ";\n";
      out << host << ":" << port << ":*:" << user << ":" << password << "\n";
      server.add_user(user);
      stations[role] = Station{user};
    }
    ASSERT_TRUE(testing::as_cluster_admin(*cluster, sql))
        << "the stations' logins could not be made";
  }
  const Station& recorder = stations["recorder"];
  const Station& annotator = stations["annotator"];
  const Station& trainer = stations["trainer"];
  const Station& reader = stations["reader"];

  std::vector<std::string> keys;
  {
    Study s = Study::open(admin_study, StudyAccess::ReadOnly);
    for (const auto& t : s.takes()) keys.push_back(t.key);
  }
  ASSERT_EQ(keys.size(), 3u);
  // The roles are real: an annotator's station cannot add takes' people, a reader nothing.
  const auto refused = run_as(annotator, "participants add " + study + " --code X01 --height 1.7");
  EXPECT_NE(refused.exit_code, 0) << refused.output;
  EXPECT_NE(refused.output.find("permission denied"), std::string::npos) << refused.output;
  const auto read_only =
      run_as(reader, "annotate set " + study + " " + keys[0] + " --annotator rea --contact 5");
  EXPECT_NE(read_only.exit_code, 0) << read_only.output;

  std::mutex mutex;
  std::vector<std::string> troubles;
  std::vector<SavedAnnotation> saved;
  std::set<std::string> splits;
  std::map<std::string, int> recorded;      // take key -> frames, as `record` reported them
  std::map<std::string, long long> killed;  // take key -> frames it reported committed
  const std::regex take_line(R"(^take \d+ (\S+): complete, (\d+) frames)");
  const std::regex split_line(R"(^split (\S+): \d+ train)");
  const std::regex recording_line(R"(^recording take \d+ (\S+) from)");
  const std::regex committed_line(R"(^committed (\d+))");

  for (int round = 0; round < rounds; ++round) {
    std::atomic<bool> recording{true};
    std::thread recording_station([&] {
      const auto run = run_as(
          recorder, "record " + study + " --cell " + std::to_string(10 + round) + " --duration " +
                        std::to_string(take_seconds) + " --virtual 'speed=1&depth=off'");
      std::lock_guard lock(mutex);
      std::smatch m;
      std::istringstream lines(run.output);
      for (std::string line; std::getline(lines, line);) {
        if (std::regex_search(line, m, take_line)) recorded[m[1]] = std::stoi(m[2]);
      }
      if (run.exit_code != 0 || !trouble_in(run.output).empty()) {
        troubles.push_back("record: " + run.output);
      }
      recording = false;
    });
    // A second recording PC that dies mid-take (power cut): SIGKILL after its first commits.
    std::thread killed_station([&] {
      PairlabProcess process({"record", study_uri, "--cell", std::to_string(20 + round),
                              "--duration", "600", "--virtual", "speed=1&depth=off"},
                             PairlabProcess::Stream::Both, recorder.environment());
      std::string key, line;
      long long committed = 0;
      std::smatch m;
      while (committed < 20 && process.read_line(line)) {
        if (std::regex_search(line, m, recording_line)) key = m[1];
        if (std::regex_search(line, m, committed_line)) committed = std::stoll(m[1]);
      }
      process.send(SIGKILL);
      process.wait();
      std::lock_guard lock(mutex);
      if (key.empty() || committed < 20) {
        troubles.push_back("the killed recorder never committed: " + line);
      } else {
        killed[key] = committed;
      }
    });
    std::vector<std::thread> others;
    for (int a = 0; a < 3; ++a) {
      others.emplace_back([&, a] {
        const std::string name = "ann" + std::to_string(a);
        for (int i = 0; recording || i < 2; ++i) {
          const std::string& take = keys[(a + i) % keys.size()];
          const int contact = 10 + (round * 7 + i * 3 + a) % 50;
          const auto run =
              run_as(annotator, "annotate set " + study + " " + take + " --annotator " + name +
                                    " --contact " + std::to_string(contact));
          std::lock_guard lock(mutex);
          const auto acknowledged = saved_annotation_in(run.output);
          if (run.exit_code == 0 && acknowledged) {
            saved.push_back(*acknowledged);
          } else {
            troubles.push_back("annotate set: " + run.output);
          }
        }
      });
    }
    others.emplace_back([&] {
      for (int i = 0; recording || i < 1; ++i) {
        const std::string name = "r" + std::to_string(round) + "-" + std::to_string(i);
        const auto run =
            run_as(trainer, "split " + study + " --name " + name + " --seed " + std::to_string(i));
        std::lock_guard lock(mutex);
        std::smatch m;
        if (run.exit_code == 0 && std::regex_search(run.output, m, split_line)) {
          splits.insert(m[1]);
        } else {
          troubles.push_back("split: " + run.output);
        }
      }
    });
    others.emplace_back([&] {
      for (int i = 0; recording || i < 1; ++i) {
        for (const char* command : {"info ", "check "}) {
          const auto run = run_as(reader, command + study);
          std::lock_guard lock(mutex);
          if (run.exit_code != 0 || !trouble_in(run.output).empty()) {
            troubles.push_back(command + run.output);
          }
        }
      }
    });
    recording_station.join();
    killed_station.join();
    for (auto& t : others) t.join();
    ASSERT_TRUE(troubles.empty()) << "round " << round << ": " << troubles.front();
  }

  const StudyCheck check = check_study(admin_study);
  EXPECT_TRUE(check.ok()) << check.invariants.front();
  Study s = Study::open(admin_study, StudyAccess::ReadOnly);
  ASSERT_EQ(static_cast<int>(recorded.size()), rounds) << "a take was not reported complete";
  for (const auto& [key, frames] : recorded) {
    const auto take = s.find_take(key);
    ASSERT_TRUE(take) << "take " << key << " was reported complete and is gone";
    EXPECT_EQ(take->status, TakeStatus::Complete) << key;
    EXPECT_EQ(take->frame_count, frames) << key;
    EXPECT_EQ(static_cast<int>(s.frames(take->id).size()), frames) << key;
  }
  ASSERT_EQ(static_cast<int>(killed.size()), rounds);
  for (const auto& [key, committed] : killed) {
    const auto take = s.find_take(key);
    ASSERT_TRUE(take) << "the killed recorder's take " << key << " is gone";
    EXPECT_EQ(take->status, TakeStatus::Interrupted) << key;
    EXPECT_GE(static_cast<long long>(s.frames(take->id).size()), committed)
        << "take " << key << " lost frames its recorder reported committed";
  }
  std::set<std::string> stored_splits;
  for (const auto& split : s.splits()) stored_splits.insert(split.name);
  for (const auto& name : splits) EXPECT_TRUE(stored_splits.count(name)) << "split " << name;
  ASSERT_FALSE(saved.empty());
  const int lost = lost_annotations(s, keys, saved);
  std::printf(
      "server torture: %d rounds, %zu takes recorded and %zu killed, %zu annotation versions "
      "and %zu splits acknowledged, %d lost, invariants %s\n",
      rounds, recorded.size(), killed.size(), saved.size(), splits.size(), lost,
      check.ok() ? "ok" : "BROKEN");
}

}  // namespace
}  // namespace pairlab
