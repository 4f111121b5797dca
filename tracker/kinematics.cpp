#include "tracker/kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "dataset/layout.h"
#include "sim/body.h"
#include "tracker/arms.h"

namespace pairlab::tracker {
namespace {

// Frames of bone lengths before they are fixed: half a second of a person standing in view.
constexpr std::size_t kLengthSamples = 15;
// Weight of the new frame in the filter: the votes' own jitter is a few millimetres, a hand in
// the fist bump moves up to 5 cm per frame, so most of the new frame is kept.
constexpr float kFilterNew = 0.7f;

// A Tracked joint at an impossible distance from its parent (a thigh cut off by the image's edge
// taken for the shin, an ankle voted onto the knee) is demoted to Inferred: the depth did not
// show it where a body could have it.
void demote_impossible_bones(Pose& pose) {
  const Layout& layout = kinect_v2_layout();
  const std::optional<float> tracked = trunk_length(pose);
  if (!tracked) return;
  const float trunk = *tracked;
  const std::vector<float>& share = bone_share_of_trunk();
  for (int j : layout.order) {
    const int parent = layout.parent[static_cast<std::size_t>(j)];
    const auto ju = static_cast<std::size_t>(j);
    if (parent < 0 || pose.state[ju] != JointState::Tracked || !pose.known(parent)) continue;
    const float expected = share[ju] * trunk;
    if (expected < 0.08f) continue;  // hand tips and thumbs: shorter than the votes' spread
    const float length = (pose.position.col(j) - pose.position.col(parent)).norm();
    if (length < 0.6f * expected || length > 1.6f * expected) pose.state[ju] = JointState::Inferred;
  }
}

}  // namespace

std::optional<float> trunk_length(const Pose& pose) {
  if (pose.state[sim::kSpineBase] != JointState::Tracked ||
      pose.state[sim::kSpineShoulder] != JointState::Tracked)
    return std::nullopt;
  return (pose.position.col(sim::kSpineShoulder) - pose.position.col(sim::kSpineBase)).norm();
}

const std::vector<float>& bone_share_of_trunk() {
  static const std::vector<float> share = [] {
    const sim::Body body = sim::make_body(1.70, Handedness::Right, 0);
    const std::vector<double> lengths = body.bone_lengths();
    const double trunk = (body.rest[sim::kSpineShoulder] - body.rest[sim::kSpineBase]).norm();
    std::vector<float> out;
    for (double l : lengths) out.push_back(static_cast<float>(l / trunk));
    return out;
  }();
  return share;
}

// The far hand's votes come from the near fist, which shows no side: a hand Tracked at the end
// of an arm the depth does not show, within the forearm's reach of the other arm's elbow (in
// view), is that arm's hand. The other hand takes its place where the depth did not show it
// (in the depth-only session 97 % of such hands were the other hand, 8 cm from it, 63 cm from
// their own), and the far hand is NotTracked.
void give_the_near_fist_to_its_arm(TrackedBody& body) {
  Pose& pose = body.pose;
  const std::optional<float> tracked = trunk_length(pose);
  if (!tracked) return;
  const float trunk = *tracked;
  const std::vector<float>& share = bone_share_of_trunk();
  for (int far = 0; far < 2; ++far) {
    const Arm& unseen = kArms[static_cast<std::size_t>(far)];
    const Arm& near = kArms[static_cast<std::size_t>(1 - far)];
    const int hand = unseen.end[1];
    const auto hu = static_cast<std::size_t>(hand);
    if (arm_in_view(pose, unseen) || !arm_in_view(pose, near) ||
        pose.state[hu] != JointState::Tracked)
      continue;
    const int near_hand = near.end[1];
    const auto nu = static_cast<std::size_t>(near_hand);
    const float reach = 1.4f * trunk * (share[static_cast<std::size_t>(near.end[0])] + share[nu]);
    if ((pose.position.col(hand) - pose.position.col(near.elbow)).norm() > reach) continue;
    // Both Tracked: the near arm's hand is the one at its forearm's length from the elbow (the
    // other is then often its wrist's votes, too near the elbow).
    const float forearm = reach / 1.4f;
    const auto off_length = [&](int j) {
      return std::abs((pose.position.col(j) - pose.position.col(near.elbow)).norm() - forearm);
    };
    if (pose.state[nu] != JointState::Tracked || off_length(hand) < off_length(near_hand)) {
      // The tip and thumb go with their hand (docs/tracker.md step 10).
      const Eigen::Vector3f shift = pose.position.col(hand) - pose.position.col(near_hand);
      for (int j : {near.end[2], near.end[3]})
        if (pose.known(j)) pose.position.col(j) += shift;
      pose.position.col(near_hand) = pose.position.col(hand);
      pose.state[nu] = JointState::Tracked;
      body.confidence[nu] = body.confidence[hu];
    }
    for (int j : {unseen.end[0], hand, unseen.end[2], unseen.end[3]}) {
      pose.state[static_cast<std::size_t>(j)] = JointState::NotTracked;
      body.confidence[static_cast<std::size_t>(j)] = 0.0f;
    }
  }
}

// An arm the depth does not show is reported NotTracked from its first unseen joint, not
// Inferred: an arm away from the sensor is behind the trunk or the near arm, and its votes come
// from them (the far hand's from the near fist). In the depth-only session (seed 41) the
// Inferred elbows were 32 cm from the truth on average, the Inferred shoulders 18 cm and the
// hands below them 21-33 cm, worse for every consumer than no joint: the suggestion weighs
// them, the trainer learns them as targets (it holds an input joint that is NotTracked at its
// last known place and leaves it out of the loss). Where the shoulder and elbow are Tracked the
// arm is in view and only its end is hidden (a fist behind the partner's): the Inferred hand
// there was 8 cm off and is kept. The legs and trunk keep Inferred (5 cm off).
void report_unseen_arm_joints_not_tracked(TrackedBody& body) {
  give_the_near_fist_to_its_arm(body);
  auto drop = [&body](int j) {
    const auto ju = static_cast<std::size_t>(j);
    if (body.pose.state[ju] != JointState::Inferred) return;
    body.pose.state[ju] = JointState::NotTracked;
    body.confidence[ju] = 0.0f;
  };
  for (const Arm& arm : kArms) {
    drop(arm.shoulder);
    drop(arm.elbow);
    if (!arm_in_view(body.pose, arm))
      for (int j : arm.end) drop(j);
  }
}

TrackedBody Skeleton::update(const std::vector<JointGuess>& guesses) {
  const Layout& layout = kinect_v2_layout();
  const int joints = layout.joint_count();
  if (last_.empty()) {
    last_.assign(static_cast<std::size_t>(joints), Eigen::Vector3f::Zero());
    had_.assign(static_cast<std::size_t>(joints), false);
    lengths_.resize(static_cast<std::size_t>(joints));
    bone_.assign(static_cast<std::size_t>(joints), 0.0f);
  }
  TrackedBody body;
  body.pose = Pose(joints);
  body.confidence.assign(static_cast<std::size_t>(joints), 0.0f);
  for (int j = 0; j < joints && j < static_cast<int>(guesses.size()); ++j) {
    const auto ju = static_cast<std::size_t>(j);
    const JointState state = state_of(guesses[ju]);
    body.pose.state[ju] = state;
    body.confidence[ju] = confidence_of(guesses[ju].support);
    if (state == JointState::NotTracked) continue;
    Eigen::Vector3f x = guesses[ju].position;
    if (had_[ju] && (x - last_[ju]).norm() < 0.15f)
      x = kFilterNew * x + (1 - kFilterNew) * last_[ju];
    body.pose.position.col(j) = x;
  }
  demote_impossible_bones(body.pose);
  // Bone lengths from the frames where both ends were tracked; afterwards an inferred joint
  // keeps its direction from the parent and takes the person's bone length.
  for (int j = 0; j < joints; ++j) {
    const int parent = layout.parent[static_cast<std::size_t>(j)];
    if (parent < 0) continue;
    const auto ju = static_cast<std::size_t>(j);
    const auto pu = static_cast<std::size_t>(parent);
    if (body.pose.state[ju] == JointState::Tracked && body.pose.state[pu] == JointState::Tracked &&
        lengths_[ju].size() < kLengthSamples) {
      lengths_[ju].push_back((body.pose.position.col(j) - body.pose.position.col(parent)).norm());
      if (lengths_[ju].size() == kLengthSamples) {
        std::vector<float> sorted = lengths_[ju];
        std::nth_element(sorted.begin(), sorted.begin() + kLengthSamples / 2, sorted.end());
        bone_[ju] = sorted[kLengthSamples / 2];
      }
    }
  }
  for (int j : layout.order) {
    const int parent = layout.parent[static_cast<std::size_t>(j)];
    const auto ju = static_cast<std::size_t>(j);
    if (parent < 0 || bone_[ju] <= 0 || body.pose.state[ju] != JointState::Inferred ||
        !body.pose.known(parent))
      continue;
    const Eigen::Vector3f d = body.pose.position.col(j) - body.pose.position.col(parent);
    if (d.norm() > 1e-4f)
      body.pose.position.col(j) = body.pose.position.col(parent) + d.normalized() * bone_[ju];
  }
  for (int j = 0; j < joints; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    had_[ju] = body.pose.known(j);
    if (had_[ju]) last_[ju] = body.pose.position.col(j);
  }
  return body;
}

}  // namespace pairlab::tracker
