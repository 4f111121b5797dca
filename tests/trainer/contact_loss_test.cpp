// The contact terms (trainer/contact_loss.h) see the contact the metrics count, and the timing
// term is small when the generated hands meet at the true frame and grows with the miss.
#include "trainer/contact_loss.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dataset/layout.h"
#include "tests/trainer/sim_clips.h"
#include "trainer/contact_frame.h"
#include "trainer/features.h"
#include "trainer/method.h"
#include "trainer/method_type.h"

namespace pairlab::trainer {
namespace {

TEST(ContactTerms, AnEncodedClipCarriesTheContactFrameTheMetricsCount) {
  const Layout& layout = kinect_v2_layout();
  const std::vector<Clip> clips = testing::simulated_clips(6);
  const Normalisation norm = compute_normalisation(layout, Representation::Relative, clips);
  for (const Clip& clip : clips) {
    const EncodedClip e = encode_clip(layout, norm, clip);
    EXPECT_EQ(e.contact_frame, clip_contact_frame(layout, clip, clip.target)) << clip.take_key;
    ASSERT_GE(e.contact_frame, 0) << clip.take_key;
    const std::vector<MeetingHands> pairs = meeting_hands(clip.input_hand, clip.target_hand);
    ASSERT_EQ(e.contact_joints.size(), pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      EXPECT_EQ(e.contact_joints[k],
                pairs[k].b == Hand::Left ? layout.hand_left : layout.hand_right);
    }
    // Its true distance is the metric's, smallest at the contact frame.
    const int f = e.contact_frame;
    EXPECT_NEAR(e.contact_distance[f],
                named_hands_distance(layout, clip.input[f], clip.target[f], clip.input_hand,
                                     clip.target_hand),
                1e-6);
    for (int g = 0; g < e.frames(); ++g) {
      if (!std::isfinite(e.contact_distance[g])) continue;
      EXPECT_GE(e.contact_distance[g], e.contact_distance[f]);
    }
  }
}

// The timing term's loss of one joint B (its hand) at distance distance(frame) along x from A's
// still hand, against the true contact frame `truth`.
template <class Distance>
double timing_loss_of(Distance distance, double truth, double temperature_m = 0.02) {
  const int steps = 30;
  const Tree tree{{-1}, {0}};
  const Vec<double> mean = Vec<double>::Zero(3), stdev = Vec<double>::Ones(3);
  Mat<double> generated = Mat<double>::Zero(3, steps);
  for (int t = 0; t < steps; ++t) generated(0, t) = distance(t + 1);
  Targets<double> targets;
  targets.rep = targets.rep_mask = Mat<double>::Zero(3, steps);
  targets.contact_joints = {{0}};
  targets.contact_frame = {truth};
  targets.contact_a = Mat<double>::Zero(6, steps);
  targets.contact_known = Mat<double>::Ones(1, steps);
  targets.contact_distance = Mat<double>::Zero(1, steps);
  targets.contact_near_weight = Mat<double>::Zero(1, steps);
  LossSpec spec;
  spec.w_rep = spec.w_abs = 0.0;
  spec.w_contact = 1.0;
  spec.contact_temperature_m = temperature_m;
  Mat<double> grad, scratch;
  return sequence_loss(spec, tree, mean, stdev, generated, targets, count_known(targets), grad,
                       scratch);
}

// B's hand moving past A's still hand, closest at `closest`.
double timing_loss(int closest, double truth) {
  return timing_loss_of([closest](int f) { return 0.01 * std::abs(f - closest) + 0.02; }, truth);
}

TEST(ContactTerms, TheTimingTermIsNearZeroWhenTheHandsMeetAtTheTrueFrameAndGrowsWithTheMiss) {
  EXPECT_LT(timing_loss(12, 12.0), 1e-4);
  EXPECT_GT(timing_loss(15, 12.0), 0.05);  // 3 frames late: (3 / 10)² ≈ 0.09, as 3 early
  EXPECT_GT(timing_loss(19, 12.0), timing_loss(15, 12.0));
  EXPECT_NEAR(timing_loss(15, 12.0), timing_loss(9, 12.0), 0.05 * timing_loss(15, 12.0));
}

// A held contact: the hands' distance within 1.5 cm of its lowest over frames 8-24, lowest at 22.
// At the timing term's 2 cm the soft closest frame is the middle of the hold, so a model whose
// hands meet at the true frame is told it misses; at 5 mm it is near the true lowest frame.
// The temperature is the run's hyper-parameter, which the method's loss takes.
TEST(ContactTerms, ACoolerTemperatureFindsTheLowestFrameOfAHeldContact) {
  const auto held = [](int f) {
    if (f < 8 || f > 24) return 0.05 + 0.01 * std::min(std::abs(f - 8), std::abs(f - 24));
    return f == 22 ? 0.02 : 0.035;
  };
  EXPECT_GT(timing_loss_of(held, 22.0, 0.02), 0.1);  // a third of the hold early, or more
  EXPECT_LT(timing_loss_of(held, 22.0, 0.005), 0.5 * timing_loss_of(held, 22.0, 0.02));
  EXPECT_LT(timing_loss_of(held, 22.0, 0.001), timing_loss_of(held, 22.0, 0.005));

  HyperParameters h = default_hyperparameters(method_from_code("proposed"));
  h.contact_temperature_m = 0.005;
  EXPECT_DOUBLE_EQ(method_type(method_from_code("proposed")).loss(h).contact_temperature_m, 0.005);
  EXPECT_EQ(HyperParameters::from_json(h.to_json()).contact_temperature_m, 0.005);
  // Stored only when not the 2 cm every run before it trained with.
  EXPECT_EQ(HyperParameters{}.to_json().find("contact_temperature_m"), std::string::npos);
}

}  // namespace
}  // namespace pairlab::trainer
