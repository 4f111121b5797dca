// Changing the plan and the participants as a lab does in week two, with the real `pairlab`:
// a participant who joins is planned and recorded, a wrong repetition count is corrected, an
// unused participant is deleted; what has takes is refused on one line and nothing changes.
// Also what `pairlab export` and `import --format ntu` say about what they leave out or assume.
#include <gtest/gtest.h>

#include <set>

#include "dataset/layout.h"
#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

using testing::file_bytes;
using testing::lines;
using testing::run_pairlab;
using testing::ScratchDir;

void add_people(const std::string& study, int first, int last) {
  for (int i = first; i <= last; ++i) {
    const std::string code = "P0" + std::to_string(i);
    ASSERT_EQ(run_pairlab("participants add " + study + " --code " + code).exit_code, 0);
  }
}

// A complete take of the plan cell, three frames, as the recorder would leave it.
void take_in(const std::string& path, Id cell_id, const std::string& key) {
  Study study = Study::open(path);
  const PlanCell cell = study.plan_cell(cell_id);
  const Pairing pairing = study.pairing(cell.pairing_id);
  Take take;
  take.key = key;
  take.plan_cell_id = cell.id;
  take.participant_a = pairing.participant_a;
  take.participant_b = pairing.participant_b;
  std::vector<Frame> frames(3);
  for (int i = 0; i < 3; ++i) {
    frames[i].index = i;
    frames[i].time_s = i / 30.0;
    frames[i].a = Pose(25);
    frames[i].b = Pose(25);
  }
  study.add_take(take, frames);
}

TEST(PlanCommand, AParticipantWhoJoinsInWeekTwoIsAddedToThePlanAndRecorded) {
  ScratchDir dir("pairlab-cli-plan-extend");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("init " + study).exit_code, 0);
  add_people(study, 1, 2);
  auto run = run_pairlab("plan " + study + " --repetitions 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  run = run_pairlab("simulate " + study + " --direct --takes 30");  // week one: all recorded
  ASSERT_EQ(run.exit_code, 0) << run.output;
  add_people(study, 3, 3);

  // `plan` as before refuses and says what to do instead; the file is untouched.
  const std::string before = file_bytes(study);
  run = run_pairlab("plan " + study + " --repetitions 1");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("already has a plan of 30 cells; --extend adds pairings for the "
                            "participants not in it (P03)"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(file_bytes(study), before);

  run = run_pairlab("plan " + study + " --extend");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output,
            "extended the plan: P03 joins with 2 new pairings (ring), 30 cells appended at "
            "positions 30-59 (up to 1 repetition); the 30 cells before are unchanged\n");
  run = run_pairlab("plan " + study + " --show");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("P02-P03"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("P03-P01"), std::string::npos) << run.output;

  // Week two: P03 is recorded (the simulator fills the pending cells in plan order).
  run = run_pairlab("simulate " + study + " --direct --takes 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Study s = Study::open(study, StudyAccess::ReadOnly);
  const auto takes = s.takes();
  ASSERT_EQ(takes.size(), 31u);
  const Take& latest = takes.back();
  EXPECT_EQ(s.participant(latest.participant_b).code, "P03");
  ASSERT_TRUE(latest.plan_cell_id);
  EXPECT_EQ(s.plan_cell(*latest.plan_cell_id).position, 30);
  // Week one's takes kept their cells, and those cells their positions.
  for (std::size_t i = 0; i < 30; ++i) {
    ASSERT_TRUE(takes[i].plan_cell_id);
    EXPECT_LT(s.plan_cell(*takes[i].plan_cell_id).position, 30);
    EXPECT_EQ(s.plan_cell(*takes[i].plan_cell_id).status, CellStatus::Recorded);
  }
}

TEST(PlanCommand, AWrongRepetitionCountIsCorrectedUnlessACellToGoHasTakes) {
  ScratchDir dir("pairlab-cli-plan-replan");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("init " + study).exit_code, 0);
  add_people(study, 1, 2);
  ASSERT_EQ(run_pairlab("plan " + study + " --repetitions 3").exit_code, 0);  // meant 2
  Id third = 0;
  {
    const Study s = Study::open(study);
    for (const PlanCell& c : s.plan_cells()) {
      if (c.repetition == 3) {
        third = c.id;
        break;
      }
    }
  }
  take_in(study, third, "P01-P02-RR-high-r3-t1");

  const std::string before = file_bytes(study);
  auto run = run_pairlab("plan " + study + " --replan --repetitions 2");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("cannot re-plan for up to 2 repetitions: 1 cell it would remove has "
                            "takes: cell " +
                            std::to_string(third)),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("P01-P02-RR-high-r3-t1"), std::string::npos) << run.output;
  EXPECT_EQ(file_bytes(study), before);

  // Once that take is in a cell that stays (here: a study where it never was), it works.
  const std::string other = dir / "t.pairlab";
  ASSERT_EQ(run_pairlab("init " + other).exit_code, 0);
  add_people(other, 1, 2);
  ASSERT_EQ(run_pairlab("plan " + other + " --repetitions 3").exit_code, 0);
  run = run_pairlab("plan " + other + " --replan --repetitions 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output,
            "re-planned for up to 2 repetitions: 0 cells appended, 30 cells without takes "
            "removed; 60 cells unchanged\n");
  run = run_pairlab("plan " + other + " --replan --repetitions 2");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("nothing to change"), std::string::npos) << run.output;
  run = run_pairlab("plan " + other + " --replan --extend");
  EXPECT_EQ(run.exit_code, 2) << run.output;
}

TEST(ParticipantsCommand, AnUnusedParticipantIsDeletedAndOneWithTakesIsRefusedNamingThem) {
  ScratchDir dir("pairlab-cli-participants-delete");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("init " + study).exit_code, 0);
  add_people(study, 1, 3);
  ASSERT_EQ(run_pairlab("plan " + study + " --repetitions 1").exit_code, 0);
  Id first = 0;
  {
    const Study s = Study::open(study);
    first = s.plan_cells()[0].id;  // P01-P02
  }
  take_in(study, first, "P01-P02-RR-high-r1-t1");

  const std::string before = file_bytes(study);
  auto run = run_pairlab("participants delete " + study + " P02");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(lines(run.output), 1) << run.output;
  EXPECT_NE(run.output.find("participant P02 cannot be deleted: 1 take names them "
                            "(P01-P02-RR-high-r1-t1)"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(file_bytes(study), before);
  run = run_pairlab("participants delete " + study + " P09");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("no participant 'P09'"), std::string::npos) << run.output;

  run = run_pairlab("participants delete " + study + " P03");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output,
            "deleted participant P03 with 2 pairings and 30 plan cells without takes\n");
  const Study s = Study::open(study, StudyAccess::ReadOnly);
  EXPECT_FALSE(s.find_participant("P03"));
  EXPECT_EQ(s.plan_cells().size(), 15u);
  EXPECT_EQ(s.takes().size(), 1u);
  EXPECT_EQ(s.takes()[0].plan_cell_id, first);
}

TEST(ExportCommand, InterruptedTakesLeftOutAreCountedAndExportedOnRequest) {
  ScratchDir dir("pairlab-cli-export-interrupted");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("init " + study).exit_code, 0);
  add_people(study, 1, 2);
  {
    Study s = Study::open(study);
    const auto people = s.participants();
    for (const char* key : {"cut1", "cut2", "cut3"}) {
      Take take;
      take.key = key;
      take.participant_a = people[0].id;
      take.participant_b = people[1].id;
      const Id id = s.begin_take(take);
      Frame frame;
      frame.a = Pose(25);
      frame.b = Pose(25);
      s.append_frames(id, {frame});
      s.set_take_status(id, TakeStatus::Interrupted);
    }
  }
  auto run = run_pairlab("export " + study + " " + (dir / "csv"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(
                "exported 0 takes, 0 frames, 0 annotations, 0 participants to " + (dir / "csv") +
                "; 3 interrupted takes left out (--include-interrupted exports them)\n"),
            std::string::npos)
      << run.output;
  run = run_pairlab("export " + study + " " + (dir / "ntu") + " --format ntu");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("exported 0 takes, 0 frames as NTU RGB+D files to " + (dir / "ntu") +
                            "; 3 interrupted takes left out (--include-interrupted exports them)"),
            std::string::npos)
      << run.output;

  run = run_pairlab("export " + study + " " + (dir / "all") + " --include-interrupted");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("exported 3 takes, 3 frames, 0 annotations, 2 participants to " +
                            (dir / "all") + "; 3 of them interrupted\n"),
            std::string::npos)
      << run.output;
  EXPECT_NE(file_bytes(dir.path() / "all" / "takes.csv").find("cut2"), std::string::npos);
}

TEST(ImportCommand, AnNtuRoundTripSaysWhatHeightAndHandednessItAssumed) {
  ScratchDir dir("pairlab-cli-ntu-assumed");
  const std::string study = dir / "s.pairlab";
  ASSERT_EQ(run_pairlab("simulate " + study + " --direct --takes 2").exit_code, 0);
  ASSERT_EQ(run_pairlab("export " + study + " " + (dir / "ntu") + " --format ntu").exit_code, 0);
  const Study original = Study::open(study, StudyAccess::ReadOnly);
  const Take take = original.takes()[0];
  const Participant a = original.participant(take.participant_a);

  const std::string fresh = dir / "fresh.pairlab";
  auto run = run_pairlab("import " + fresh + " " + (dir / "ntu") + " --format ntu");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto warning = run.output.find(
      "pairlab: warning: NTU RGB+D files carry no body height or handedness: 3 participants "
      "created as 1.70 m, right-handed (");
  EXPECT_NE(warning, std::string::npos) << run.output;
  EXPECT_NE(run.output.find(a.code, warning), std::string::npos) << run.output;

  // A study that knows them keeps their heights and handedness, and there is nothing to warn of.
  const std::string known = dir / "known.pairlab";
  ASSERT_EQ(run_pairlab("init " + known).exit_code, 0);
  std::set<Id> exported;  // the people of the two takes: the ones the manifest names
  for (const Take& t : original.takes()) exported.insert({t.participant_a, t.participant_b});
  for (Id id : exported) {
    const Participant p = original.participant(id);
    ASSERT_EQ(run_pairlab("participants add " + known + " --code " + p.code + " --height " +
                          std::to_string(p.height_m) + " --handedness " +
                          std::string(1, handedness_code(p.handedness)))
                  .exit_code,
              0);
  }
  run = run_pairlab("import " + known + " " + (dir / "ntu") + " --format ntu");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("warning"), std::string::npos) << run.output;
  const Study back = Study::open(known, StudyAccess::ReadOnly);
  EXPECT_NEAR(back.find_participant(a.code)->height_m, a.height_m, 1e-6);
  EXPECT_EQ(back.find_participant(a.code)->handedness, a.handedness);
}

}  // namespace
}  // namespace pairlab
