// `pairlab record` killed with SIGKILL mid-take: the study file stays intact, the take becomes
// `interrupted` on reopening, and every frame the child reported committed is there.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "dataset/study.h"
#include "dataset/study_integrity.h"
#include "session_fixture.h"
#include "tests/support/pairlab_process.h"

namespace pairlab::capture {
namespace {

using testing::StudyFixture;

long long committed_in(const std::string& line) {
  return line.rfind("committed ", 0) == 0 ? std::stoll(line.substr(10)) : -1;
}

TEST(RecorderCrash, RecorderKeepsFramesAfterCrash) {
  StudyFixture fx(1);
  test_support::PairlabProcess child(
      {"record", fx.path.string(), "--cell", std::to_string(fx.cells[0]), "--duration", "0",
       "--virtual", "speed=1&depth=off"},
      test_support::PairlabProcess::Stream::Stdout);
  ASSERT_TRUE(child.started());

  // Real time, 30 fps: kill it a little over a second into the take, mid-stream.
  std::string line;
  long long last_committed = 0;
  bool killed = false;
  while (child.read_line(line)) {
    const long long committed = committed_in(line);
    if (committed > last_committed) last_committed = committed;
    if (!killed && last_committed >= 40) {
      child.send(SIGKILL);
      killed = true;
    }
  }
  const int status = child.wait();
  ASSERT_TRUE(killed) << "the child ended before it could be killed; last line: " << line;
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  EXPECT_TRUE(study_integrity_problems(fx.path).empty());
  Study study = Study::open(fx.path);
  const auto marked = study.mark_stale_recordings_interrupted();
  ASSERT_EQ(marked.size(), 1u);
  const Take take = study.take(marked[0]);
  EXPECT_EQ(take.status, TakeStatus::Interrupted);
  const int stored = study.frame_count(take.id);
  // Every frame reported committed is there; at most one transaction (0.25 s, 8 frames at
  // 30 fps) more may have committed between the last report and the kill.
  EXPECT_GE(stored, last_committed);
  EXPECT_LE(stored, last_committed + 8);
  const auto frames = study.frames(take.id);
  ASSERT_EQ(static_cast<int>(frames.size()), stored);
  for (int i = 0; i < stored; ++i) ASSERT_EQ(frames[i].index, i);
}

TEST(RecorderCrash, RecordOfAnUnknownCellFailsNamingIt) {
  StudyFixture fx(1);
  const auto run =
      test_support::run_pairlab("record " + fx.path.string() + " --cell 999 --duration 1");
  const std::string& output = run.output;
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(output.find("--cell 999"), std::string::npos) << output;
  EXPECT_EQ(Study::open(fx.path).takes().size(), 0u);
}

TEST(RecorderCrash, RecordCompletesATakeOfTheCellsCondition) {
  StudyFixture fx(1);
  const auto run = test_support::run_pairlab("record " + fx.path.string() + " --cell " +
                                             std::to_string(fx.cells[0]) +
                                             " --duration 1 --virtual 'speed=0&depth=off'");
  const std::string& output = run.output;
  EXPECT_EQ(run.exit_code, 0) << output;
  Study study = Study::open(fx.path);
  const auto takes = study.takes_of_cell(fx.cells[0]);
  ASSERT_EQ(takes.size(), 1u);
  EXPECT_EQ(takes[0].status, TakeStatus::Complete);
  EXPECT_EQ(takes[0].frame_count, 30);  // 1 s of device time at 30 fps
  EXPECT_EQ(
      takes[0].key,
      "P01-P02-" + study.condition(study.plan_cell(fx.cells[0]).condition_id).code() + "-r1-t1");
  EXPECT_NE(output.find("complete, 30 frames, 0 dropped"), std::string::npos) << output;
}

}  // namespace
}  // namespace pairlab::capture
