// The command line as a new user meets it: the demo path works, and bad input gives one
// clear line, a non-zero exit code, and leaves the study file as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::run_pairlab;
using testing::ScratchDir;

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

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
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "new.pairlab"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "new.pairlab.partial"));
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

}  // namespace
}  // namespace pairlab
