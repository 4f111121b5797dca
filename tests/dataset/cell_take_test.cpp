// A plan cell's take and status (dataset/cell_take.h): every way of recording a cell names its
// take the same way, and the cell's status moves only as a recording day moves it.
#include "dataset/cell_take.h"

#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/plan.h"
#include "fixtures.h"

namespace pairlab {
namespace {

struct PlannedStudy {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  PlannedStudy() {
    const auto [a, b] = testing::add_two_participants(study);
    PlanRule rule;
    rule.participants = 2;
    rule.total = 0;
    write_plan(study, {a, b}, rule);
  }
  PlanCell first_cell() const { return study.plan_cells().front(); }
  Id record(const Take& take) { return study.add_take(take, testing::sample_frames(3)); }
};

std::string cell_name(const CellPeople& c) {
  return c.a.code + "-" + c.b.code + "-" + c.condition.code() + "-r" +
         std::to_string(c.cell.repetition);
}

TEST(CellTake, TheTakeOfACellIsNamedForItsPeopleConditionRepetitionAndAttempt) {
  PlannedStudy s;
  const CellPeople cell = cell_people(s.study, s.first_cell().id);
  EXPECT_EQ(cell_take_key(cell, 2), "P01-P02-" + cell.condition.code() + "-r1-t2");
  Take take = cell_take(s.study, cell);
  EXPECT_EQ(take.key, cell_name(cell) + "-t1");
  EXPECT_EQ(take.plan_cell_id, cell.cell.id);
  EXPECT_EQ(take.participant_a, cell.a.id);
  EXPECT_EQ(take.participant_b, cell.b.id);
  EXPECT_EQ(take.hands, cell.condition.hands);
  EXPECT_EQ(take.height, cell.condition.height);
  s.record(take);
  // A retake is the next attempt.
  EXPECT_EQ(next_attempt(s.study, cell.cell.id), 2);
  EXPECT_EQ(cell_take(s.study, cell).key, cell_name(cell) + "-t2");
}

TEST(CellTake, AKeyAnotherTakeHoldsGetsTheFirstFreeSuffix) {
  PlannedStudy s;
  const CellPeople cell = cell_people(s.study, s.first_cell().id);
  const std::string first = cell_name(cell) + "-t1";
  // Takes under the cell's first key and its "-2", not takes of the cell (imported, say).
  s.record(testing::sample_take(first, cell.a.id, cell.b.id));
  s.record(testing::sample_take(first + "-2", cell.a.id, cell.b.id));
  EXPECT_EQ(cell_take(s.study, cell).key, first + "-3");
  EXPECT_EQ(free_take_key(s.study, "unused"), "unused");
}

TEST(CellTake, ALivePartnerTakeNamesTheCellsPeopleButIsNotATakeOfTheCell) {
  PlannedStudy s;
  const CellPeople cell = cell_people(s.study, s.first_cell().id);
  const Take take = live_partner_take(cell, 4);
  EXPECT_EQ(take.key, cell_name(cell) + "-t1-live-m4");
  EXPECT_FALSE(take.plan_cell_id);
  EXPECT_EQ(take.participant_a, cell.a.id);
  EXPECT_EQ(take.hands, cell.condition.hands);
}

TEST(CellStatus, ACompleteTakeMakesItsPendingCellRecordedAndLeavesAVerdictAlone) {
  PlannedStudy s;
  const CellPeople cell = cell_people(s.study, s.first_cell().id);
  Take recording = cell_take(s.study, cell);
  recording.status = TakeStatus::Recording;
  const Id id = s.study.begin_take(recording);
  EXPECT_EQ(s.study.plan_cell(cell.cell.id).status, CellStatus::Pending);
  s.study.set_take_status(id, TakeStatus::Interrupted);
  EXPECT_EQ(s.study.plan_cell(cell.cell.id).status, CellStatus::Pending);
  s.record(cell_take(s.study, cell));
  EXPECT_EQ(s.study.plan_cell(cell.cell.id).status, CellStatus::Recorded);
  s.study.set_cell_status(cell.cell.id, CellStatus::Accepted);
  s.record(cell_take(s.study, cell));
  EXPECT_EQ(s.study.plan_cell(cell.cell.id).status, CellStatus::Accepted);
}

TEST(CellStatus, MovesOnlyAsARecordingDayMovesItAndARefusalChangesNothing) {
  PlannedStudy s;
  const Id cell = s.first_cell().id;
  const Id other = s.study.plan_cells()[1].id;
  auto refused = [&](Id id, CellStatus to, const std::string& why) {
    const CellStatus before = s.study.plan_cell(id).status;
    try {
      s.study.set_cell_status(id, to);
      ADD_FAILURE() << "moved to " << cell_status_code(to);
    } catch (const StudyError& e) {
      EXPECT_NE(std::string(e.what()).find("plan cell " + std::to_string(id) + ": " + why),
                std::string::npos)
          << e.what();
    }
    EXPECT_EQ(s.study.plan_cell(id).status, before);
  };
  s.record(cell_take(s.study, cell_people(s.study, cell)));
  refused(cell, CellStatus::Pending, "a recorded cell stays recorded (recorded to pending)");
  s.study.set_cell_status(cell, CellStatus::Recorded);  // where it is: nothing to refuse
  s.study.set_cell_status(cell, CellStatus::Accepted);
  refused(cell, CellStatus::Rejected,
          "a reviewed cell's verdict is undone before it is given again (accepted to rejected)");
  s.study.set_cell_status(cell, CellStatus::Recorded);  // the session's undo of an accept
  EXPECT_EQ(s.study.plan_cell(cell).status, CellStatus::Recorded);
  // A verdict on a pending cell (its take interrupted) and its undo.
  s.study.set_cell_status(other, CellStatus::Rejected);
  s.study.set_cell_status(other, CellStatus::Pending);
  EXPECT_EQ(s.study.plan_cell(other).status, CellStatus::Pending);
}

TEST(CellStatus, AnUnknownStatusIsRefusedNamingTheCell) {
  PlannedStudy s;
  const Id cell = s.first_cell().id;
  try {
    s.study.set_cell_status(cell, static_cast<CellStatus>(7));
    ADD_FAILURE() << "status 7 was stored";
  } catch (const StudyError& e) {
    EXPECT_EQ(std::string(e.what()), "plan cell " + std::to_string(cell) +
                                         ": status 7 is not one of pending, recorded, accepted, "
                                         "rejected");
  }
  EXPECT_EQ(s.study.plan_cell(cell).status, CellStatus::Pending);
  EXPECT_THROW(s.study.set_cell_status(999999, CellStatus::Recorded), StudyError);
}

}  // namespace
}  // namespace pairlab
