// `pairlab retrack` through the real program: a take recorded live by PairLab's tracker over the
// virtual Kinect's depth, its depth kept as .oni, tracked again into a new version of its frames.
#include "capture/retrack.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <fstream>
#include <string>

#include "dataset/study.h"
#include "dataset/study_copy.h"
#include "joint_distance.h"
#include "session_fixture.h"
#include "tests/support/pairlab_process.h"

namespace pairlab::capture {
namespace {

using test_support::PairlabProcess;
using test_support::run_pairlab;
using testing::mean_joint_distance;
using testing::StudyFixture;

// One take of the first cell, live, by PairLab's tracker over the virtual Kinect's depth (its
// bodies are ignored by the tracker); lockstep, so the take is the first `seconds` of the cell.
Take record_live(const StudyFixture& fx, double seconds) {
  const auto run = run_pairlab("record " + fx.path.string() + " --cell " +
                               std::to_string(fx.cells[0]) + " --tracker pairlab --duration " +
                               std::to_string(seconds) + " --virtual speed=0\\&depth=on");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
  const auto takes = study.takes();
  EXPECT_EQ(takes.size(), 1u) << run.output;
  return takes.empty() ? Take{} : takes[0];
}

TEST(Retrack, NewVersionAgreesWithTheLiveTrackingAndTheRecordedFramesStayBitForBit) {
  StudyFixture fx(1);
  const Take take = record_live(fx, 1.0);
  ASSERT_FALSE(take.oni_path.empty());
  EXPECT_EQ(take.tracker, "pairlab");
  std::vector<Frame> recorded;
  {
    const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
    recorded = study.frames(take.id);
  }
  ASSERT_GT(recorded.size(), 20u);
  const auto run = run_pairlab("retrack " + fx.path.string() + " --take " + take.key);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("take " + take.key + ": version 2 of its frames, " +
                            std::to_string(recorded.size()) + " frames by "),
            std::string::npos)
      << run.output;

  const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
  EXPECT_EQ(study.take(take.id).frames_in_use, 1);  // the user has not chosen yet
  const auto again = study.frames(take.id, 1);
  ASSERT_EQ(again.size(), recorded.size());
  for (std::size_t f = 0; f < recorded.size(); ++f) {
    EXPECT_EQ(again[f].a.position, recorded[f].a.position) << "frame " << f;
    EXPECT_EQ(again[f].b.position, recorded[f].b.position) << "frame " << f;
    EXPECT_EQ(again[f].a.state, recorded[f].a.state) << "frame " << f;
    EXPECT_EQ(again[f].time_s, recorded[f].time_s) << "frame " << f;
  }
  const auto retracked = study.frames(take.id, 2);
  ASSERT_EQ(retracked.size(), recorded.size());
  int joints = 0;
  const double error = mean_joint_distance(retracked, recorded, joints);
  EXPECT_GT(joints, 0);
  EXPECT_LE(error, 0.01) << "mean joint distance " << error << " m over " << joints << " joints";
  RecordProperty("mean_joint_distance_mm", static_cast<int>(error * 1000.0 + 0.5));
  const auto versions = study.frame_versions(take.id);
  ASSERT_EQ(versions.size(), 2u);
  EXPECT_EQ(versions[1].tracker, "pairlab");

  const auto use =
      run_pairlab("take use-frames " + fx.path.string() + " " + take.key + " --version 2");
  EXPECT_EQ(use.exit_code, 0) << use.output;
  const auto shown = run_pairlab("take show " + fx.path.string() + " " + take.key);
  EXPECT_NE(shown.output.find("in use  2"), std::string::npos) << shown.output;

  // Retracked again, it names the version the take reads now, not the recorded one.
  const auto third = run_pairlab("retrack " + fx.path.string() + " --take " + take.key);
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_NE(third.output.find("; the take still reads version 2 (pairlab take use-frames " +
                              fx.path.string() + " " + take.key + " --version 3 to use it)\n"),
            std::string::npos)
      << third.output;
}

TEST(Retrack, TakeWithoutItsDepthIsRefusedNamingItAndNothingIsWritten) {
  StudyFixture fx(1);
  const auto recorded =
      run_pairlab("record " + fx.path.string() + " --cell " + std::to_string(fx.cells[0]) +
                  " --duration 0.3 --virtual speed=0\\&depth=off");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  const auto rows = study_rows(fx.path.string());
  const Take take = Study::open(fx.path, StudyAccess::ReadOnly).takes().at(0);
  const auto run = run_pairlab("retrack " + fx.path.string() + " --take " + take.key);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(run.output, "pairlab: take " + take.key +
                            " was recorded without its depth (no .oni kept); there is nothing "
                            "to track again\n");
  EXPECT_EQ(study_rows(fx.path.string()), rows);

  const auto unknown = run_pairlab("retrack " + fx.path.string() + " --take no-such-take");
  EXPECT_EQ(unknown.exit_code, 1) << unknown.output;
  EXPECT_NE(unknown.output.find("no take 'no-such-take' in "), std::string::npos) << unknown.output;
  EXPECT_EQ(study_rows(fx.path.string()), rows);
}

// A study moved without its depth folder (or the file deleted): refused naming the file and
// where the take looks for it, nothing written; put back, the take retracks.
TEST(Retrack, ATakeWhoseDepthWasMovedAwaySaysWhereToPutItBackAndWritesNothing) {
  StudyFixture fx(1);
  const Take take = record_live(fx, 0.5);
  ASSERT_EQ(take.oni_path, "study-depth/" + take.key + ".oni");
  const auto file = take_depth_file(fx.path, take);
  const auto moved = fx.dir / "elsewhere";
  std::filesystem::rename(file.parent_path(), moved);
  const auto rows = study_rows(fx.path.string());
  const auto run = run_pairlab("retrack " + fx.path.string() + " --take " + take.key);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(run.output, "pairlab: take " + take.key + ": its depth " + file.string() +
                            " is missing (moved or deleted?); the take looks for it beside the "
                            "study file, as study-depth/" +
                            take.key + ".oni: put it back there to retrack the take\n");
  EXPECT_EQ(study_rows(fx.path.string()), rows);

  std::filesystem::rename(moved, file.parent_path());
  const auto back = run_pairlab("retrack " + fx.path.string() + " --take " + take.key);
  EXPECT_EQ(back.exit_code, 0) << back.output;
  EXPECT_EQ(Study::open(fx.path, StudyAccess::ReadOnly).frame_versions(take.id).size(), 2u);
}

// A backup into another folder brings the takes' depth beside it (the same relative place), so
// the copy's takes retrack there; the source's depth is untouched.
TEST(Retrack, ABackupInAnotherFolderBringsTheDepthAndItsTakesRetrackThere) {
  StudyFixture fx(1);
  const Take take = record_live(fx, 0.5);
  const auto source_depth = take_depth_file(fx.path, take);
  std::filesystem::permissions(
      source_depth, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const auto elsewhere = fx.dir / "backups";
  std::filesystem::create_directories(elsewhere);
  const auto copy = elsewhere / "monday.pairlab";
  const auto run = run_pairlab("backup " + fx.path.string() + " " + copy.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto copied = elsewhere / "study-depth" / (take.key + ".oni");
  EXPECT_NE(run.output.find("copied the depth of 1 takes"), std::string::npos) << run.output;
  ASSERT_TRUE(std::filesystem::is_regular_file(copied)) << run.output;
  EXPECT_EQ(std::filesystem::file_size(copied), std::filesystem::file_size(source_depth));
  EXPECT_FALSE(std::filesystem::exists(copied.string() + ".partial"));
  EXPECT_EQ(std::filesystem::status(copied).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write)
      << "a private take's depth stays private in the copy";

  const auto retracked = run_pairlab("retrack " + copy.string() + " --take " + take.key);
  EXPECT_EQ(retracked.exit_code, 0) << retracked.output;
  EXPECT_EQ(Study::open(copy, StudyAccess::ReadOnly).frame_versions(take.id).size(), 2u);
  EXPECT_EQ(Study::open(fx.path, StudyAccess::ReadOnly).frame_versions(take.id).size(), 1u);

  // A second backup into the same folder shares the identical file rather than refusing it.
  const auto again =
      run_pairlab("backup " + fx.path.string() + " " + (elsewhere / "tuesday.pairlab").string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("1 were there already, the same bytes"), std::string::npos)
      << again.output;
}

// Another file where the copy's take would find its depth (another copy's take): the backup is
// refused naming both files, and neither the copy nor any depth is written.
TEST(Retrack, ABackupWhereAnotherFileHoldsItsDepthsPlaceIsRefusedAndWritesNothing) {
  StudyFixture fx(1);
  const Take take = record_live(fx, 0.3);
  const auto elsewhere = fx.dir / "backups";
  const auto in_the_way = elsewhere / "study-depth" / (take.key + ".oni");
  std::filesystem::create_directories(in_the_way.parent_path());
  { std::ofstream(in_the_way) << "another take's depth"; }
  const auto copy = elsewhere / "monday.pairlab";
  const auto run = run_pairlab("backup " + fx.path.string() + " " + copy.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find(in_the_way.string() + " already exists and is not " +
                            take_depth_file(fx.path, take).string()),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(copy));
  EXPECT_EQ(std::filesystem::file_size(in_the_way), std::string("another take's depth").size());
}

// A backup beside the study shares its depth folder: nothing copied, and said so.
TEST(Retrack, ABackupBesideTheStudySharesItsDepth) {
  StudyFixture fx(1);
  const Take take = record_live(fx, 0.3);
  const auto run =
      run_pairlab("backup " + fx.path.string() + " " + (fx.dir / "copy.pairlab").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("which the copy shares with"), std::string::npos) << run.output;
  const auto retracked =
      run_pairlab("retrack " + (fx.dir / "copy.pairlab").string() + " --take " + take.key);
  EXPECT_EQ(retracked.exit_code, 0) << retracked.output;
}

// SIGKILL once it has tracked its first frames: the study is as before, or (had it ended in the
// meantime) holds the whole new version; never a part of one.
TEST(Retrack, KilledMidWayTheStudyIsAsBeforeOrHasTheWholeNewVersion) {
  StudyFixture fx(1);
  const Take take = record_live(fx, 3.0);
  ASSERT_FALSE(take.oni_path.empty());
  const auto rows = study_rows(fx.path.string());
  PairlabProcess retrack({"retrack", fx.path.string(), "--take", take.key},
                         PairlabProcess::Stream::Stdout);
  ASSERT_TRUE(retrack.started());
  std::string line;
  bool tracking = false;
  while (!tracking && retrack.read_line(line)) tracking = line.rfind("tracked ", 0) == 0;
  ASSERT_TRUE(tracking);
  retrack.send(SIGKILL);
  retrack.wait();
  const Study study = Study::open(fx.path, StudyAccess::ReadOnly);
  const auto versions = study.frame_versions(take.id);
  if (versions.size() == 1) {
    EXPECT_EQ(study_rows(fx.path.string()), rows);
  } else {
    ASSERT_EQ(versions.size(), 2u);
    EXPECT_EQ(static_cast<int>(study.frames(take.id, 2).size()), take.frame_count);
  }
  EXPECT_EQ(study.take(take.id).frames_in_use, 1);
}

}  // namespace
}  // namespace pairlab::capture
