// Suggestions measured against the performer simulator's ground truth (the full demo-plan
// measurement is bench/annotate_bench.cpp; this is a sample of it that a regression would
// fail).
#include <gtest/gtest.h>

#include <cmath>

#include "annotate/agreement.h"
#include "annotate/records.h"
#include "annotate/suggest.h"
#include "dataset/plan.h"
#include "sim/body.h"
#include "sim/performer.h"
#include "tests/annotate/study_fixture.h"

namespace pairlab::annotate {
namespace {

// Every `stride`-th cell of the demo plan (22 participants, ring pairing, 636 cells, seed 1).
std::vector<sim::SimulatedTake> demo_sample(int stride, const sim::NoiseModel& noise = {}) {
  const auto people = sim::simulated_participants(22, 1);
  const Plan plan = make_plan(PlanRule{});
  const auto grid = condition_grid();
  std::vector<sim::SimulatedTake> takes;
  for (std::size_t k = 0; k < plan.cells.size(); k += stride) {
    const auto& cell = plan.cells[k];
    const auto& pairing = plan.pairings[cell.pairing];
    const Condition& c = grid[cell.condition];
    takes.push_back(sim::simulate_cell(people[pairing.a], people[pairing.b], c.hands, c.height,
                                       cell.repetition, 1, noise));
  }
  return takes;
}

struct Score {
  double contact_within_2 = 0;
  double hands_correct = 0;
};

Score score(const std::vector<sim::SimulatedTake>& takes) {
  int within = 0, hands = 0;
  for (const auto& take : takes) {
    const auto s = suggest(kinect_v2_layout(), take.frames);
    if (s.contact && std::abs(s.contact->frame - take.contact_frame) <= 2) ++within;
    if (s.hand_a && s.hand_b && s.hand_a->hand == take.hands.a && s.hand_b->hand == take.hands.b)
      ++hands;
  }
  const double n = static_cast<double>(takes.size());
  return {within / n, hands / n};
}

TEST(SuggestOnSimulatedTakes, ContactFramesAndHandsMatchTheSimulatorsTruth) {
  // A quarter of the plan (159 takes, every condition). The 95% target is measured on all 636
  // takes by the benchmark; this sample guards against regressions.
  const Score s = score(demo_sample(4));
  EXPECT_GE(s.contact_within_2, 0.93);
  EXPECT_GE(s.hands_correct, 0.98);
}

TEST(SuggestOnSimulatedTakes, FrequentTrackingLossesStillGiveMostContactFrames) {
  sim::NoiseModel lossy;
  lossy.tracking_loss_per_s = 0.5;  // ten times the default
  const Score s = score(demo_sample(16, lossy));
  EXPECT_GE(s.contact_within_2, 0.85);
  EXPECT_GE(s.hands_correct, 0.95);
}

TEST(SuggestOnSimulatedTakes, NoiseFreeTakesGiveTheExactContactFrame) {
  sim::NoiseModel off;
  off.enabled = false;
  for (const auto& take : demo_sample(40, off)) {
    const auto s = suggest(kinect_v2_layout(), take.frames);
    ASSERT_TRUE(s.contact);
    EXPECT_NEAR(s.contact->frame, take.contact_frame, 1) << take.hands.code();
  }
}

using SuggestAgainstTruthInAStudy = testing::StudyTest;

TEST_F(SuggestAgainstTruthInAStudy, AgreementWithTheSimulatorAnnotator) {
  const auto takes = demo_sample(32);
  for (std::size_t k = 0; k < takes.size(); ++k) {
    Take take;
    take.key = "S" + std::to_string(k);
    take.participant_a = a_;
    take.participant_b = b_;
    take.hands = takes[k].hands;
    const Id id = study().add_take(take, takes[k].frames);
    Annotation truth = sim::truth_annotation(takes[k]);
    truth.take_id = id;
    save_annotation(study(), truth, /*allow_reserved=*/true);
    save_annotation(study(),
                    suggestion_annotation(id, suggest(kinect_v2_layout(), takes[k].frames)),
                    /*allow_reserved=*/true);
  }
  const Agreement a = agreement(study(), {}, kSimulatorAnnotator, kSuggestionAnnotator);
  EXPECT_EQ(a.takes, static_cast<int>(takes.size()));
  EXPECT_GE(a.contact_within_tolerance, 0.85);
  EXPECT_LT(a.contact_mean_abs_diff, 2.0);
  EXPECT_GT(a.kappa_hands, 0.9);
}

}  // namespace
}  // namespace pairlab::annotate
