// Grid coverage, the one rule `pairlab info` prints and the studio's Grid page shows
// (dataset/grid_summary.h): complete recorded or imported takes per hand combination x height,
// against the plan's cells; generated and unfinished takes do not count.
#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/grid_summary.h"
#include "dataset/plan.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

TEST(GridCoverage, CountsCompleteTakesAgainstPlannedCellsPerHandsAndHeight) {
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  const auto [a, b] = testing::add_two_participants(study);
  write_study_plan(study, PairingRule::Ring, 1);
  // RL-high (index 1, 0): one complete take in a plan cell, one without a cell (imported),
  // one generated and one interrupted that must not count.
  Take take = testing::sample_take("t1", a, b);
  for (const PlanCell& cell : study.plan_cells()) {
    const Condition c = study.condition(cell.condition_id);
    if (c.hands.code() == "RL" && c.height == Height::High) {
      take.plan_cell_id = cell.id;
      break;
    }
  }
  ASSERT_TRUE(take.plan_cell_id);
  const Id real = study.add_take(take, testing::sample_frames(5));
  Take loose = testing::sample_take("t2", a, b);
  loose.source = TakeSource::Import;
  study.add_take(loose, testing::sample_frames(5));
  Take generated = testing::sample_take("t3", a, b);
  generated.source = TakeSource::Generated;
  generated.generated_from_take = real;
  study.add_take(generated, testing::sample_frames(5));
  Take cut = testing::sample_take("t4", a, b);
  const Id cut_id = study.begin_take(cut);
  study.set_take_status(cut_id, TakeStatus::Interrupted);

  const GridSummary g = summarize_grid(study);
  EXPECT_EQ(g.coverage[1][0].complete_takes, 2);
  EXPECT_EQ(g.coverage[1][0].planned_cells, 2);  // two pairings, one repetition
  EXPECT_EQ(g.coverage[0][0].complete_takes, 0);
  EXPECT_EQ(g.coverage[0][0].planned_cells, 2);
  EXPECT_EQ(g.by_hands[1].complete_takes, 2);
  EXPECT_EQ(g.by_height[0].complete_takes, 2);
  EXPECT_EQ(g.total.complete_takes, 2);
  EXPECT_EQ(g.total.counts.cells(), 30);
  EXPECT_EQ(g.total.counts.takes, 1);  // takes of plan cells (the loose one has none)
}

}  // namespace
}  // namespace pairlab
