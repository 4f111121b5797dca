// The command line as a new user meets it: the demo path works, and bad input gives one
// clear line, a non-zero exit code, and leaves the study file as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "dataset/contact_frame.h"
#include "dataset/layout.h"
#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::lines;
using testing::run_pairlab;
using testing::ScratchDir;

TEST(CommandLine, SimulatedStudyExportsAndImportsToTheSameTakesAndFrames) {
  ScratchDir dir("pairlab-cli-roundtrip");
  const std::string study = dir / "demo.pairlab";
  auto run = run_pairlab("simulate " + study + " --takes 12 --seed 3");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  run = run_pairlab("info " + study);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("22 participants, 22 pairings, 636 plan cells, 12 takes"),
            std::string::npos)
      << run.output;

  run = run_pairlab("export " + study + " " + (dir / "csv"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string copy = dir / "copy.pairlab";
  run = run_pairlab("import " + copy + " " + (dir / "csv"));
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const Study original = Study::open(study);
  const Study imported = Study::open(copy);
  const auto takes = original.takes();
  ASSERT_EQ(takes.size(), 12u);
  ASSERT_EQ(imported.takes().size(), takes.size());
  for (const auto& take : takes) {
    const auto other = imported.find_take(take.key);
    ASSERT_TRUE(other) << take.key;
    EXPECT_EQ(other->hands, take.hands);
    EXPECT_EQ(other->height, take.height);
    EXPECT_EQ(imported.participant(other->participant_a).code,
              original.participant(take.participant_a).code);
    const auto a = original.frames(take.id);
    const auto b = imported.frames(other->id);
    ASSERT_EQ(a.size(), b.size()) << take.key;
    for (std::size_t f = 0; f < a.size(); ++f) {
      EXPECT_TRUE(a[f].a == b[f].a && a[f].b == b[f].b && a[f].time_s == b[f].time_s)
          << take.key << " frame " << f;
    }
    const auto truth = original.current_annotation(take.id, kSimulatorAnnotator);
    const auto truth_copy = imported.current_annotation(other->id, kSimulatorAnnotator);
    ASSERT_TRUE(truth && truth_copy);
    EXPECT_EQ(truth->contact_frame, truth_copy->contact_frame);
    EXPECT_EQ(truth->hand_a, truth_copy->hand_a);
  }
}

TEST(CommandLine, TextFileOpenedAsAStudyIsRefusedAndLeftAlone) {
  ScratchDir dir("pairlab-cli-text");
  const std::string notes = dir / "notes.txt";
  std::ofstream(notes) << "these are my notes, not a study\n";
  const std::string before = file_bytes(notes);
  const auto run = run_pairlab("info " + notes);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("notes.txt"), std::string::npos) << run.output;
  EXPECT_EQ(file_bytes(notes), before);
}

TEST(CommandLine, MissingStudyFileSaysHowToCreateOne) {
  ScratchDir dir("pairlab-cli-missing");
  const auto run = run_pairlab("info " + (dir / "nowhere.pairlab"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("pairlab init"), std::string::npos) << run.output;
}

TEST(CommandLine, DuplicateParticipantCodeIsRefusedAndChangesNothing) {
  ScratchDir dir("pairlab-cli-participant");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("init " + study).exit_code, 0);
  ASSERT_EQ(run_pairlab("participants add " + study + " --code P07 --height 1.8").exit_code, 0);
  const auto run = run_pairlab("participants add " + study + " --code P07 --height 1.6");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("P07"), std::string::npos) << run.output;
  const Study s = Study::open(study);
  ASSERT_EQ(s.participants().size(), 1u);
  EXPECT_DOUBLE_EQ(s.participants()[0].height_m, 1.8);
}

TEST(CommandLine, CsvWithAMissingColumnIsRefusedWithFileAndColumn) {
  ScratchDir dir("pairlab-cli-csv");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 2").exit_code, 0);
  ASSERT_EQ(run_pairlab("export " + study + " " + (dir / "csv")).exit_code, 0);
  // Drop the `fps` column from takes.csv.
  std::string takes = file_bytes(dir.path() / "csv" / "takes.csv");
  const auto at = takes.find(",fps");
  ASSERT_NE(at, std::string::npos);
  takes.erase(at, 4);
  std::ofstream(dir.path() / "csv" / "takes.csv", std::ios::binary) << takes;

  const std::string target = dir / "target.pairlab";
  ASSERT_EQ(run_pairlab("init " + target).exit_code, 0);
  const std::string before = file_bytes(target);
  const auto run = run_pairlab("import " + target + " " + (dir / "csv"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("takes.csv"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("fps"), std::string::npos) << run.output;
  EXPECT_EQ(Study::open(target).takes().size(), 0u);
  // A failed import into a missing file leaves no study behind.
  EXPECT_EQ(run_pairlab("import " + (dir / "new.pairlab") + " " + (dir / "csv")).exit_code, 1);
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_NE(entry.path().filename().string().rfind("new.pairlab", 0), 0u)
        << "left behind: " << entry.path();
  }
}

TEST(CommandLine, SplitIsThreeToOneAndItsNameIsUnique) {
  ScratchDir dir("pairlab-cli-split");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 40").exit_code, 0);
  const auto run = run_pairlab("split " + study + " --name paper --seed 5");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("30 train, 10 test"), std::string::npos) << run.output;
  EXPECT_EQ(run_pairlab("split " + study + " --name paper --seed 6").exit_code, 1);
}

// A split made by mistake goes with `split --delete`; one a training run uses stays, and the
// refusal names the runs.
TEST(CommandLine, SplitDeleteRemovesAnUnusedSplitAndKeepsOneWithRuns) {
  ScratchDir dir("pairlab-cli-split-delete");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --takes 24").exit_code, 0);
  ASSERT_EQ(run_pairlab("split " + study + " --name paper --seed 5").exit_code, 0);
  ASSERT_EQ(run_pairlab("split " + study + " --name 1 --seed 6").exit_code, 0);
  auto run = run_pairlab("split " + study + " --delete 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("deleted split 1 (18 train, 6 test takes; the takes stay)"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(Study::open(study).find_split("1"));
  EXPECT_EQ(Study::open(study).takes().size(), 24u);

  run = run_pairlab("split " + study + " --delete nope");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("pairlab: no split named 'nope' in " + study), std::string::npos)
      << run.output;

  run =
      run_pairlab("train " + study + " --method vogt --split paper --epochs 1 --labels simulator");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Id trained = Study::open(study).runs().front().id;
  run = run_pairlab("split " + study + " --delete paper");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("split 'paper' is kept: 1 training run uses it (#" +
                            std::to_string(trained) + ")"),
            std::string::npos)
      << run.output;
  EXPECT_TRUE(Study::open(study).find_split("paper"));
  EXPECT_EQ(run_pairlab("split " + study + " --delete paper --list").exit_code, 2);
}

// The contact frame of a stored take's frames, by the definition the simulator's truth uses
// (dataset/contact_frame.h), in the take's frame numbering.
int closest_frame(const std::vector<Frame>& frames, const HandCombination& hands) {
  std::vector<Pose> a, b;
  for (const Frame& f : frames) {
    a.push_back(f.a);
    b.push_back(f.b);
  }
  const int at = contact_frame(kinect_v2_layout(), a, b, hands.a, hands.b);
  return at < 0 ? -1 : frames[static_cast<std::size_t>(at)].index;
}

TEST(CommandLine, SimulatedTakeThroughTheVirtualKinectIsTheCellTheInProcessOneIs) {
  ScratchDir dir("pairlab-cli-virtual");
  const std::string through = dir / "virtual.pairlab";
  const std::string direct = dir / "direct.pairlab";
  auto run = run_pairlab("simulate " + through + " --takes 6 --seed 4");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("through the virtual Kinect"), std::string::npos) << run.output;
  ASSERT_EQ(run_pairlab("simulate " + direct + " --takes 6 --seed 4 --direct").exit_code, 0);

  const Study v = Study::open(through);
  const Study d = Study::open(direct);
  const auto takes = v.takes();
  ASSERT_EQ(takes.size(), 6u);
  for (const auto& take : takes) {
    const auto other = d.find_take(take.key);
    ASSERT_TRUE(other) << take.key << " is not a key of the in-process study";
    EXPECT_EQ(take.hands, other->hands) << take.key;
    EXPECT_EQ(take.height, other->height) << take.key;
    EXPECT_EQ(v.participant(take.participant_a).code, d.participant(other->participant_a).code);
    EXPECT_EQ(v.participant(take.participant_b).code, d.participant(other->participant_b).code);
    EXPECT_EQ(take.source, TakeSource::Virtual);
    EXPECT_EQ(take.status, TakeStatus::Complete);
    EXPECT_NE(take.source_detail.find("pairlab-virtual://"), std::string::npos);
    // Takes last 3.6-4.7 s. The virtual pair keeps one placement (straight in front, 1 m
    // apart), so its reach and with it the take's length differ a little from the in-process one.
    const int frames = v.frame_count(take.id);
    EXPECT_GE(frames, 100) << take.key;
    EXPECT_LE(frames, 150) << take.key;
    EXPECT_NEAR(frames, d.frame_count(other->id), 20) << take.key;
    EXPECT_EQ(v.plan_cell(*take.plan_cell_id).status, CellStatus::Recorded);
    const auto truth = v.current_annotation(take.id, kSimulatorAnnotator);
    ASSERT_TRUE(truth) << take.key;
    EXPECT_EQ(truth->hand_a, take.hands->a);
    EXPECT_EQ(truth->hand_b, take.hands->b);
    ASSERT_TRUE(truth->contact_frame);
    EXPECT_GT(*truth->contact_frame, 0);
    EXPECT_LT(*truth->contact_frame, frames);
  }
}

// Without the sensor model's noise the recorded hands are the true hands, so the recorded
// frame where they are closest is the true contact frame; frames the device never delivered
// (the first three, and one before most contacts) move it earlier in the recording.
TEST(CommandLine, TruthContactFrameOfAVirtualTakeIsWhereTheRecordedHandsMeet) {
  ScratchDir dir("pairlab-cli-contact");
  const std::string whole = dir / "whole.pairlab";
  const std::string dropped = dir / "dropped.pairlab";
  auto run = run_pairlab("simulate " + whole + " --takes 5 --virtual noise=off");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  run =
      run_pairlab("simulate " + dropped + " --takes 5 --virtual 'noise=off&drop_frames=0,1,2,20'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Study w = Study::open(whole);
  const Study s = Study::open(dropped);
  ASSERT_EQ(s.takes().size(), 5u);
  for (const auto& take : s.takes()) {
    const auto frames = s.frames(take.id);
    const auto truth = s.current_annotation(take.id, kSimulatorAnnotator);
    ASSERT_TRUE(truth && truth->contact_frame) << take.key;
    EXPECT_NEAR(*truth->contact_frame, closest_frame(frames, *take.hands), 1) << take.key;

    const auto full = w.find_take(take.key);
    ASSERT_TRUE(full) << take.key;
    const auto full_truth = w.current_annotation(full->id, kSimulatorAnnotator);
    ASSERT_TRUE(full_truth && full_truth->contact_frame);
    EXPECT_EQ(*full_truth->contact_frame, closest_frame(w.frames(full->id), *take.hands));
    EXPECT_EQ(static_cast<int>(frames.size()), w.frame_count(full->id) - 4) << take.key;
    const int shift = *full_truth->contact_frame > 20 ? 4 : 3;
    EXPECT_EQ(*truth->contact_frame, *full_truth->contact_frame - shift) << take.key;
  }
}

// The virtual Kinect's failure is the device's (exit 5, capture::SimulatedTakesFailed), as a
// sensor lost under `pairlab record` is: not input refused.
TEST(CommandLine, DeviceLostDuringASimulatedTakeLeavesItInterruptedAndExitsFive) {
  ScratchDir dir("pairlab-cli-lost");
  const std::string study = dir / "s.pairlab";
  const auto run =
      run_pairlab("simulate " + study + " --takes 3 --threads 1 --virtual disconnect_after=40");
  EXPECT_EQ(run.exit_code, 5) << run.output;
  EXPECT_NE(run.output.find("1 of 1 simulated takes failed"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("interrupted: device lost"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(the device failed: "), std::string::npos) << run.output;
  const Study s = Study::open(study);
  const auto takes = s.takes();
  ASSERT_EQ(takes.size(), 1u);  // no further cell is started after a failure
  EXPECT_EQ(takes[0].status, TakeStatus::Interrupted);
  EXPECT_GT(s.frame_count(takes[0].id), 0);
  EXPECT_LE(s.frame_count(takes[0].id), 40);
  EXPECT_EQ(s.plan_cell(*takes[0].plan_cell_id).status, CellStatus::Pending);
  EXPECT_FALSE(s.current_annotation(takes[0].id, kSimulatorAnnotator));
}

TEST(CommandLine, SimulateRefusesVirtualKeysThatWouldChangeTheCell) {
  ScratchDir dir("pairlab-cli-cellkey");
  const std::string study = dir / "s.pairlab";
  const auto run = run_pairlab("simulate " + study + " --takes 1 --virtual hands=LL");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("hands"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(study));
}

}  // namespace
}  // namespace pairlab
