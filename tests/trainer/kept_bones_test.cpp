// The kept-bones output stage (trainer/kept_bones.h) on a trained model's generated clips.
#include <gtest/gtest.h>

#include "dataset/errors.h"
#include "sim_clips.h"
#include "trainer/features.h"
#include "trainer/generator.h"
#include "trainer/method_type.h"
#include "trainer/train.h"

namespace pairlab::trainer {
namespace {

HyperParameters quick(bool keep_bones, bool symmetric = false) {
  HyperParameters h;
  h.hidden = 16;
  h.epochs = 2;
  h.batch = 4;
  h.keep_bones = keep_bones;
  h.symmetric_bones = symmetric;
  return h;
}

float bone_length(const Layout& layout, const Pose& p, int j) {
  return (p.position.col(j) - p.position.col(layout.parent[j])).norm();
}

// The largest difference (metres) between a bone of any generated frame and that bone in the
// first generated frame (the start pose ŷ_0).
float largest_bone_change(const Layout& layout, const std::vector<Pose>& poses) {
  float largest = 0.0f;
  for (const Pose& p : poses) {
    for (int j = 0; j < layout.joint_count(); ++j) {
      const int parent = layout.parent[j];
      if (parent < 0 || !p.known(j) || !p.known(parent)) continue;
      const float now = (p.position.col(j) - p.position.col(parent)).norm();
      const float first =
          (poses.front().position.col(j) - poses.front().position.col(parent)).norm();
      largest = std::max(largest, std::abs(now - first));
    }
  }
  return largest;
}

TEST(KeptBones, EveryGeneratedFrameHasTheStartPosesBones) {
  const std::vector<Clip> clips = testing::simulated_clips(8);
  const Layout& layout = layout_by_name("kinect_v2");
  for (Method m : {method_from_code("proposed"), method_from_code("no-residual")}) {
    const TrainResult kept = train_model(m, "kinect_v2", clips, quick(true));
    const TrainResult free = train_model(m, "kinect_v2", clips, quick(false));
    for (StartPose start : {StartPose::TrueFirstFrame, StartPose::MeanPose}) {
      const auto poses = generate_clip(kept.model, clips[3], start);
      ASSERT_EQ(poses.size(), clips[3].input.size());
      // Float precision on bones of 5-50 cm, across the whole clip.
      EXPECT_LT(largest_bone_change(layout, poses), 2e-5f)
          << method_code(m) << " " << start_pose_code(start);
      // Without the stage the network's bones wander: the check above is not empty.
      EXPECT_GT(largest_bone_change(layout, generate_clip(free.model, clips[3], start)), 1e-3f)
          << method_code(m) << " " << start_pose_code(start);
    }
  }
}

// A sensor's start pose has each bone off by its noise: with symmetric lengths a left or right
// bone of every generated frame, the first one included, is the mean of that bone and its mirror
// in the start pose, so the bones still do not change across the clip.
TEST(KeptBones, SymmetricBonesAreTheMeanOfEachLeftRightPairInEveryFrame) {
  std::vector<Clip> clips = testing::simulated_clips(8);
  const Layout& layout = layout_by_name("kinect_v2");
  const int elbow = layout.index_of("ElbowLeft");
  // The start pose's left forearm 3 cm longer than its right one, as a sensor's noise makes it.
  Pose& start = clips[3].target.front();
  const Eigen::Vector3f forearm =
      start.position.col(layout.index_of("WristLeft")) - start.position.col(elbow);
  const float longer =
      bone_length(layout, start, layout.index_of("WristRight")) + 0.03f - forearm.norm();
  for (int j : {layout.index_of("WristLeft"), layout.index_of("HandLeft"),
                layout.index_of("HandTipLeft"), layout.index_of("ThumbLeft")}) {
    start.position.col(j) += longer * forearm.normalized();
  }
  const TrainResult r =
      train_model(method_from_code("proposed"), "kinect_v2", clips, quick(true, true));
  const auto poses = generate_clip(r.model, clips[3], StartPose::TrueFirstFrame);
  EXPECT_LT(largest_bone_change(layout, poses), 2e-5f);
  int pairs = 0;
  for (int j = 0; j < layout.joint_count(); ++j) {
    const int m = layout.mirror[j];
    if (layout.parent[j] < 0 || m == j || !start.known(j) || !start.known(layout.parent[j]) ||
        !start.known(m) || !start.known(layout.parent[m]))
      continue;
    const float mean = (bone_length(layout, start, j) + bone_length(layout, start, m)) / 2;
    EXPECT_NEAR(bone_length(layout, poses.front(), j), mean, 2e-5f) << layout.joints[j];
    EXPECT_NEAR(bone_length(layout, poses.back(), j), mean, 2e-5f) << layout.joints[j];
    ++pairs;
  }
  EXPECT_GE(pairs, 16);  // the arms' and legs' bones of both sides
  // The forearms' lengths differed by 3 cm and are one now: the check is not empty.
  const int wrist = layout.index_of("WristLeft"), right = layout.index_of("WristRight");
  EXPECT_GT(std::abs(bone_length(layout, start, wrist) - bone_length(layout, start, right)), 0.02f);
  EXPECT_NEAR(bone_length(layout, poses.back(), wrist), bone_length(layout, poses.back(), right),
              2e-5f);
}

// Live generation and training see the same frames: the step-by-step generator applies the
// stage where the batched forward of training does, before ŷ is fed back (with symmetric
// lengths too: the first frame is shown with them but fed back as it is, as in training).
TEST(KeptBones, LiveGenerationMatchesTheBatchedForwardUsedInTraining) {
  const std::vector<Clip> clips = testing::simulated_clips(8);
  const Layout& layout = layout_by_name("kinect_v2");
  for (const bool symmetric : {false, true}) {
    const TrainResult r =
        train_model(method_from_code("proposed"), "kinect_v2", clips, quick(true, symmetric));
    const auto bones = kept_bones_of(r.model);
    ASSERT_NE(bones, nullptr);
    const EncodedClip e = encode_clip(layout, r.model.norm, clips[2]);
    SequenceNet<float> net(r.model.net_shape());
    SequenceNet<float>::Tape tape;
    const int T = e.frames() - 1;
    net.resize(tape, 1, T);
    net.forward(net.view(r.model.parameters.data()), tape, e.input.rightCols(T), e.start_true,
                r.model.norm.step_scale, bones.get());
    Generator g(r.model);
    g.reset(clips[2].target[0], StartPose::TrueFirstFrame);
    g.step(clips[2].input[0]);
    Pose expected(layout.joint_count());
    for (int t = 0; t < T; ++t) {
      const Pose& p = g.step(clips[2].input[t + 1]);
      decode_output(layout, r.model.norm, tape.output.col(t), expected);
      ASSERT_LT((p.position - expected.position).cwiseAbs().maxCoeff(), 1e-4f)
          << "step " << t << (symmetric ? " symmetric" : "");
    }
  }
}

TEST(KeptBones, AModelOfTheAbsoluteRepresentationIsLeftAsItIs) {
  Model model;
  model.method = method_from_code("lstm-abs");
  model.norm.representation = Representation::Absolute;
  model.hyper.keep_bones = true;
  EXPECT_EQ(kept_bones_of(model), nullptr);
  model.method = method_from_code("proposed");
  model.norm.representation = Representation::Relative;
  model.hyper.keep_bones = false;
  EXPECT_EQ(kept_bones_of(model), nullptr);
}

TEST(KeptBones, IsStoredInTheHyperParametersOnlyWhenOn) {
  HyperParameters h;
  EXPECT_EQ(h.to_json().find("keep_bones"), std::string::npos);
  h.keep_bones = true;
  EXPECT_TRUE(HyperParameters::from_json(h.to_json()).keep_bones);
  EXPECT_THROW(HyperParameters::from_json(R"({"keep_bones": 1})"), RefusedInput);
}

// On for the proposed method (the sixth session's measurements: lstm-rel and no-residual lost
// RMSE and the contact frame with it and the timing term it brings on large studies); a run or
// model stored before reads as the stage it was trained with, each bone its own length.
TEST(KeptBones, SymmetricLengthsAreTheProposedMethodsDefaultAndStoredOnlyWhenOn) {
  for (Method m : all_methods()) {
    const HyperParameters h = default_hyperparameters(m);
    EXPECT_EQ(h.symmetric_bones, m.type().proposed()) << method_code(m);
    if (h.symmetric_bones) {
      EXPECT_TRUE(h.keep_bones) << method_code(m);
    }
  }
  HyperParameters h;
  h.keep_bones = true;
  EXPECT_EQ(h.to_json().find("symmetric_bones"), std::string::npos);
  EXPECT_FALSE(HyperParameters::from_json(h.to_json()).symmetric_bones);
  h.symmetric_bones = true;
  EXPECT_TRUE(HyperParameters::from_json(h.to_json()).symmetric_bones);
}

}  // namespace
}  // namespace pairlab::trainer
