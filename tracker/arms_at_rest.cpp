#include "tracker/arms_at_rest.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "dataset/layout.h"
#include "sim/body.h"
#include "tracker/arms.h"
#include "tracker/kinematics.h"

namespace pairlab::tracker {
namespace {

// Shoulder, elbow, wrist, hand, tip, thumb: in the order they hang from each other.
std::array<int, 6> joints_of(const Arm& arm) {
  return {arm.shoulder, arm.elbow, arm.end[0], arm.end[1], arm.end[2], arm.end[3]};
}

// An arm hangs when its upper arm points within 35 degrees of down and its forearm within 45.
constexpr float kUpperArmHangs = 0.82f;  // cos 35
constexpr float kForearmHangs = 0.71f;   // cos 45
// Directions kept per joint: the last ten seconds an arm was seen hanging.
constexpr std::size_t kSamples = 300;
// An arm not seen raised for a second is still.
constexpr int kStillFrames = 30;
// A forearm hidden no longer than half a second keeps the direction it was last seen in.
constexpr int kHeldFrames = 15;
// What the depth did not show is said with little confidence, below any joint it showed.
constexpr float kRestConfidence = 0.1f;
// A joint of an arm whose shoulder the depth does not show, farther than this many of its bone's
// lengths from its parent, had its votes from elsewhere (the far elbow Tracked 40 cm from the
// truth, on the far side of the trunk): no bone stretches so.
constexpr float kStretched = 1.5f;

// A relaxed stance (no measurement of this person yet): the shoulders a little below the spine
// shoulder, the upper arm hanging 10 degrees out from the trunk, the elbow bent 15 degrees
// forward, the hand, its tip and its thumb on along the forearm.
Eigen::Vector3f relaxed(int arm_joint) {
  const auto deg = [](float d) { return d * std::numbers::pi_v<float> / 180.0f; };
  switch (arm_joint) {
    case 0:
      return Eigen::Vector3f(0.0f, -0.15f, 1.0f).normalized();
    case 1:
      return {0.0f, -std::cos(deg(10)), std::sin(deg(10))};
    default:
      return {std::sin(deg(15)), -std::cos(deg(15)), 0.0f};
  }
}

float median(std::vector<float> values) {
  const auto mid = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// Rows: the person's ahead, up and the arm's outward side, so that a left arm's direction and a
// right arm's mirror image are the same vector.
Eigen::Matrix3f person_frame(const Eigen::Vector3f& ahead, const Eigen::Vector3f& up, bool left) {
  const Eigen::Vector3f out = left ? up.cross(ahead) : ahead.cross(up);
  Eigen::Matrix3f m;
  m.row(0) = ahead;
  m.row(1) = up;
  m.row(2) = out;
  return m;
}

bool tracked(const Pose& pose, int j) {
  return pose.state[static_cast<std::size_t>(j)] == JointState::Tracked;
}

// The shoulder the depth shows, reflected through the spine shoulder about the vertical: where
// the other one is on a symmetric shoulder girdle, whatever way the person faces. The mirror of
// its direction in the person's frame carries the facing's error instead (a facing 10 degrees
// off moved the far shoulder 6 cm); the reflection carries the shoulders' own, the two err in
// opposite ways, and the far shoulder is put midway (docs/tracker.md step 11).
std::optional<Eigen::Vector3f> across_the_spine(const Pose& pose, int seen_shoulder,
                                                const Eigen::Vector3f& up) {
  if (!tracked(pose, seen_shoulder)) return std::nullopt;
  const Eigen::Vector3f spine = pose.position.col(sim::kSpineShoulder);
  const Eigen::Vector3f off = pose.position.col(seen_shoulder) - spine;
  const Eigen::Vector3f vertical = off.dot(up) * up;
  return Eigen::Vector3f(spine + vertical - (off - vertical));
}

void not_tracked(TrackedBody& body, int j) {
  body.pose.state[static_cast<std::size_t>(j)] = JointState::NotTracked;
  body.confidence[static_cast<std::size_t>(j)] = 0.0f;
}

// Joint j farther from `from` (its parent) than its bone can stretch.
bool stretched(const Pose& pose, int j, const Eigen::Vector3f& from, float trunk) {
  return (pose.position.col(j) - from).norm() >
         kStretched * bone_share_of_trunk()[static_cast<std::size_t>(j)] * trunk;
}

// Below a shoulder the depth does not show, an elbow, wrist or hand the votes put farther from
// its parent than a bone can stretch is NotTracked, before the arm is judged raised or hanging
// by it. The elbow is measured from its shoulder, or from where the shoulder the depth shows
// puts the other across the spine.
void drop_stretched(TrackedBody& body, const Eigen::Vector3f& up, float trunk) {
  Pose& pose = body.pose;
  const Layout& layout = kinect_v2_layout();
  for (std::size_t side = 0; side < kArms.size(); ++side) {
    const Arm& arm = kArms[side];
    if (tracked(pose, arm.shoulder)) continue;
    std::optional<Eigen::Vector3f> shoulder =
        pose.known(arm.shoulder) ? std::optional(Eigen::Vector3f(pose.position.col(arm.shoulder)))
                                 : across_the_spine(pose, kArms[1 - side].shoulder, up);
    for (int j : {arm.elbow, arm.end[0], arm.end[1]}) {
      const auto ju = static_cast<std::size_t>(j);
      const int parent = layout.parent[ju];
      const std::optional<Eigen::Vector3f> from =
          j == arm.elbow       ? shoulder
          : pose.known(parent) ? std::optional(Eigen::Vector3f(pose.position.col(parent)))
                               : std::nullopt;
      if (from && pose.known(j) && stretched(pose, j, *from, trunk)) not_tracked(body, j);
    }
  }
}

}  // namespace

Eigen::Vector3f ArmsAtRest::rest_direction(int arm_joint) const {
  const auto k = static_cast<std::size_t>(arm_joint);
  return measured_[k] ? rest_[k] : relaxed(arm_joint);
}

std::array<bool, 2> ArmsAtRest::learn(const TrackedBody& body, const Eigen::Matrix3f& frame_of_left,
                                      const Eigen::Matrix3f& frame_of_right) {
  const Pose& pose = body.pose;
  const Layout& layout = kinect_v2_layout();
  std::array<bool, 2> hanging = {false, false};
  for (std::size_t side = 0; side < kArms.size(); ++side) {
    const Arm& arm = kArms[side];
    const Eigen::Matrix3f& frame = side == 0 ? frame_of_left : frame_of_right;
    const auto direction = [&](int j) -> Eigen::Vector3f {
      const int parent = layout.parent[static_cast<std::size_t>(j)];
      const Eigen::Vector3f bone = pose.position.col(j) - pose.position.col(parent);
      return bone.norm() > 1e-3f ? Eigen::Vector3f(frame * bone.normalized())
                                 : Eigen::Vector3f::Zero();
    };
    // Seen raised: an upper arm or a forearm the depth shows, not hanging.
    const bool upper_seen = tracked(pose, arm.elbow) && pose.known(arm.shoulder);
    const bool forearm_seen = tracked(pose, arm.end[0]) && pose.known(arm.elbow);
    const bool upper_hangs = -direction(arm.elbow).y() >= kUpperArmHangs;
    const bool forearm_hangs = -direction(arm.end[0]).y() >= kForearmHangs;
    if ((upper_seen && !upper_hangs) || (forearm_seen && !forearm_hangs))
      frames_since_raised_[side] = 0;
    else if (frames_since_raised_[side] <= kStillFrames)
      ++frames_since_raised_[side];
    if (!arm_in_view(pose, arm) || !tracked(pose, arm.end[0]) || !upper_hangs || !forearm_hangs)
      continue;
    hanging[side] = true;
    const std::array<int, 6> joints = joints_of(arm);
    for (std::size_t k = 0; k < kArmJoints; ++k) {
      const int j = joints[k];
      const int parent = layout.parent[static_cast<std::size_t>(j)];
      if (!tracked(pose, j) || !tracked(pose, parent)) continue;
      const Eigen::Vector3f d = direction(j);
      if (d.isZero()) continue;
      auto& samples = samples_[k];
      if (samples.size() == kSamples) samples.erase(samples.begin());
      samples.push_back(d);
      Eigen::Vector3f m;
      for (int c = 0; c < 3; ++c) {
        std::vector<float> values;
        values.reserve(samples.size());
        for (const auto& sample : samples) values.push_back(sample[c]);
        m[c] = median(std::move(values));
      }
      if (m.norm() > 1e-3f) {
        rest_[k] = m.normalized();
        measured_[k] = true;
      }
    }
  }
  return hanging;
}

void ArmsAtRest::place_unseen(TrackedBody& body, const Eigen::Vector3f& facing,
                              const Eigen::Vector3f& up, float trunk_m,
                              const std::vector<Eigen::Vector3f>& partner_hands) {
  Pose& pose = body.pose;
  if (pose.joint_count() < sim::kJoints) return;
  const Eigen::Vector3f level = facing - facing.dot(up) * up;
  if (level.norm() < 1e-3f || !pose.known(sim::kSpineShoulder)) return;
  const Eigen::Vector3f ahead = level.normalized();
  const Eigen::Matrix3f left = person_frame(ahead, up, true);
  const Eigen::Matrix3f right = person_frame(ahead, up, false);
  if (body.confidence.size() < static_cast<std::size_t>(pose.joint_count()))
    body.confidence.resize(static_cast<std::size_t>(pose.joint_count()), 0.0f);
  float trunk = trunk_m;
  if (trunk <= 0.0f) trunk = trunk_length(pose).value_or(0.0f);
  if (trunk > 0.0f) drop_stretched(body, up, trunk);
  const std::array<bool, 2> hanging = learn(body, left, right);
  if (trunk <= 0.0f) return;
  const Layout& layout = kinect_v2_layout();
  const std::vector<float>& share = bone_share_of_trunk();
  // A partner's hand within this person's reach (from the spine shoulder: the shoulder's width,
  // the arm and the hand): the far fist may be out there behind it.
  const float reach =
      trunk * (share[sim::kShoulderLeft] + share[sim::kElbowLeft] + share[sim::kWristLeft] +
               share[sim::kHandLeft] + share[sim::kHandTipLeft]);
  const bool touching =
      std::any_of(partner_hands.begin(), partner_hands.end(), [&](const Eigen::Vector3f& hand) {
        return (hand - pose.position.col(sim::kSpineShoulder)).norm() < reach;
      });
  for (std::size_t side = 0; side < kArms.size(); ++side) {
    // From the person's frame back to the camera's: the frame is orthonormal.
    const Eigen::Matrix3f from_camera = side == 0 ? left : right;
    const Eigen::Matrix3f to_camera = from_camera.transpose();
    const std::array<int, 6> joints = joints_of(kArms[side]);
    const auto index_of = [&](int j) {
      const auto at = std::find(joints.begin(), joints.end(), j);
      return at == joints.end() ? kArmJoints : static_cast<std::size_t>(at - joints.begin());
    };
    Forearm& forearm = forearms_[side];
    // The forearm the depth shows (its wrist and hand Tracked on a known elbow) is kept.
    if (pose.known(kArms[side].elbow) && tracked(pose, joints[2]) && tracked(pose, joints[3])) {
      for (std::size_t k = 2; k < kArmJoints; ++k) {
        const int j = joints[k];
        const int parent = layout.parent[static_cast<std::size_t>(j)];
        const Eigen::Vector3f bone = pose.position.col(j) - pose.position.col(parent);
        forearm.seen[k] = pose.known(j) && bone.norm() > 1e-3f;
        if (forearm.seen[k]) forearm.direction[k] = from_camera * bone.normalized();
      }
      forearm.frames_since = 0;
    } else if (forearm.frames_since <= kHeldFrames) {
      ++forearm.frames_since;
    }
    // Only a forearm last seen raised: one seen hanging and then lost below a visible elbow is
    // on its way up behind the trunk or the partner (held hanging, a fist at the contact was
    // 52 cm off in `tracker evaluate --takes 8`).
    const bool held = forearm.frames_since > 0 && forearm.frames_since <= kHeldFrames &&
                      forearm.seen[2] && -forearm.direction[2].y() < kForearmHangs;
    // Beyond the elbow only an arm unseen from the elbow on is at rest: below an elbow the depth
    // shows, the forearm may reach out (in a fist bump the upper arm hangs and the forearm points
    // at the partner), and a hand hidden behind the partner's is not hanging. Such a forearm,
    // hidden a moment (the far fist behind the partner's at the contact), keeps the direction
    // it was last seen in; hidden longer, it is not said.
    // An arm is at rest while the person is: the other arm seen hanging, and this one not seen
    // raised for a second. In a both-hands bump the far arm reaches out behind the near one,
    // unseen; reaching out with the far hand alone, it was seen on its way.
    const bool person_at_rest =
        hanging[1 - side] && frames_since_raised_[side] > kStillFrames && !touching;
    std::array<bool, kArmJoints> at_rest = {};
    const bool shoulder_unseen = !tracked(pose, joints[0]);
    for (std::size_t k = 0; k < kArmJoints; ++k) {
      const int j = joints[k];
      const auto ju = static_cast<std::size_t>(j);
      const int parent = layout.parent[ju];
      // Measured again from a parent just put at rest (a tip or thumb too: from its hand or
      // wrist put at rest, the votes left it where the hand was voted).
      if (shoulder_unseen && k > 0 && pose.known(j) && pose.known(parent) &&
          stretched(pose, j, pose.position.col(parent), trunk))
        not_tracked(body, j);
      if (pose.known(j) || !pose.known(parent)) continue;
      const std::size_t from = index_of(parent);
      Eigen::Vector3f direction;
      if (k == 0 || (person_at_rest && (k == 1 || (from < kArmJoints && at_rest[from])))) {
        at_rest[k] = true;
        direction = rest_direction(static_cast<int>(k));
      } else if (held && forearm.seen[k]) {
        direction = forearm.direction[k];
      } else {
        continue;
      }
      pose.position.col(j) = pose.position.col(parent) + to_camera * direction * share[ju] * trunk;
      if (k == 0) {
        if (const auto across = across_the_spine(pose, kArms[1 - side].shoulder, up))
          pose.position.col(j) = 0.5f * (pose.position.col(j) + *across);
      }
      pose.state[ju] = JointState::Inferred;
      body.confidence[ju] = kRestConfidence;
    }
  }
}

}  // namespace pairlab::tracker
