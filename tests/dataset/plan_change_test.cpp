// Changing a plan that exists (dataset/plan_change.h) and deleting an unused participant: what
// was recorded keeps its cell, new cells come after the last one, and a change that would
// lose a take is refused whole.
#include "dataset/plan_change.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "backend.h"
#include "fixtures.h"

namespace pairlab {
namespace {

std::vector<Id> add_people(Study& study, int first, int count) {
  std::vector<Id> ids;
  for (int i = first; i < first + count; ++i) {
    Participant p;
    p.code = "P" + std::to_string(100 + i).substr(1);
    ids.push_back(study.add_participant(p));
  }
  return ids;
}

// A complete take of `cell` (its pairing's people), three frames.
Id record(Study& study, const PlanCell& cell, const std::string& key) {
  const Pairing pairing = study.pairing(cell.pairing_id);
  Take take = testing::sample_take(key, pairing.participant_a, pairing.participant_b);
  take.plan_cell_id = cell.id;
  take.hands.reset();
  take.height.reset();
  return study.add_take(take, testing::sample_frames(3));
}

std::string code_of(const Study& study, Id participant) {
  return study.participant(participant).code;
}

bool same_cell(const PlanCell& x, const PlanCell& y) {
  return x.id == y.id && x.pairing_id == y.pairing_id && x.condition_id == y.condition_id &&
         x.repetition == y.repetition && x.position == y.position && x.status == y.status;
}

TEST(PlanExtension, AParticipantWhoJoinsLaterGetsNewPairingsWithTheirCellsAppended) {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  add_people(study, 1, 22);
  write_study_plan(study, PairingRule::Ring, 2);
  const auto before = study.plan_cells();
  ASSERT_EQ(before.size(), 636u);
  const Id take = record(study, before[0], "P01-P02-first");
  const auto recorded = study.plan_cells();

  // Week two: P23 joins. Without an extension `pairlab plan` would refuse; with it:
  add_people(study, 23, 1);
  const PlanChange change = update_plan(study, {PlanChangeKind::Extend, {}, {}, {}});
  EXPECT_EQ(change.joining, std::vector<std::string>{"P23"});
  EXPECT_EQ(change.pairing, PairingRule::Ring);
  EXPECT_EQ(change.added.size(), 2u * 15u * 2u);
  EXPECT_EQ(change.kept, 636);
  EXPECT_NE(change.summary().find("P23 joins with 2 new pairings (ring), 60 cells appended at "
                                  "positions 636-695"),
            std::string::npos)
      << change.summary();

  const auto after = study.plan_cells();
  ASSERT_EQ(after.size(), 696u);
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    EXPECT_TRUE(same_cell(after[i], recorded[i])) << "cell " << recorded[i].id << " changed";
  }
  EXPECT_EQ(study.take(take).plan_cell_id, recorded[0].id);
  EXPECT_EQ(study.plan_cell(recorded[0].id).status, CellStatus::Recorded);
  // The ring opened between P22 and P01: P22 -> P23 -> P01, every condition twice each.
  std::map<std::string, std::set<std::pair<Id, int>>> new_cells;
  for (std::size_t i = recorded.size(); i < after.size(); ++i) {
    EXPECT_EQ(after[i].position, static_cast<int>(i));
    EXPECT_EQ(after[i].status, CellStatus::Pending);
    const Pairing p = study.pairing(after[i].pairing_id);
    new_cells[code_of(study, p.participant_a) + "-" + code_of(study, p.participant_b)].insert(
        {after[i].condition_id, after[i].repetition});
  }
  ASSERT_EQ(new_cells.size(), 2u);
  EXPECT_EQ(new_cells["P22-P23"].size(), 30u);
  EXPECT_EQ(new_cells["P23-P01"].size(), 30u);
  // The first new cells cover the conditions evenly, as a plan's prefix does.
  std::set<Id> first_fifteen;
  for (std::size_t i = 636; i < 636 + 30; i += 2) first_fifteen.insert(after[i].condition_id);
  EXPECT_EQ(first_fifteen.size(), 15u);
}

TEST(PlanExtension, AnAllPairsPlanPairsTheNewcomerWithEveryone) {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  add_people(study, 1, 3);
  write_study_plan(study, PairingRule::AllPairs, 1);
  ASSERT_EQ(study.plan_cells().size(), 45u);
  add_people(study, 4, 1);
  EXPECT_EQ(plan_pairing_rule(plan_state(study)), PairingRule::AllPairs);
  const PlanChange change = update_plan(study, {PlanChangeKind::Extend, {}, {}, {}});
  EXPECT_EQ(change.added.size(), 45u);
  std::set<std::string> pairs;
  for (const auto& [a, b] : change.new_pairings) {
    pairs.insert(code_of(study, a) + "-" + code_of(study, b));
  }
  EXPECT_EQ(pairs, (std::set<std::string>{"P01-P04", "P02-P04", "P03-P04"}));
  EXPECT_EQ(study.plan_cells().size(), 90u);
  EXPECT_EQ(plan_repetitions(plan_state(study)), 1);
}

TEST(PlanExtension, NobodyNewOrNoPlanIsRefusedAndChangesNothing) {
  testing::TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(testing::study_at(path), {});
    add_people(study, 1, 3);
    try {
      update_plan(study, {PlanChangeKind::Extend, {}, {}, {}});
      ADD_FAILURE() << "extended a study without a plan";
    } catch (const StudyError& e) {
      EXPECT_NE(std::string(e.what()).find("no plan yet"), std::string::npos) << e.what();
    }
    write_study_plan(study, PairingRule::Ring, 1);
  }
  const std::string state = testing::study_state(path);
  {
    Study study = Study::open(testing::study_at(path));
    try {
      update_plan(study, {PlanChangeKind::Extend, {}, {}, {}});
      ADD_FAILURE() << "extended a plan nobody joined";
    } catch (const StudyError& e) {
      EXPECT_NE(std::string(e.what()).find("every participant of the study (3) is in the plan"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(testing::study_state(path), state);
}

TEST(Replan, MoreRepetitionsAppendsTheMissingCellsAndKeepsEveryCellThere) {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  add_people(study, 1, 2);
  write_study_plan(study, PairingRule::Ring, 1);
  const auto cells = study.plan_cells();
  ASSERT_EQ(cells.size(), 30u);
  record(study, cells[3], "t1");
  const auto recorded = study.plan_cells();
  const PlanChange change = update_plan(study, {PlanChangeKind::Replan, {}, 2, {}});
  EXPECT_EQ(change.added.size(), 30u);
  EXPECT_TRUE(change.removed.empty());
  EXPECT_EQ(change.kept, 30);
  const auto after = study.plan_cells();
  ASSERT_EQ(after.size(), 60u);
  for (std::size_t i = 0; i < 30; ++i) EXPECT_TRUE(same_cell(after[i], recorded[i]));
  for (std::size_t i = 30; i < 60; ++i) {
    EXPECT_EQ(after[i].repetition, 2);
    EXPECT_EQ(after[i].position, static_cast<int>(i));
  }
}

TEST(Replan, FewerRepetitionsRemovesOnlyCellsWithoutTakes) {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  add_people(study, 1, 2);
  write_study_plan(study, PairingRule::Ring, 3);  // meant 2
  const auto cells = study.plan_cells();
  ASSERT_EQ(cells.size(), 90u);
  const Id take = record(study, cells[0], "t1");
  const PlanChange change = update_plan(study, {PlanChangeKind::Replan, {}, 2, {}});
  EXPECT_TRUE(change.added.empty());
  EXPECT_EQ(change.removed.size(), 30u);
  const auto after = study.plan_cells();
  ASSERT_EQ(after.size(), 60u);
  for (const PlanCell& c : after) EXPECT_LE(c.repetition, 2);
  EXPECT_EQ(study.take(take).plan_cell_id, cells[0].id);
  EXPECT_EQ(study.frame_count(take), 3);
}

TEST(Replan, ACellThatWouldGoWithTakesIsRefusedNamingItAndItsTakes) {
  testing::TempDir dir;
  const auto path = dir / "s.pairlab";
  Id cell = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    add_people(study, 1, 2);
    write_study_plan(study, PairingRule::Ring, 2);
    for (const PlanCell& c : study.plan_cells()) {
      if (c.repetition == 2 && !cell) cell = c.id;
    }
    record(study, study.plan_cell(cell), "P01-P02-RR-high-r2-t1");
  }
  const std::string state = testing::study_state(path);
  {
    Study study = Study::open(testing::study_at(path));
    try {
      update_plan(study, {PlanChangeKind::Replan, {}, 1, {}});
      ADD_FAILURE() << "a cell with a take was re-planned away";
    } catch (const StudyError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("cannot re-plan for up to 1 repetition: 1 cell it would remove has "
                             "takes: cell " +
                             std::to_string(cell)),
                std::string::npos)
          << message;
      EXPECT_NE(message.find("take P01-P02-RR-high-r2-t1"), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos);
    }
    EXPECT_THROW(study.delete_plan_cells({cell}), StudyError);
  }
  EXPECT_EQ(testing::study_state(path), state);
}

TEST(Replan, ThePapersPlanKeepsItsTotalAndGrowsToTheWholeGrid) {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  add_people(study, 1, 22);
  write_study_plan(study, PairingRule::Ring, 2);
  EXPECT_THROW(update_plan(study, {PlanChangeKind::Replan, {}, 2, {}}), StudyError);  // as it is
  EXPECT_EQ(study.plan_cells().size(), 636u);
  const PlanChange change = update_plan(study, {PlanChangeKind::Replan, {}, 3, {}});
  EXPECT_EQ(change.added.size(), 990u - 636u);
  EXPECT_EQ(study.plan_cells().size(), 990u);
  // And back: the cells without takes go again.
  update_plan(study, {PlanChangeKind::Replan, {}, 2, {}});
  EXPECT_EQ(study.plan_cells().size(), 636u);
}

TEST(DeleteParticipant, AnUnusedParticipantGoesWithTheirPairingsAndCells) {
  testing::TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  const auto people = add_people(study, 1, 3);
  write_study_plan(study, PairingRule::Ring, 1);  // P01-P02, P02-P03, P03-P01
  const PlanCell first = study.plan_cells()[0];
  ASSERT_EQ(code_of(study, study.pairing(first.pairing_id).participant_a), "P01");
  record(study, first, "t1");
  const auto removed = study.delete_participant(people[2]);
  EXPECT_EQ(removed.pairings, 2);
  EXPECT_EQ(removed.plan_cells, 30);
  EXPECT_FALSE(study.find_participant("P03"));
  ASSERT_EQ(study.pairings().size(), 1u);
  EXPECT_EQ(study.plan_cells().size(), 15u);
  EXPECT_TRUE(same_cell(study.plan_cell(first.id), study.plan_cells()[0]));
  EXPECT_EQ(study.takes().size(), 1u);
}

TEST(DeleteParticipant, AParticipantWithTakesIsRefusedNamingTheTakes) {
  testing::TempDir dir;
  const auto path = dir / "s.pairlab";
  std::vector<Id> people;
  {
    Study study = Study::create(testing::study_at(path), {});
    people = add_people(study, 1, 3);
    write_study_plan(study, PairingRule::Ring, 1);
    record(study, study.plan_cells()[0], "P01-P02-RR-high-r1-t1");
  }
  const std::string state = testing::study_state(path);
  {
    Study study = Study::open(testing::study_at(path));
    for (Id id : {people[0], people[1]}) {
      try {
        study.delete_participant(id);
        ADD_FAILURE() << "deleted a participant with a take";
      } catch (const StudyError& e) {
        EXPECT_NE(
            std::string(e.what()).find("participant P0" + std::to_string(id == people[0] ? 1 : 2) +
                                       " cannot be deleted: 1 take names them "
                                       "(P01-P02-RR-high-r1-t1)"),
            std::string::npos)
            << e.what();
      }
    }
    EXPECT_THROW(study.delete_participant(999), StudyError);
  }
  EXPECT_EQ(testing::study_state(path), state);
}

}  // namespace
}  // namespace pairlab
