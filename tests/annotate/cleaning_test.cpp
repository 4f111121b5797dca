#include "annotate/cleaning.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/annotate/fist_bump.h"

namespace pairlab::annotate {
namespace {

using testing::FistBump;
using testing::make_fist_bump;

const Layout& kinect() {
  return kinect_v2_layout();
}
int joint(const char* name) {
  return kinect().index_of(name);
}

TEST(Cleaning, SwapPersonsExchangesAAndB) {
  const auto frames = make_fist_bump({});
  const auto swapped = swap_persons(frames);
  ASSERT_EQ(swapped.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(swapped[k].a, frames[k].b);
    EXPECT_EQ(swapped[k].b, frames[k].a);
    EXPECT_EQ(swapped[k].index, frames[k].index);
  }
  EXPECT_EQ(swap_persons(swapped), frames);
}

TEST(Cleaning, SwapOnATakeWithOnePersonIsRefused) {
  FistBump spec;
  spec.with_b = false;
  try {
    swap_persons(make_fist_bump(spec));
    FAIL() << "swap accepted a one-person take";
  } catch (const CleaningError& e) {
    EXPECT_NE(std::string(e.what()).find("only one person"), std::string::npos) << e.what();
  }
}

TEST(Cleaning, TrimKeepsTheOriginalFrameNumbers) {
  const auto frames = make_fist_bump({});
  const auto kept = trim(frames, 10, 19);
  ASSERT_EQ(kept.size(), 10u);
  EXPECT_EQ(kept.front().index, 10);
  EXPECT_EQ(kept.back().index, 19);
  EXPECT_EQ(kept.front(), frames[10]);
  // A second trim uses the same numbering.
  EXPECT_EQ(trim(kept, 12, 12).front(), frames[12]);
}

TEST(Cleaning, TrimEndBeforeStartOrOutsideTheTakeIsRefused) {
  const auto frames = make_fist_bump({});
  EXPECT_THROW(trim(frames, 20, 10), CleaningError);
  EXPECT_THROW(trim(frames, -1, 10), CleaningError);
  EXPECT_THROW(trim(frames, 0, 90), CleaningError);
}

TEST(Cleaning, FillGapsInterpolatesShortGapsAndLeavesLongOnesUntracked) {
  auto frames = make_fist_bump({});
  const int hand = joint("HandRight");
  const auto truth = frames;
  for (int f = 30; f < 33; ++f) frames[f].a.state[hand] = JointState::NotTracked;  // 3 frames
  for (int f = 50; f < 60; ++f) frames[f].a.state[hand] = JointState::NotTracked;  // 10 frames
  for (int f = 0; f < 2; ++f) frames[f].b.state[hand] = JointState::NotTracked;    // at the start
  const auto filled = fill_gaps(kinect(), frames, 5);
  for (int f = 30; f < 33; ++f) {
    ASSERT_EQ(filled[f].a.state[hand], JointState::Inferred) << f;
    // Linear between frames 29 and 33.
    const Eigen::Vector3f expected =
        truth[29].a.position.col(hand) +
        (f - 29) / 4.0f * (truth[33].a.position.col(hand) - truth[29].a.position.col(hand));
    EXPECT_LT((filled[f].a.position.col(hand) - expected).norm(), 1e-5f) << f;
  }
  for (int f = 50; f < 60; ++f) EXPECT_EQ(filled[f].a.state[hand], JointState::NotTracked) << f;
  for (int f = 0; f < 2; ++f) EXPECT_EQ(filled[f].b.state[hand], JointState::NotTracked) << f;
  EXPECT_EQ(filled[40], frames[40]);
}

TEST(Cleaning, FillGapsWithAMaxGapBelowOneIsRefused) {
  EXPECT_THROW(fill_gaps(kinect(), make_fist_bump({}), 0), CleaningError);
}

double rms_error(const std::vector<Frame>& a, const std::vector<Frame>& truth, int j) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sum += (a[k].a.position.col(j) - truth[k].a.position.col(j)).squaredNorm();
  }
  return std::sqrt(sum / a.size());
}

TEST(Cleaning, SavitzkyGolayKeepsStraightMotionAndCutsJitter) {
  // Straight-line motion at constant speed survives a quadratic fit exactly.
  std::vector<Frame> line = make_fist_bump({});
  const int hand = joint("HandLeft");
  for (auto& f : line) f.a.position.col(hand) = Eigen::Vector3f(0.01f * f.index, 0.5f, 3.0f);
  SmoothingParameters sg;
  const auto smoothed_line = smooth(kinect(), line, sg);
  EXPECT_LT(rms_error(smoothed_line, line, hand), 1e-5);

  FistBump noisy;
  noisy.jitter_m = 0.01;
  const auto truth = make_fist_bump({});
  const auto frames = make_fist_bump(noisy);
  const int right = joint("HandRight");
  EXPECT_LT(rms_error(smooth(kinect(), frames, sg), truth, right),
            0.7 * rms_error(frames, truth, right));
}

TEST(Cleaning, OneEuroCutsJitterOfAStillPerson) {
  FistBump noisy;
  noisy.jitter_m = 0.01;
  noisy.contact = 500;  // nobody moves within the take
  const auto truth = [] {
    FistBump s;
    s.contact = 500;
    return make_fist_bump(s);
  }();
  const auto frames = make_fist_bump(noisy);
  SmoothingParameters euro;
  euro.filter = "one-euro";
  const int head = joint("Head");
  EXPECT_LT(rms_error(smooth(kinect(), frames, euro), truth, head),
            0.6 * rms_error(frames, truth, head));
}

TEST(Cleaning, SmoothingLeavesUntrackedJointsUntracked) {
  auto frames = make_fist_bump({});
  frames[20].a.state[joint("Head")] = JointState::NotTracked;
  const auto out = smooth(kinect(), frames, {});
  EXPECT_EQ(out[20].a.state[joint("Head")], JointState::NotTracked);
}

TEST(Cleaning, SmoothingParametersRoundTripAndBadOnesAreNamed) {
  SmoothingParameters p;
  p.filter = "one-euro";
  p.beta = 0.25;
  EXPECT_DOUBLE_EQ(SmoothingParameters::from_json(p.to_json()).beta, 0.25);
  try {
    SmoothingParameters::from_json(R"({"filter":"savitzky-golay","window":4})");
    FAIL();
  } catch (const CleaningError& e) {
    EXPECT_NE(std::string(e.what()).find("window"), std::string::npos);
  }
  EXPECT_THROW(SmoothingParameters::from_json(R"({"filter":"kalman"})"), CleaningError);
  EXPECT_THROW(SmoothingParameters::from_json("not json"), CleaningError);
}

TEST(Cleaning, MirrorMovesTheRightHandToTheLeftAndTwiceIsTheOriginal) {
  const auto frames = make_fist_bump({});
  const auto once = mirror(kinect(), frames, 0.0f);
  const Frame& f = frames[10];
  const Frame& m = once[10];
  const Eigen::Vector3f right = f.a.position.col(joint("HandRight"));
  const Eigen::Vector3f left_after = m.a.position.col(joint("HandLeft"));
  EXPECT_FLOAT_EQ(left_after.x(), -right.x());
  EXPECT_FLOAT_EQ(left_after.y(), right.y());
  EXPECT_FLOAT_EQ(left_after.z(), right.z());
  const auto twice = mirror(kinect(), once, 0.0f);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    for (int j = 0; j < kinect().joint_count(); ++j) {
      EXPECT_LT((twice[k].a.position.col(j) - frames[k].a.position.col(j)).norm(), 1e-6f);
    }
  }
}

TEST(Cleaning, ReplayAppliesActiveStepsInOrder) {
  const auto frames = make_fist_bump({});
  std::vector<CleaningStep> steps = {trim_step(5, 40), swap_persons_step(), mirror_step()};
  steps[2].active = false;
  const auto out = replay(kinect(), frames, steps);
  ASSERT_EQ(out.size(), 36u);
  EXPECT_EQ(out.front().index, 5);
  EXPECT_EQ(out.front().a, frames[5].b);
}

TEST(Cleaning, UnknownOperationOrParametersAreRefused) {
  const auto frames = make_fist_bump({});
  CleaningStep bad;
  bad.operation = "sharpen";
  EXPECT_THROW(apply_step(kinect(), frames, bad), CleaningError);
  CleaningStep missing;
  missing.operation = kTrim;
  missing.parameters = R"({"start": 3})";
  try {
    apply_step(kinect(), frames, missing);
    FAIL();
  } catch (const CleaningError& e) {
    EXPECT_NE(std::string(e.what()).find("'end'"), std::string::npos) << e.what();
  }
}

TEST(Cleaning, MirrorAndSwapChangeTheHandLabelsOfTheAnnotationView) {
  Annotation a;
  a.hand_a = Hand::Right;
  a.hand_b = Hand::Both;
  a.contact_frame = 40;
  const auto mirrored_view = cleaned_view(a, {mirror_step()});
  EXPECT_EQ(mirrored_view.hand_a, Hand::Left);
  EXPECT_EQ(mirrored_view.hand_b, Hand::Both);
  const auto swapped_view = cleaned_view(a, {swap_persons_step()});
  EXPECT_EQ(swapped_view.hand_a, Hand::Both);
  EXPECT_EQ(swapped_view.hand_b, Hand::Right);
  EXPECT_EQ(swapped_view.contact_frame, 40);
}

}  // namespace
}  // namespace pairlab::annotate
