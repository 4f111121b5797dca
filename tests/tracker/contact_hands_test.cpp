// The hands at the fist bump on the clothed body the tracker never trained on: the arm that
// reaches out from the side away from the sensor leaves its trunk behind the trunk's rim and
// touches the partner only at the fist; it must stay its own person's arm.
#include <gtest/gtest.h>

#include "dataset/layout.h"
#include "sim/body_model.h"
#include "tests/tracker/tracker_support.h"
#include "tracker/evaluation.h"

namespace pairlab::tracker {
namespace {

using testing::built_tracker;

std::vector<int> hands_of(Hand hand) {
  if (hand == Hand::Both) return {sim::kHandLeft, sim::kHandRight};
  return {hand == Hand::Left ? sim::kHandLeft : sim::kHandRight};
}

// The contact frame of take 2 of the default evaluation (seed 1000): A's far arm reaches out to
// B (the whole arm was B's, A's hand 48 cm off, before pieces were joined across the far arm's
// depth step). Tracked from 10 frames before the contact, as a session would. Measured: A's
// hand 3.4 cm off, B's (its fist half behind A's) 12.3 cm (10.7 cm before the joints were put
// inside their limbs, tracker/limb_depth.h: the fist's depth comes from its own forearm).
TEST(ContactHands, TheFarArmReachingOutStaysItsOwnPersonsAtTheContact) {
  const sim::TakeScenario scenario = evaluation_scenario(1000, 2);
  const sim::SimulatedTake take = sim::simulate_take(scenario);
  const std::vector<TrackedBody> bodies = testing::tracked_up_to_the_contact(scenario, take, 10);
  const Frame& truth = take.truth[static_cast<std::size_t>(take.contact_frame)];
  ASSERT_EQ(bodies.size(), 2u);
  const Layout& layout = kinect_v2_layout();
  int checked = 0;
  for (const TrackedBody& body : bodies) {
    const auto c = body_centre(body.pose);
    ASSERT_TRUE(c);
    const bool is_a = (*c - truth.a.position.col(sim::kSpineMid)).norm() <
                      (*c - truth.b.position.col(sim::kSpineMid)).norm();
    const Pose& person = is_a ? truth.a : truth.b;
    for (int j : hands_of(is_a ? take.hands.a : take.hands.b)) {
      ASSERT_TRUE(body.pose.known(j)) << layout.joints[static_cast<std::size_t>(j)];
      EXPECT_LT((body.pose.position.col(j) - person.position.col(j)).norm(), 0.15)
          << (is_a ? "A's " : "B's ") << layout.joints[static_cast<std::size_t>(j)];
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

}  // namespace
}  // namespace pairlab::tracker
