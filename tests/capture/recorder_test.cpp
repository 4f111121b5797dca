#include "capture/recorder.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "capture/body_tracker.h"
#include "session_fixture.h"

namespace pairlab::capture {
namespace {

using namespace std::chrono_literals;
using testing::StudyFixture;

Frame frame_at(int device_index, const Layout& layout = kinect_v2_layout()) {
  Frame f;
  f.index = 1000 + device_index;  // the recorder renumbers
  f.time_s = 5.0 + device_index / 30.0;
  f.host_time_us = host_now_us();
  f.a = Pose(layout.joint_count());
  f.b = Pose(layout.joint_count());
  f.a.position.col(0) =
      Eigen::Vector3f(0.4f, 0.9f, 3.0f + 0.001f * static_cast<float>(device_index));
  f.a.state[0] = JointState::Tracked;
  return f;
}

TEST(Recorder, FinishedTakeIsCompleteWithEveryFrameRenumbered) {
  StudyFixture fx;
  Id take_id = 0;
  {
    Recorder recorder(fx.path, fx.take("t1"));
    take_id = recorder.take_id();
    EXPECT_EQ(Study::open(fx.path).take(take_id).status, TakeStatus::Recording);
    for (int i = 0; i < 100; ++i) recorder.push(frame_at(i));
    EXPECT_EQ(recorder.finish(), TakeStatus::Complete);
    const auto stats = recorder.stats();
    EXPECT_EQ(stats.received, 100);
    EXPECT_EQ(stats.committed, 100);
    EXPECT_EQ(stats.dropped, 0);
    EXPECT_GE(stats.transactions, 100 / recorder.max_batch_frames());
    EXPECT_GT(stats.p99_latency_ms, 0.0);
  }
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.take(take_id).status, TakeStatus::Complete);
  const auto frames = study.frames(take_id);
  ASSERT_EQ(frames.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(frames[i].index, i);
    EXPECT_NEAR(frames[i].time_s, i / 30.0, 1e-9);
    EXPECT_NEAR(frames[i].a.position(2, 0), 3.0f + 0.001f * static_cast<float>(i), 1e-6);
  }
}

TEST(Recorder, NoTransactionHoldsMoreThanAQuarterSecondOfFrames) {
  StudyFixture fx;
  std::mutex mutex;
  std::vector<long long> commits;
  RecorderOptions options;
  options.on_commit = [&](const RecorderStats& stats) {
    std::lock_guard lock(mutex);
    commits.push_back(stats.committed);
  };
  Recorder recorder(fx.path, fx.take("t1"), options);
  EXPECT_EQ(recorder.max_batch_frames(), 8);                 // ceil(30 fps x 0.25 s)
  for (int i = 0; i < 300; ++i) recorder.push(frame_at(i));  // far faster than 30 fps
  recorder.finish();
  std::lock_guard lock(mutex);
  ASSERT_FALSE(commits.empty());
  long long before = 0;
  for (long long committed : commits) {
    EXPECT_LE(committed - before, 8);
    before = committed;
  }
  EXPECT_EQ(before, 300);
}

TEST(Recorder, SensorThreadNeverWaitsForALockedStudyAndDropsAreCounted) {
  StudyFixture fx;
  RecorderOptions options;
  options.queue_frames = 10;
  Recorder recorder(fx.path, fx.take("t1"), options);
  Study other = Study::open(fx.path);
  std::atomic<long long> longest_push_us{0};
  // Another connection holds the write lock while 60 frames arrive.
  other.transaction([&] {
    for (int i = 0; i < 60; ++i) {
      const long long before = host_now_us();
      recorder.push(frame_at(i));
      longest_push_us = std::max(longest_push_us.load(), host_now_us() - before);
      std::this_thread::sleep_for(2ms);
    }
  });
  EXPECT_EQ(recorder.finish(), TakeStatus::Complete);
  const auto stats = recorder.stats();
  EXPECT_EQ(stats.received, 60);
  EXPECT_GE(stats.dropped, 40);  // at most the queue plus one batch got through the lock
  EXPECT_EQ(stats.committed + stats.dropped, 60);
  EXPECT_EQ(Study::open(fx.path).frame_count(recorder.take_id()), stats.committed);
  EXPECT_LT(longest_push_us.load(), 50000) << "push() waited for the disk";
}

TEST(Recorder, InterruptedTakeKeepsItsCommittedFrames) {
  StudyFixture fx;
  Recorder recorder(fx.path, fx.take("t1"));
  for (int i = 0; i < 20; ++i) recorder.push(frame_at(i));
  EXPECT_EQ(recorder.interrupt("device lost"), TakeStatus::Interrupted);
  EXPECT_EQ(recorder.interrupt_reason(), "device lost");
  recorder.push(frame_at(20));  // after the end: dropped, counted
  EXPECT_EQ(recorder.stats().dropped, 1);
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.take(recorder.take_id()).status, TakeStatus::Interrupted);
  EXPECT_EQ(study.frame_count(recorder.take_id()), 20);
}

TEST(Recorder, RecorderDestroyedWithoutFinishLeavesAnInterruptedTake) {
  StudyFixture fx;
  Id id = 0;
  {
    Recorder recorder(fx.path, fx.take("t1"));
    id = recorder.take_id();
    for (int i = 0; i < 5; ++i) recorder.push(frame_at(i));
  }
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.take(id).status, TakeStatus::Interrupted);
  EXPECT_EQ(study.frame_count(id), 5);
}

TEST(Recorder, WriteErrorInterruptsTheTakeAndFinishSaysWhy) {
  StudyFixture fx;
  Recorder recorder(fx.path, fx.take("t1", "kinect_v2"));
  recorder.push(frame_at(0));
  recorder.push(frame_at(1, nite2_layout()));  // 15 joints into a 25-joint take
  try {
    recorder.finish();
    FAIL() << "expected RecorderError";
  } catch (const RecorderError& e) {
    EXPECT_NE(std::string(e.what()).find("take " + std::to_string(recorder.take_id())),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(recorder.error());
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.take(recorder.take_id()).status, TakeStatus::Interrupted);
}

TEST(Recorder, DuplicateTakeKeyIsRefusedBeforeAnythingStarts) {
  StudyFixture fx;
  {
    Recorder first(fx.path, fx.take("same"));
    first.finish();
  }
  EXPECT_THROW(Recorder second(fx.path, fx.take("same")), StudyError);
  EXPECT_EQ(Study::open(fx.path).takes().size(), 1u);
}

}  // namespace
}  // namespace pairlab::capture
