// A take recorded into a study on a PostgreSQL server whose server goes away mid-take. Runs in
// the capture suite's server run (tests/capture/CMakeLists.txt) with a cluster of its own, since
// it stops the server under every other client.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "capture/body_tracker.h"
#include "capture/recorder.h"
#include "dataset/timeouts.h"
#include "session_fixture.h"

namespace pairlab::capture {
namespace {

using namespace std::chrono_literals;

// A private cluster (scripts/pg-cluster.sh), halted and resumed as the test says.
class Cluster {
 public:
  Cluster() {
    std::random_device random;
    dir_ = std::filesystem::temp_directory_path() /
           ("pairlab-outage-" + std::to_string(random()) + std::to_string(random()));
    const int status = run("start");
    if (status == 3) {
      unavailable_ = "the PostgreSQL server programs are not installed";
      return;
    }
    if (status != 0) throw std::runtime_error("scripts/pg-cluster.sh could not start a cluster");
    std::ifstream in(dir_ / "env");
    std::string line;
    while (std::getline(in, line)) {
      const auto eq = line.find('=');
      if (eq == std::string::npos) continue;
      if (line.substr(0, eq) == "PAIRLAB_TEST_PG_URI") uri_ = line.substr(eq + 1);
      if (line.substr(0, eq) == "PGPASSFILE") ::setenv("PGPASSFILE", line.c_str() + eq + 1, 1);
    }
  }
  ~Cluster() { run("stop"); }
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  const std::string& unavailable() const { return unavailable_; }
  std::filesystem::path study(const std::string& schema) const {
    return uri_ + "?options=-csearch_path%3D" + schema;
  }
  void halt() { ASSERT_EQ(run("halt"), 0); }
  void resume() { ASSERT_EQ(run("resume"), 0); }

 private:
  int run(const std::string& what) {
    const std::string command = "'" PAIRLAB_TEST_SOURCE_DIR "/scripts/pg-cluster.sh' " + what +
                                " '" + dir_.string() + "' > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::filesystem::path dir_;
  std::string uri_;
  std::string unavailable_;
};

Frame frame_now(int n, const Layout& layout = kinect_v2_layout()) {
  Frame f;
  f.index = n;
  f.time_s = n / 30.0;
  f.host_time_us = host_now_us();
  f.a = Pose(layout.joint_count());
  f.b = Pose(layout.joint_count());
  f.a.position.col(0) = Eigen::Vector3f(0.4f, 0.9f, 3.0f + 0.001f * static_cast<float>(n));
  f.a.state[0] = JointState::Tracked;
  return f;
}

// The sensor: frames at 30 fps until stopped, whatever the recorder does with them.
class Sensor {
 public:
  explicit Sensor(Recorder& recorder)
      : thread_([this, &recorder] {
          for (int n = 0; !stop_.load(); ++n) {
            recorder.push(frame_now(n));
            std::this_thread::sleep_for(33ms);
          }
        }) {}
  ~Sensor() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

template <typename Condition>
bool wait_for(Condition condition, std::chrono::milliseconds timeout = 20000ms) {
  const auto deadline = std::chrono::steady_clock::now() + scaled(timeout);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

TEST(RecorderOnAServer, ATakeWhoseServerWentAwayKeepsEveryFrameItShowedAsRecorded) {
  const char* server_run = std::getenv("PAIRLAB_TEST_POSTGRESQL");
  if (!server_run || !*server_run) GTEST_SKIP() << "runs in the server run (ctest -R postgresql)";
  Cluster cluster;
  if (!cluster.unavailable().empty()) GTEST_SKIP() << cluster.unavailable();
  testing::StudyFixture fx(3, cluster.study("outage"));

  long long shown = 0;
  Id take_id = 0;
  std::string reason;
  {
    Recorder recorder(fx.path, fx.take("t1"));
    take_id = recorder.take_id();
    {
      Sensor sensor(recorder);
      ASSERT_TRUE(wait_for([&] { return recorder.stats().committed >= 30; }));
      cluster.halt();
      // Frames keep arriving while the server is gone.
      ASSERT_TRUE(wait_for([&] { return recorder.error().has_value(); }))
          << "the recorder never noticed the server was gone";
      std::this_thread::sleep_for(500ms);
      shown = recorder.stats().committed;
    }
    // finish() returns while the server is still down, saying what went wrong.
    try {
      recorder.finish();
      ADD_FAILURE() << "a take whose server went away finished as complete";
    } catch (const RecorderError& e) {
      reason = e.what();
    }
    EXPECT_EQ(recorder.stats().committed, shown) << "frames counted with no server to take them";
    std::cout << "finish() said: " << reason << "\n";
    EXPECT_NE(reason.find("take " + std::to_string(take_id)), std::string::npos) << reason;
    EXPECT_NE(reason.find("lost the connection to the server"), std::string::npos) << reason;
    EXPECT_EQ(reason.find('\n'), std::string::npos) << "not one line: " << reason;

    // Back again: the take ends `interrupted` for every station while the recorder still
    // lives (its station may hold it a while), nobody else having to look for it.
    cluster.resume();
    EXPECT_TRUE(wait_for([&] {
      return Study::open(fx.path).take(take_id).status == TakeStatus::Interrupted;
    })) << "the take stayed `recording` after the server came back";
  }
  Study study = Study::open(fx.path);
  EXPECT_TRUE(study.mark_stale_recordings_interrupted().empty());
  EXPECT_EQ(study.take(take_id).status, TakeStatus::Interrupted);
  const auto frames = study.frames(take_id);
  ASSERT_GE(static_cast<long long>(frames.size()), shown);
  for (long long i = 0; i < shown; ++i) EXPECT_EQ(frames[static_cast<std::size_t>(i)].index, i);

  // The next take records as usual now that the server is back.
  Recorder next(fx.path, fx.take("t2"));
  for (int n = 0; n < 30; ++n) next.push(frame_now(n));
  EXPECT_EQ(next.finish(), TakeStatus::Complete);
  EXPECT_EQ(study.frames(next.take_id()).size(), 30u);

  // A recorder gone while the server is still away (its station closed, its process ended)
  // leaves the take `recording`; the next station to look once the server is back ends it.
  Id gone_id = 0;
  long long gone_shown = 0;
  {
    Recorder gone(fx.path, fx.take("t3"));
    gone_id = gone.take_id();
    Sensor sensor(gone);
    ASSERT_TRUE(wait_for([&] { return gone.stats().committed >= 30; }));
    cluster.halt();
    ASSERT_TRUE(wait_for([&] { return gone.error().has_value(); }));
    gone_shown = gone.stats().committed;
  }
  cluster.resume();
  Study later = Study::open(fx.path);
  EXPECT_EQ(later.mark_stale_recordings_interrupted(), std::vector<Id>{gone_id});
  EXPECT_EQ(later.take(gone_id).status, TakeStatus::Interrupted);
  EXPECT_GE(static_cast<long long>(later.frames(gone_id).size()), gone_shown);
}

}  // namespace
}  // namespace pairlab::capture
