#include <gtest/gtest.h>

#include "dataset/layout.h"
#include "sim/stream.h"
#include "sim_support.h"

namespace pairlab::sim {
namespace {

using testing::joint;
using testing::person;
using testing::study_people;

TEST(PerformerStream, PlaysTakeAfterTakeWithoutJumps) {
  PerformerStream stream(study_people()[0], study_people()[1], testing::kStudySeed,
                         testing::no_noise());
  Frame previous_truth;
  int takes_seen = 1;
  for (int i = 0; i < 800; ++i) {
    const Frame frame = stream.next();
    EXPECT_EQ(frame.index, i);
    EXPECT_DOUBLE_EQ(frame.time_s, i / 30.0);
    EXPECT_EQ(stream.truth().index, i);
    if (i > 0) {
      for (int who = 0; who < 2; ++who) {
        for (int j = 0; j < kJoints; ++j) {
          const double step =
              (joint(person(stream.truth(), who), j) - joint(person(previous_truth, who), j))
                  .norm();
          ASSERT_LT(step, 0.2) << "frame " << i << " joint " << j;
          // Between takes both stand idle: only sway moves them.
          if (stream.frame_in_take() == 0) {
            ASSERT_LT(step, 0.01) << "take boundary at frame " << i << " joint " << j;
          }
        }
      }
    }
    if (stream.frame_in_take() == 0 && i > 0) ++takes_seen;
    previous_truth = stream.truth();
  }
  EXPECT_EQ(takes_seen, stream.takes_started());
  EXPECT_GE(stream.takes_started(), 5);
  EXPECT_EQ(stream.frames_emitted(), 800);
  EXPECT_EQ(stream.body(0).bone_lengths(),
            body_of(study_people()[0], testing::kStudySeed).bone_lengths());
}

TEST(PerformerStream, CyclesThroughTheConditions) {
  PerformerStream stream(study_people()[3], study_people()[4], testing::kStudySeed,
                         testing::no_noise());
  std::vector<std::string> seen;
  while (stream.takes_started() <= 16) {
    stream.next();
    if (stream.frame_in_take() == 0) {
      seen.push_back(stream.condition().hands.code() + "-" +
                     height_code(stream.condition().height) + "-" +
                     std::to_string(stream.condition().repetition));
    }
  }
  ASSERT_GE(seen.size(), 16u);
  EXPECT_EQ(seen[0], "RR-high-1");
  EXPECT_EQ(seen[1], "RR-middle-1");
  EXPECT_EQ(seen[3], "RL-high-1");
  EXPECT_EQ(seen[14], "BB-low-1");
  EXPECT_EQ(seen[15], "RR-high-2");
}

TEST(PerformerStream, SameSeedSameStream) {
  PerformerStream one(study_people()[5], study_people()[6], 3);
  PerformerStream two(study_people()[5], study_people()[6], 3);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(one.next() == two.next()) << "frame " << i;
}

}  // namespace
}  // namespace pairlab::sim
