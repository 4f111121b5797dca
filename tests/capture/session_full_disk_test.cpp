// A recording session meets a full disk mid-take (the fault VFS, switched on by the test while
// `pairlab session` records): the operator reads in the review that the take was interrupted
// and why, the take keeps exactly the frames the review counts, and once space returns the
// retake records and is accepted. Driven by the session's own output, not by the clock.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "dataset/study.h"
#include "dataset/study_integrity.h"
#include "session_fixture.h"
#include "session_keys.h"
#include "tests/fault_vfs/fault_vfs.h"
#include "tests/support/pairlab_process.h"

namespace pairlab::capture {
namespace {

using test_support::PairlabProcess;
using testing::read_until;
using testing::start_take;
using testing::StudyFixture;

TEST(SessionFullDisk, TheReviewSaysTheDiskIsFullAndTheRetakeRecordsOnceSpaceReturns) {
  StudyFixture fx(2);  // a second cell, so accepting moves on instead of ending the session
  const auto full = fx.dir / "disk-full";
  PairlabProcess child(
      {"session", fx.path.string(), "--pairing", std::to_string(fx.pairing), "--uri",
       "pairlab-virtual://kinect/0?seed=4&depth=off", "--countdown", "0.2", "--duration", "4"},
      PairlabProcess::Stream::Both, fault_vfs::environment("full-while:" + full.string()),
      /*input=*/true);
  ASSERT_TRUE(child.started());
  std::string output;
  // Pre-flight may need a moment to see both persons: start is repeated until it takes.
  ASSERT_TRUE(read_until(child, "[preparing]", output)) << output;
  ASSERT_TRUE(start_take(child, output)) << output;
  // Some frames in (the review must count them), then the disk fills while the take goes on.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  std::ofstream(full).put('x');

  std::string take_line;
  if (!read_until(child, "[review]", output)) {
    const int status = child.wait();
    FAIL() << "the session ended without a review (" << (WIFSIGNALED(status) ? "signal " : "exit ")
           << (WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status)) << "):\n"
           << output;
  }
  ASSERT_TRUE(read_until(child, ": interrupted, ", output, &take_line)) << output;
  std::string warning;
  ASSERT_TRUE(read_until(child, "warning: take interrupted", output, &warning)) << output;
  EXPECT_NE(warning.find("database or disk is full"), std::string::npos) << output;

  std::filesystem::remove(full);  // space returns
  child.write_line("r");
  ASSERT_TRUE(read_until(child, "retake", output)) << output;
  ASSERT_TRUE(start_take(child, output)) << output;
  ASSERT_TRUE(read_until(child, "[review]", output)) << output;
  ASSERT_TRUE(read_until(child, ": complete, ", output)) << output;
  child.write_line("a");
  ASSERT_TRUE(read_until(child, "accepted take", output)) << output;
  {
    // While the session still runs (its writer alive), every reader already sees the failed
    // take as interrupted: the session wrote it once space returned.
    const Study reader = Study::open(fx.path, StudyAccess::ReadOnly);
    const auto takes = reader.takes_of_cell(fx.cells[0]);
    ASSERT_EQ(takes.size(), 2u) << output;
    EXPECT_EQ(takes[0].status, TakeStatus::Interrupted) << output;
  }
  child.write_line("q");
  child.close_input();
  for (std::string line; child.read_line(line);) output += line + "\n";
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;

  EXPECT_TRUE(study_integrity_problems(fx.path).empty());
  const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
  const auto takes = study.takes_of_cell(fx.cells[0]);
  ASSERT_EQ(takes.size(), 2u) << output;
  // "take 7: interrupted, 41 frames (1.4 s), 0 dropped": the review counts what the study holds.
  const auto frames_at = take_line.find(", ") + 2;
  const int reviewed_frames = std::stoi(take_line.substr(frames_at));
  EXPECT_EQ(takes[0].status, TakeStatus::Interrupted);
  EXPECT_EQ(study.frame_count(takes[0].id), reviewed_frames) << take_line;
  EXPECT_EQ(takes[1].status, TakeStatus::Complete);
  EXPECT_GT(takes[1].frame_count, 0);
  EXPECT_EQ(study.plan_cell(fx.cells[0]).status, CellStatus::Accepted);
  EXPECT_EQ(study.plan_cell(fx.cells[1]).status, CellStatus::Pending);
}

}  // namespace
}  // namespace pairlab::capture
