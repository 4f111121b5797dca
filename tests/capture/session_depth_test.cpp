// A supervised session keeps each take's depth, as `pairlab record` does: `pairlab session`
// through the real program, the virtual Kinect with its bodies switched off and PairLab's
// tracker finding both persons in the depth, then `pairlab retrack` on the session's takes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "capture/oni_file_records.h"
#include "capture/retrack.h"
#include "capture/take_depth.h"
#include "dataset/errors.h"
#include "dataset/study.h"
#include "joint_distance.h"
#include "session_fixture.h"
#include "session_keys.h"
#include "tests/support/pairlab_process.h"

namespace pairlab::capture {
namespace {

using test_support::PairlabProcess;
using test_support::run_pairlab;
using testing::mean_joint_distance;
using testing::read_until;
using testing::start_take;
using testing::StudyFixture;

constexpr const char* kDepthOnly = "pairlab-virtual://kinect/0?seed=4&bodies=off&depth=on";

// `pairlab session` on the first pairing with PairLab's tracker over depth alone.
PairlabProcess session(const StudyFixture& fx, const std::string& duration,
                       std::vector<std::string> extra = {}, const std::string& countdown = "0.2") {
  std::vector<std::string> arguments{
      "session",     fx.path.string(), "--pairing",  std::to_string(fx.pairing),
      "--uri",       kDepthOnly,       "--tracker",  "pairlab",
      "--countdown", countdown,        "--duration", duration};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return PairlabProcess(arguments, PairlabProcess::Stream::Both, {}, /*input=*/true);
}

// Quits and waits; the exit status and everything the session printed.
int quit(PairlabProcess& child, std::string& output) {
  child.write_line("q");
  child.close_input();
  for (std::string line; child.read_line(line);) output += line + "\n";
  const int status = child.wait();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<Frame> frames_of(const StudyFixture& fx, Id take, int version) {
  const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
  return study.frames(take, version);
}

// `pairlab retrack` on the take, then how far its new frames are from the recorded ones.
double retracked_distance(const StudyFixture& fx, const Take& take, std::string& output) {
  const auto run = run_pairlab("retrack " + fx.path.string() + " --take " + take.key);
  output = run.output;
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto recorded = frames_of(fx, take.id, 1);
  const auto retracked = frames_of(fx, take.id, 2);
  EXPECT_EQ(retracked.size(), recorded.size()) << take.key;
  int joints = 0;
  const double error = mean_joint_distance(retracked, recorded, joints);
  EXPECT_GT(joints, 0) << take.key;
  return error;
}

TEST(SessionDepth, EachTakeKeepsItsOwnDepthAndRetracksWithinACentimetreOfItsLiveJoints) {
  StudyFixture fx(2);
  PairlabProcess child = session(fx, "1");
  ASSERT_TRUE(child.started());
  std::string output;
  ASSERT_TRUE(read_until(child, "[preparing]", output)) << output;
  // The first take, retaken: a retaken take keeps its frames, so it keeps its depth too.
  ASSERT_TRUE(start_take(child, output)) << output;
  ASSERT_TRUE(read_until(child, "[review]", output)) << output;
  ASSERT_TRUE(read_until(child, "depth kept in study-depth/", output)) << output;
  child.write_line("r");
  ASSERT_TRUE(read_until(child, "retake: the earlier take is kept", output)) << output;
  ASSERT_TRUE(start_take(child, output)) << output;
  ASSERT_TRUE(read_until(child, "[review]", output)) << output;
  child.write_line("a");
  ASSERT_TRUE(read_until(child, "accepted take", output)) << output;
  ASSERT_EQ(quit(child, output), 0) << output;
  EXPECT_EQ(output.find("its depth was not kept"), std::string::npos) << output;

  const auto takes = Study::open(fx.path, StudyAccess::ReadOnly).takes_of_cell(fx.cells[0]);
  ASSERT_EQ(takes.size(), 2u) << output;
  for (const Take& take : takes) {
    EXPECT_EQ(take.status, TakeStatus::Complete) << take.key;
    EXPECT_EQ(take.tracker, "pairlab") << take.key;
    // Stored relative to the study's folder, as `pairlab record` stores it.
    EXPECT_EQ(take.oni_path, "study-depth/" + take.key + ".oni");
    EXPECT_TRUE(std::filesystem::is_regular_file(take_depth_file(fx.path, take))) << take.key;
    ASSERT_GT(take.frame_count, 10) << take.key;
    // The size of its records: OpenNI2's padding after the end record is cut (oni_trim.h).
    const auto records = oni::complete_records(take_depth_file(fx.path, take).string());
    ASSERT_FALSE(records.empty()) << take.key;
    EXPECT_EQ(records.back().type, oni::kEnd) << take.key;
    EXPECT_EQ(std::filesystem::file_size(take_depth_file(fx.path, take)),
              records.back().at + records.back().size)
        << take.key;
  }
  // One file per take: nothing else in the folder (no file a take does not name).
  int files = 0;
  for ([[maybe_unused]] const auto& entry :
       std::filesystem::directory_iterator(fx.dir / "study-depth"))
    ++files;
  EXPECT_EQ(files, 2);

  for (const Take& take : takes) {
    std::string retrack_output;
    const double error = retracked_distance(fx, take, retrack_output);
    EXPECT_LE(error, 0.01) << take.key << ": mean joint distance " << error << " m\n"
                           << retrack_output;
    RecordProperty("mean_joint_distance_mm_" + take.key, static_cast<int>(error * 1000.0 + 0.5));
  }
}

// A session killed during a take: the frames the recorder committed stay, and so does the
// depth: OpenNI2 never closed the file (its frame count and seek table are written on close),
// so `pairlab retrack` first marks the take interrupted, as the next session would, then
// finishes the file with every frame it holds and tracks it again, within a centimetre of the
// live joints for the frames the study kept. The recorded frames are unchanged.
TEST(SessionDepth, KilledMidTakeItsDepthIsFinishedAndRetracksWithinACentimetreOfItsLiveJoints) {
  StudyFixture fx(1);
  PairlabProcess child = session(fx, "0");  // until stopped
  ASSERT_TRUE(child.started());
  std::string output;
  ASSERT_TRUE(read_until(child, "[preparing]", output)) << output;
  ASSERT_TRUE(start_take(child, output)) << output;
  Id take_id = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until) {
    const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
    const auto takes = study.takes_of_cell(fx.cells[0]);
    if (!takes.empty() && takes[0].frame_count >= 20) {
      take_id = takes[0].id;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_NE(take_id, 0) << output;
  child.send(SIGKILL);
  child.wait();

  const Take killed = Study::open(fx.path, StudyAccess::ReadOnly).take(take_id);
  // Read as interrupted already (its writer is dead); stored as recording until marked.
  EXPECT_EQ(killed.status, TakeStatus::Interrupted);
  ASSERT_EQ(killed.oni_path, "study-depth/" + killed.key + ".oni");
  const auto file = take_depth_file(fx.path, killed);
  ASSERT_TRUE(std::filesystem::is_regular_file(file));
  const OniFileRecords before = read_oni_records(file.string());
  ASSERT_FALSE(before.complete);
  ASSERT_GT(before.frames, 0);
  const auto recorded = frames_of(fx, take_id, 1);

  std::string retrack_output;
  const double error = retracked_distance(fx, killed, retrack_output);
  EXPECT_NE(retrack_output.find("take " + killed.key +
                                ": interrupted (the program recording it is gone)"),
            std::string::npos)
      << retrack_output;
  EXPECT_NE(retrack_output.find("its depth was never closed (the recording was stopped before "
                                "it could end the file): finished with its " +
                                std::to_string(before.frames) + " frames"),
            std::string::npos)
      << retrack_output;
  EXPECT_LE(error, 0.01) << "mean joint distance " << error << " m\n" << retrack_output;
  RecordProperty("mean_joint_distance_mm", static_cast<int>(error * 1000.0 + 0.5));

  // Marked once: the next retrack finds nothing left to mark, and the file already finished.
  const auto again = run_pairlab("retrack " + fx.path.string() + " --take " + killed.key);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("interrupted (the program"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("never closed"), std::string::npos) << again.output;
  EXPECT_EQ(frames_of(fx, take_id, 1), recorded);
  const OniFileRecords after = read_oni_records(file.string());
  EXPECT_TRUE(after.complete);
  EXPECT_EQ(after.frames, before.frames);
  // The finished file took the original's place: nothing else is left in the folder.
  int files = 0;
  for ([[maybe_unused]] const auto& entry :
       std::filesystem::directory_iterator(fx.dir / "study-depth"))
    ++files;
  EXPECT_EQ(files, 1);
}

TEST(SessionDepth, NoOniKeepsNoDepthAndMakesNoFolder) {
  StudyFixture fx(1);
  PairlabProcess child = session(fx, "0.5", {"--no-oni"});
  ASSERT_TRUE(child.started());
  std::string output;
  ASSERT_TRUE(read_until(child, "[preparing]", output)) << output;
  ASSERT_TRUE(start_take(child, output)) << output;
  ASSERT_TRUE(read_until(child, "[review]", output)) << output;
  ASSERT_EQ(quit(child, output), 0) << output;
  EXPECT_EQ(output.find("depth kept"), std::string::npos) << output;
  const auto takes = Study::open(fx.path, StudyAccess::ReadOnly).takes_of_cell(fx.cells[0]);
  ASSERT_EQ(takes.size(), 1u);
  EXPECT_TRUE(takes[0].oni_path.empty());
  EXPECT_FALSE(std::filesystem::exists(fx.dir / "study-depth"));
}

// Where the depth cannot be written (here a file stands where its folder would be), the take is
// recorded all the same, says that it cannot be retracked and why, and names no depth file.
TEST(SessionDepth, DepthThatCannotBeWrittenLeavesTheTakeWithoutItAndSaysWhy) {
  StudyFixture fx(1);
  { std::ofstream(fx.dir / "study-depth") << "not a folder\n"; }
  // 2 s: instrumented and under the suite's load PairLab's tracker gave a 0.5 s take no frame.
  PairlabProcess child = session(fx, "2");
  ASSERT_TRUE(child.started());
  std::string output;
  ASSERT_TRUE(read_until(child, "[preparing]", output)) << output;
  ASSERT_TRUE(start_take(child, output)) << output;
  ASSERT_TRUE(read_until(child, "[review]", output)) << output;
  ASSERT_TRUE(read_until(child, "warning: its depth was not kept, so it cannot be retracked: depth",
                         output))
      << output;
  ASSERT_EQ(quit(child, output), 0) << output;
  EXPECT_NE(output.find("cannot make its folder"), std::string::npos) << output;
  const auto takes = Study::open(fx.path, StudyAccess::ReadOnly).takes_of_cell(fx.cells[0]);
  ASSERT_EQ(takes.size(), 1u);
  EXPECT_EQ(takes[0].status, TakeStatus::Complete);
  EXPECT_GT(takes[0].frame_count, 0);
  EXPECT_TRUE(takes[0].oni_path.empty());
  EXPECT_TRUE(std::filesystem::is_regular_file(fx.dir / "study-depth"));
}

// A file where the take's depth would go may be another take's (a study made again under the
// same name): the take does not start, and the file is as it was.
TEST(SessionDepth, AFileWhereTheDepthWouldGoIsNeverWrittenOverAndTheTakeDoesNotStart) {
  StudyFixture fx(1);
  std::string key;
  {
    const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
    key = "P01-P02-" + study.condition(study.plan_cell(fx.cells[0]).condition_id).code() + "-r1-t1";
  }
  std::filesystem::create_directories(fx.dir / "study-depth");
  const auto there = fx.dir / "study-depth" / (key + ".oni");
  { std::ofstream(there) << "another take's depth\n"; }
  PairlabProcess child = session(fx, "0.5", {}, "0");
  ASSERT_TRUE(child.started());
  std::string output;
  ASSERT_TRUE(read_until(child, "[preparing]", output)) << output;
  bool refused = false;
  for (int attempt = 0; attempt < 600 && !refused; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    child.write_line("s");
    for (std::string line; child.read_line(line);) {
      output += line + "\n";
      if (line.find("not ready") != std::string::npos) break;
      if (line.find("already exists") != std::string::npos) {
        refused = true;
        break;
      }
      ASSERT_EQ(line.find("[recording]"), std::string::npos) << output;
    }
  }
  ASSERT_TRUE(refused) << output;
  EXPECT_NE(output.find(there.string() +
                        " already exists (the depth of another take?); nothing recorded"),
            std::string::npos)
      << output;
  ASSERT_EQ(quit(child, output), 0) << output;
  EXPECT_TRUE(Study::open(fx.path, StudyAccess::ReadOnly).takes_of_cell(fx.cells[0]).empty());
  std::ifstream in(there);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "another take's depth");
}

TEST(TakeDepthRule, BesideAStudyFileRelativeAChosenFileAbsoluteNoneOnAServer) {
  StudyFixture fx(1);
  const DepthFile beside = new_depth_file(fx.path.string(), "P01-P02-RR-high-r1-t1");
  EXPECT_EQ(beside.file, fx.dir / "study-depth" / "P01-P02-RR-high-r1-t1.oni");
  EXPECT_EQ(beside.stored, "study-depth/P01-P02-RR-high-r1-t1.oni");
  EXPECT_FALSE(std::filesystem::exists(fx.dir / "study-depth"));  // nothing made yet

  const DepthFile chosen = new_depth_file(fx.path.string(), "k", fx.dir / "elsewhere.oni");
  EXPECT_EQ(chosen.file, fx.dir / "elsewhere.oni");
  EXPECT_EQ(chosen.stored, (fx.dir / "elsewhere.oni").string());

  const DepthFile server = new_depth_file("postgresql://ana@lab/pairlab", "k");
  EXPECT_TRUE(server.file.empty());
  EXPECT_TRUE(server.stored.empty());

  { std::ofstream(fx.dir / "elsewhere.oni") << "x"; }
  try {
    new_depth_file(fx.path.string(), "k", fx.dir / "elsewhere.oni");
    ADD_FAILURE() << "an existing file was offered for writing";
  } catch (const RefusedInput& e) {
    EXPECT_EQ(std::string(e.what()), "--oni: " + (fx.dir / "elsewhere.oni").string() +
                                         " already exists; nothing recorded");
  }
}

}  // namespace
}  // namespace pairlab::capture
