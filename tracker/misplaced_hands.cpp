#include "tracker/misplaced_hands.h"

#include <algorithm>
#include <cmath>

#include "sim/body.h"
#include "tracker/arms.h"
#include "tracker/kinematics.h"

namespace pairlab::tracker {
namespace {

// A wrist or hand at most this much nearer the sensor than the trunk's centre (SpineMid) is at or
// behind the trunk: its votes came from the trunk's pixels.
constexpr float kAtTrunkM = 0.05f;
// The person's own surface this much in front of the joint hides it: a fist or wrist the depth
// shows is its own radius (3-5 cm) behind its surface.
constexpr float kHiddenM = 0.06f;
// Within this of the trunk's axis in the image (across it, metres): inside the trunk's
// silhouette rather than reaching out in front of it (a fist behind the near fist in a
// both-hands bump is out there).
constexpr float kInsideM = 0.2f;
// A tip or thumb farther than this from its hand was not carried with it.
constexpr float kStrayM = 0.1f;

void not_tracked(TrackedBody& body, int j) {
  body.pose.state[static_cast<std::size_t>(j)] = JointState::NotTracked;
  body.confidence[static_cast<std::size_t>(j)] = 0.0f;
}

// The nearest surface of the person's own around the joint's pixel, 0 where none is.
float own_surface_at(const PersonView& view, const CameraModel& camera, const Eigen::Vector3f& p) {
  if (p.z() <= 0.1f) return 0;
  const int u = static_cast<int>(std::lround(camera.cx - camera.fx * p.x() / p.z()));
  const int v = static_cast<int>(std::lround(camera.cy - camera.fy * p.y() / p.z()));
  float nearest = PersonView::kBackgroundM;
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du) nearest = std::min(nearest, view.depth_at(u + du, v + dv));
  return nearest < PersonView::kBackgroundM ? nearest : 0;
}

// Across the trunk's axis (SpineBase to SpineShoulder, as a line), in the image plane.
float across_trunk(const Pose& pose, const Eigen::Vector3f& p) {
  const Eigen::Vector2f base = pose.position.col(sim::kSpineBase).head<2>();
  const Eigen::Vector2f axis = pose.position.col(sim::kSpineShoulder).head<2>() - base;
  const Eigen::Vector2f d = p.head<2>() - base;
  if (axis.norm() < 1e-3f) return d.norm();
  const Eigen::Vector2f along = axis.normalized();
  return (d - d.dot(along) * along).norm();
}

// Rule 1: the far elbow, wrist or hand hanging behind the trunk (docs/tracker.md step 10). An
// elbow is judged by its shoulder alone, a wrist or hand by the arm above it.
bool hangs_unseen_behind_the_trunk(const TrackedBody& body, const Arm& arm, int joint,
                                   const PersonView& view, const CameraModel& camera) {
  const Pose& pose = body.pose;
  const bool above_in_view =
      joint == arm.elbow ? pose.state[static_cast<std::size_t>(arm.shoulder)] == JointState::Tracked
                         : arm_in_view(pose, arm);
  if (above_in_view || pose.state[static_cast<std::size_t>(joint)] != JointState::Tracked)
    return false;
  for (int j : {sim::kSpineBase, sim::kSpineMid, sim::kSpineShoulder})
    if (!pose.known(j)) return false;
  const Eigen::Vector3f p = pose.position.col(joint);
  if (p.z() < pose.position.col(sim::kSpineMid).z() - kAtTrunkM) return false;
  if (across_trunk(pose, p) > kInsideM) return false;
  const float surface = own_surface_at(view, camera, p);
  return surface > 0 && surface < p.z() - kHiddenM;
}

// Rule 1b: the wrist of an arm the depth does not show, Tracked past the trunk's middle
// (SpineShoulder) on the other arm's side. With the far arm hanging behind the trunk and the near
// one reaching, the far wrist's votes come from the near hip and forearm: in the depth-only
// sessions of seeds 41-43, 90 % of the 326 such wrists were more than 10 cm from the truth
// (median 38 cm), while the 1664 Tracked wrists of hidden arms on their own side were 3.0 cm off
// (median). An arm in view reaching across the trunk keeps its wrist.
bool wrist_on_the_other_side(const Pose& pose, const Arm& arm, const Arm& other) {
  const auto wrist = static_cast<std::size_t>(arm.end[0]);
  if (arm_in_view(pose, arm) || pose.state[wrist] != JointState::Tracked ||
      !pose.known(sim::kSpineShoulder) || !pose.known(other.shoulder))
    return false;
  const Eigen::Vector3f middle = pose.position.col(sim::kSpineShoulder);
  const Eigen::Vector3f toward_this_side = middle - pose.position.col(other.shoulder);
  return (pose.position.col(arm.end[0]) - middle).dot(toward_this_side) < 0.0f;
}

}  // namespace

void put_misplaced_hands_right(TrackedBody& body, const PersonView& view, const CameraModel& camera,
                               float trunk_m) {
  Pose& pose = body.pose;
  if (trunk_m <= 0 && pose.state[sim::kSpineBase] == JointState::Tracked &&
      pose.state[sim::kSpineShoulder] == JointState::Tracked)
    trunk_m = (pose.position.col(sim::kSpineShoulder) - pose.position.col(sim::kSpineBase)).norm();
  const std::vector<float>& share = bone_share_of_trunk();
  for (std::size_t side = 0; side < kArms.size(); ++side) {
    const Arm& arm = kArms[side];
    const int wrist = arm.end[0];
    const int hand = arm.end[1];
    const int tip = arm.end[2];
    const int thumb = arm.end[3];
    for (int j : {arm.elbow, wrist, hand})
      if (hangs_unseen_behind_the_trunk(body, arm, j, view, camera)) not_tracked(body, j);
    if (wrist_on_the_other_side(pose, arm, kArms[1 - side])) not_tracked(body, wrist);
    if (!pose.known(hand)) {
      not_tracked(body, tip);
      not_tracked(body, thumb);
      continue;
    }
    if (trunk_m <= 0 || !pose.known(wrist) || !pose.known(arm.elbow)) continue;
    const Eigen::Vector3f elbow = pose.position.col(arm.elbow);
    const Eigen::Vector3f w = pose.position.col(wrist);
    const Eigen::Vector3f forearm = w - elbow;
    if (forearm.norm() < 1e-3f) continue;
    const Eigen::Vector3f along = forearm.normalized();
    const float hand_length = trunk_m * share[static_cast<std::size_t>(hand)];
    // Rule 2: a fist voted back past its wrist.
    const Eigen::Vector3f h = pose.position.col(hand);
    if ((h - elbow).norm() < forearm.norm() || (h - w).dot(along) < 0) {
      const Eigen::Vector3f shift = w + along * hand_length - h;
      for (int j : {hand, tip, thumb})
        if (pose.known(j)) pose.position.col(j) += shift;
      body.confidence[static_cast<std::size_t>(hand)] *= 0.5f;
    }
    // Rule 3: a tip or thumb left behind by its hand goes on the hand's line.
    const Eigen::Vector3f at = pose.position.col(hand);
    const Eigen::Vector3f d = (at - w).norm() > 1e-3f ? (at - w).normalized() : along;
    if (pose.known(tip) && (pose.position.col(tip) - at).norm() > kStrayM)
      pose.position.col(tip) = at + d * trunk_m * share[static_cast<std::size_t>(tip)];
    if (pose.known(thumb) && (pose.position.col(thumb) - at).norm() > kStrayM)
      pose.position.col(thumb) =
          at - d * hand_length +
          d * (std::sqrt(0.5f) * trunk_m * share[static_cast<std::size_t>(thumb)]);
  }
}

}  // namespace pairlab::tracker
