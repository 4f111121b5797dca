// A PostgreSQL server frozen (SIGSTOP of the postmaster and every backend) for longer than the
// statement deadline, while a recorder records and an annotator saves: on loopback the kernel
// keeps ACKing, so only PairLab's own deadline (kServerReplyTimeout) ends the waits. Each
// program returns while the server is still frozen, with one line naming the server and what
// was not acknowledged; once the server runs again nothing acknowledged is missing, nothing
// refused is there, and the next commands work. A cluster of the test's own: freezing the
// fixture's would stall every other server test.
//
// Runs as postgresql.FrozenServer.* (the fixture tells whether the server programs exist).
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <regex>
#include <string>
#include <thread>

#include "dataset/timeouts.h"
#include "tests/cli/run_pairlab.h"
#include "tests/cli/server_cluster.h"

namespace pairlab {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using test_support::PairlabProcess;
using testing::cluster_admin_query;
using testing::PrivateCluster;
using testing::run_pairlab;

// A pairlab process whose output is read on a thread of its own, noting when it ended.
class Program {
 public:
  explicit Program(const std::vector<std::string>& arguments)
      : process_(arguments, PairlabProcess::Stream::Both), reader_([this] {
          std::string line;
          while (process_.read_line(line)) {
            std::lock_guard lock(mutex_);
            output_ += line + "\n";
          }
          std::lock_guard lock(mutex_);
          ended_ = Clock::now();
        }) {}
  ~Program() {
    if (reader_.joinable()) {
      process_.send(SIGKILL);
      reader_.join();
    }
  }
  std::string output() const {
    std::lock_guard lock(mutex_);
    return output_;
  }
  std::optional<Clock::time_point> ended() const {
    std::lock_guard lock(mutex_);
    return ended_;
  }
  // Waits for the end; the exit code.
  int exit_code() {
    if (reader_.joinable()) reader_.join();
    const int status = process_.wait();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  PairlabProcess process_;
  mutable std::mutex mutex_;
  std::string output_;
  std::optional<Clock::time_point> ended_;
  std::thread reader_;
};

template <typename Condition>
bool wait_until(Condition condition, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + scaled(timeout);
  while (!condition()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

long long last_committed(const std::string& output) {
  long long n = 0;
  const std::regex committed(R"(committed (\d+))");
  for (auto it = std::sregex_iterator(output.begin(), output.end(), committed);
       it != std::sregex_iterator(); ++it) {
    n = std::stoll((*it)[1]);
  }
  return n;
}

TEST(FrozenServer, EveryCommandReturnsWithinTheDeadlineAndKeepsWhatItAcknowledged) {
  const char* server_run = std::getenv("PAIRLAB_TEST_POSTGRESQL");
  if (!server_run || !*server_run) GTEST_SKIP() << "runs in the server run (ctest -R postgresql)";
  PrivateCluster server(PAIRLAB_TEST_SOURCE_DIR "/scripts/pg-cluster.sh");
  if (!server.unavailable().empty()) GTEST_SKIP() << server.unavailable();
  const auto& cluster = server.cluster();
  ::setenv("PGPASSFILE", cluster.pgpass.c_str(), 1);
  const std::string schema = "frozen";
  const std::string study = "'" + cluster.admin_study(schema) + "'";
  const std::string server_name = cluster.host + ":" + cluster.port;

  ASSERT_EQ(run_pairlab("init " + study).exit_code, 0);
  ASSERT_EQ(run_pairlab("participants add " + study + " --code P01 --height 1.7").exit_code, 0);
  ASSERT_EQ(run_pairlab("participants add " + study + " --code P02 --height 1.6").exit_code, 0);
  ASSERT_EQ(run_pairlab("plan " + study).exit_code, 0);
  const auto first = run_pairlab("record " + study + " --cell 1 --duration 1");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  for (int contact : {10, 11, 12}) {
    const auto saved = run_pairlab("annotate set " + study + " 1 --annotator ana --contact " +
                                   std::to_string(contact));
    ASSERT_EQ(saved.exit_code, 0) << saved.output;
  }

  // A recorder mid-take, and an annotator queued behind a writer holding the study's lock
  // (a psql session of the administrator), so both are inside a statement when it freezes.
  Program recorder({"record", cluster.admin_study(schema), "--cell", "2", "--duration", "60"});
  ASSERT_TRUE(wait_until([&] { return last_committed(recorder.output()) >= 30; }, 20000ms))
      << recorder.output();
  const std::string holder_command =
      "PGPASSFILE='" + cluster.pgpass + "' psql '" + cluster.admin_uri + "' -Xq >/dev/null 2>&1";
  FILE* holder = ::popen(holder_command.c_str(), "w");
  ASSERT_NE(holder, nullptr);
  std::fputs(
      ("BEGIN; SELECT pg_advisory_xact_lock(1347174722, hashtext('" + schema + "'));\n").c_str(),
      holder);
  std::fflush(holder);
  Program annotator({"annotate", "set", cluster.admin_study(schema), "1", "--annotator", "ana",
                     "--contact", "13"});
  ASSERT_TRUE(wait_until(
      [&] {
        return cluster_admin_query(cluster,
                                   "SELECT count(*) FROM pg_stat_activity WHERE wait_event_type "
                                   "= 'Lock' AND query LIKE '%pg_advisory_xact_lock%'") == "2";
      },
      20000ms))
      << "the recorder and the annotator never queued on the study's lock";

  server.freeze();
  const auto frozen_at = Clock::now();
  // A command started while the server is frozen: it cannot even connect.
  Program reader({"info", cluster.admin_study(schema)});
  const auto deadline = scaled(kServerReplyTimeout);
  const auto thaw_at = frozen_at + deadline + scaled(10s);
  const bool all_ended =
      wait_until([&] { return recorder.ended() && annotator.ended() && reader.ended(); },
                 std::chrono::duration_cast<std::chrono::milliseconds>(thaw_at - Clock::now()));
  server.thaw();
  std::fputs("COMMIT;\n", holder);
  ::pclose(holder);
  EXPECT_TRUE(all_ended)
      << "still waiting on the frozen server after "
      << std::chrono::duration_cast<std::chrono::seconds>(thaw_at - frozen_at).count()
      << " s: recorder " << recorder.ended().has_value() << ", annotator "
      << annotator.ended().has_value() << ", reader " << reader.ended().has_value();

  std::cout << annotator.output() << recorder.output().substr(recorder.output().rfind("take "))
            << reader.output();
  const std::string annotated = annotator.output();
  EXPECT_EQ(annotator.exit_code(), 4) << annotated;  // the server failed, not the input
  EXPECT_NE(annotated.find("the server " + server_name), std::string::npos) << annotated;
  EXPECT_NE(annotated.find("not acknowledged"), std::string::npos) << annotated;
  EXPECT_EQ(testing::lines(annotated), 1) << annotated;

  const std::string recorded = recorder.output();
  EXPECT_EQ(recorder.exit_code(), 4) << recorded;  // the server failed, not the input
  const long long acknowledged = last_committed(recorded);
  EXPECT_NE(recorded.find("interrupted after " + std::to_string(acknowledged) + " saved frames"),
            std::string::npos)
      << recorded;
  EXPECT_NE(recorded.find("the server " + server_name), std::string::npos) << recorded;
  EXPECT_EQ(recorded.find("did not take the last"), std::string::npos) << recorded;

  const std::string read = reader.output();
  EXPECT_EQ(reader.exit_code(), 4) << read;
  EXPECT_NE(read.find(cluster.port), std::string::npos) << read;

  // The server runs again: what was acknowledged is there, what was refused is not.
  const auto history = run_pairlab("annotate history " + study + " 1");
  ASSERT_EQ(history.exit_code, 0) << history.output;
  // A contact appears in the history as the value it was set to ("-> 12"); a bare number would
  // also match a time stamp's seconds.
  for (const char* contact : {"10", "11", "12"}) {
    EXPECT_TRUE(std::regex_search(history.output, std::regex(std::string("-> ") + contact + "\\b")))
        << "acknowledged contact " << contact << " is gone:\n"
        << history.output;
  }
  EXPECT_FALSE(std::regex_search(history.output, std::regex("-> 13\\b")))
      << "a refused annotation was saved:\n"
      << history.output;
  const std::string stored =
      cluster_admin_query(cluster, "SELECT frame_count FROM " + schema + ".take WHERE id = 2");
  EXPECT_EQ(stored, std::to_string(acknowledged)) << "the frames the recorder called saved";
  // Its recorder is gone, so every reader sees the take ended (dataset/recording_owner.h).
  const auto info = run_pairlab("info " + study);
  EXPECT_NE(info.output.find("interrupted 1"), std::string::npos) << info.output;

  const auto again = run_pairlab("annotate set " + study + " 1 --annotator ana --contact 14");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  const auto next = run_pairlab("record " + study + " --cell 3 --duration 1");
  EXPECT_EQ(next.exit_code, 0) << next.output;
}

}  // namespace
}  // namespace pairlab
