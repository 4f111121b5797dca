#include "sim/kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pairlab::sim {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();

struct Frames {
  Eigen::Vector3d f, u, l;      // body axes in the world
  Eigen::Matrix3d sway;         // whole-body rotation about the ankle pivot
  Eigen::Matrix3d upper;        // sway * lean * twist: the upper body's rotation
  Eigen::Vector3d pivot;        // ankle height, between the ankles
  Eigen::Vector3d spine_base0;  // SpineBase before sway
};

Frames frames_of(const Body& body, const Posture& p) {
  Frames fr;
  fr.f = p.forward.normalized();
  fr.u = kUp;
  fr.l = left_of(fr.f);
  // Axes chosen so a positive angle tips `up` toward forward (l) and toward the left (-f).
  fr.sway = (Eigen::AngleAxisd(p.sway_pitch, fr.l) * Eigen::AngleAxisd(p.sway_roll, -fr.f))
                .toRotationMatrix();
  fr.upper =
      fr.sway *
      (Eigen::AngleAxisd(p.lean, fr.l) * Eigen::AngleAxisd(p.twist, fr.u)).toRotationMatrix();
  fr.pivot = p.origin + fr.u * body.ankle_height_m;
  const Eigen::Vector3d& sb = body.rest[kSpineBase];
  fr.spine_base0 = p.origin + fr.f * sb.x() + fr.u * sb.y() + fr.l * sb.z();
  return fr;
}

Eigen::Vector3d unrotated(const Body& body, const Posture& p, const Frames& fr, int joint) {
  const Eigen::Vector3d& v = body.rest[joint];
  return p.origin + fr.f * v.x() + fr.u * v.y() + fr.l * v.z();
}

Eigen::Vector3d lower(const Frames& fr, const Eigen::Vector3d& p0) {
  return fr.pivot + fr.sway * (p0 - fr.pivot);
}

Eigen::Vector3d upper(const Frames& fr, const Eigen::Vector3d& p0) {
  return fr.pivot + fr.sway * (fr.spine_base0 - fr.pivot) + fr.upper * (p0 - fr.spine_base0);
}

int arm_joint(Side side, int left, int right) {
  return side == Side::Left ? left : right;
}

// A vector orthogonal to `axis` in the direction of `v`, or of `fallback` when v is parallel.
Eigen::Vector3d orthogonal(const Eigen::Vector3d& axis, const Eigen::Vector3d& v,
                           const Eigen::Vector3d& fallback) {
  Eigen::Vector3d q = v - axis * axis.dot(v);
  if (q.norm() < 1e-6) q = fallback - axis * axis.dot(fallback);
  return q.normalized();
}

void pose_arm(const Body& body, const Posture& p, const Frames& fr, Side side,
              JointPositions& out) {
  const int si = static_cast<int>(side);
  const int shoulder = arm_joint(side, kShoulderLeft, kShoulderRight);
  const Eigen::Vector3d s = out[shoulder];
  const double l1 = body.upper_arm_m;
  const double l2 = body.forearm_m + body.hand_m;  // straight wrist in a fist
  Eigen::Vector3d to_target = p.hand[si] - s;
  double d = to_target.norm();
  const Eigen::Vector3d torso_left = fr.upper * fr.l;
  const Eigen::Vector3d torso_forward = fr.upper * fr.f;
  const Eigen::Vector3d outward = side == Side::Left ? torso_left : Eigen::Vector3d(-torso_left);
  const Eigen::Vector3d axis = d > 1e-9 ? Eigen::Vector3d(to_target / d) : Eigen::Vector3d(-kUp);
  d = std::clamp(d, std::abs(l1 - l2) + 1e-3, (l1 + l2) * 0.999);
  const Eigen::Vector3d hand = s + axis * d;
  // Elbows hang down, a little out and back; the swivel turns that about the shoulder-hand line.
  const Eigen::Vector3d pole0 =
      orthogonal(axis, -kUp + 0.35 * outward - 0.25 * torso_forward, outward - torso_forward);
  const double swivel = side == Side::Left ? p.swivel[si] : -p.swivel[si];
  const Eigen::Vector3d pole = Eigen::AngleAxisd(swivel, axis) * pole0;
  const double along = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
  const double off = std::sqrt(std::max(0.0, l1 * l1 - along * along));
  const Eigen::Vector3d elbow = s + axis * along + pole * off;
  const Eigen::Vector3d forearm = (hand - elbow).normalized();
  const Eigen::Vector3d wrist = elbow + forearm * body.forearm_m;
  // Palm toward the body's midline, thumb on top of the fist.
  const Eigen::Vector3d palm = orthogonal(forearm, -outward, torso_forward);
  const Eigen::Vector3d thumb_dir =
      side == Side::Left ? palm.cross(forearm) : Eigen::Vector3d(-palm.cross(forearm));
  out[arm_joint(side, kElbowLeft, kElbowRight)] = elbow;
  out[arm_joint(side, kWristLeft, kWristRight)] = wrist;
  out[arm_joint(side, kHandLeft, kHandRight)] = wrist + forearm * body.hand_m;
  out[arm_joint(side, kHandTipLeft, kHandTipRight)] =
      wrist + forearm * body.hand_m + (forearm + 0.6 * palm).normalized() * body.hand_tip_m;
  out[arm_joint(side, kThumbLeft, kThumbRight)] =
      wrist + (0.6 * forearm + 0.8 * thumb_dir).normalized() * body.thumb_m;
}

}  // namespace

Eigen::Vector3d left_of(const Eigen::Vector3d& forward) {
  return kUp.cross(forward).normalized();
}

JointPositions pose_joints(const Body& body, const Posture& p) {
  const Frames fr = frames_of(body, p);
  JointPositions out;
  for (int j : {kSpineBase, kHipLeft, kKneeLeft, kAnkleLeft, kHipRight, kKneeRight, kAnkleRight}) {
    out[j] = lower(fr, unrotated(body, p, fr, j));
  }
  for (int j : {kSpineMid, kSpineShoulder, kNeck, kHead, kShoulderLeft, kShoulderRight}) {
    out[j] = upper(fr, unrotated(body, p, fr, j));
  }
  // Feet stay flat on the floor whatever the sway.
  for (auto [ankle, foot] :
       {std::pair{kAnkleLeft, kFootLeft}, std::pair{kAnkleRight, kFootRight}}) {
    out[foot] = out[ankle] + (unrotated(body, p, fr, foot) - unrotated(body, p, fr, ankle));
  }
  pose_arm(body, p, fr, Side::Left, out);
  pose_arm(body, p, fr, Side::Right, out);
  return out;
}

Eigen::Vector3d shoulder_position(const Body& body, const Posture& p, Side side) {
  const Frames fr = frames_of(body, p);
  return upper(fr, unrotated(body, p, fr, arm_joint(side, kShoulderLeft, kShoulderRight)));
}

Eigen::Vector3d hanging_hand(const Body& body, const Posture& p, Side side) {
  const Frames fr = frames_of(body, p);
  const Eigen::Vector3d s =
      upper(fr, unrotated(body, p, fr, arm_joint(side, kShoulderLeft, kShoulderRight)));
  const double reach = body.upper_arm_m + body.forearm_m + body.hand_m;
  const Eigen::Vector3d outward =
      side == Side::Left ? Eigen::Vector3d(fr.upper * fr.l) : Eigen::Vector3d(-(fr.upper * fr.l));
  // Relaxed arm: a little forward and out of the thigh, about 96 % extended.
  const Eigen::Vector3d offset =
      fr.sway * (-fr.u * 0.955 * reach + fr.f * 0.05 * reach + outward * 0.04 * reach);
  return s + offset;
}

}  // namespace pairlab::sim
