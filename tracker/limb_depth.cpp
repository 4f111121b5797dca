#include "tracker/limb_depth.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/body.h"
#include "tracker/persons.h"

namespace pairlab::tracker {
namespace {

// The bone whose cross-section holds each joint (its two ends), or -1 where none is measured.
struct Limb {
  int from = -1, to = -1;
};

const std::array<Limb, sim::kJoints>& limbs() {
  using namespace sim;
  static const std::array<Limb, kJoints> table = [] {
    std::array<Limb, kJoints> t{};
    t[kSpineBase] = {kSpineBase, kSpineShoulder};
    t[kSpineMid] = {kSpineBase, kSpineShoulder};
    t[kSpineShoulder] = {kSpineBase, kSpineShoulder};
    t[kHipLeft] = {kSpineBase, kSpineShoulder};
    t[kHipRight] = {kSpineBase, kSpineShoulder};
    t[kShoulderLeft] = {kSpineBase, kSpineShoulder};
    t[kShoulderRight] = {kSpineBase, kSpineShoulder};
    for (const auto& [shoulder, elbow, wrist, hand, tip, thumb] :
         {std::array{kShoulderLeft, kElbowLeft, kWristLeft, kHandLeft, kHandTipLeft, kThumbLeft},
          std::array{kShoulderRight, kElbowRight, kWristRight, kHandRight, kHandTipRight,
                     kThumbRight}}) {
      t[elbow] = {shoulder, elbow};
      t[wrist] = {elbow, wrist};
      t[hand] = {wrist, hand};
      t[tip] = {wrist, hand};
      t[thumb] = {wrist, hand};
    }
    for (const auto& [hip, knee, ankle] : {std::array{kHipLeft, kKneeLeft, kAnkleLeft},
                                           std::array{kHipRight, kKneeRight, kAnkleRight}}) {
      t[knee] = {hip, knee};
    }
    return t;
  }();
  return table;
}

// A step in depth larger than this between two neighbouring pixels ends the limb: what lies
// beyond is another limb or the trunk behind it. A limb's own rim curves away by less.
constexpr float kLimbEdgeM = 0.05f;
// A bone seen within this much of end-on (its image length per metre of its length) has no
// width across it worth measuring.
constexpr float kAcrossShare = 0.5f;
// No limb of an adult is thicker than this (a radius); a wider run is the limb merged with
// something of the same depth.
constexpr float kMaxRadiusM = 0.2f;
// The correction is the clothes' thickness, not a new joint: beyond this the measurement is
// taken for wrong.
constexpr float kMaxMoveM = 0.12f;

struct Pixel {
  float u = 0, v = 0;
};

Pixel pixel_of(const CameraModel& k, const Eigen::Vector3f& p) {
  return {static_cast<float>(k.cx - k.fx * p.x() / p.z()),
          static_cast<float>(k.cy - k.fy * p.y() / p.z())};
}

// The person's surface at a pixel: its depth, or of the nearest pixel around it that is the
// person's (a joint at the silhouette's rim), 0 if none.
float surface_at(const PersonView& view, int u, int v, float joint_z) {
  for (int r = 0; r <= 2; ++r)
    for (int dv = -r; dv <= r; ++dv)
      for (int du = -r; du <= r; ++du) {
        if (std::max(std::abs(du), std::abs(dv)) != r) continue;
        const float z = view.depth_at(u + du, v + dv);
        if (z < PersonView::kBackgroundM && z > joint_z - 0.3f && z < joint_z + 0.05f) return z;
      }
  return 0;
}

// The depths of the limb's pixels from (u, v) along (du, dv), one a pixel, until its silhouette
// ends.
std::vector<float> run(const PersonView& view, float u, float v, float du, float dv, float z0) {
  std::vector<float> out;
  float last = z0;
  for (int i = 1; i < 200; ++i) {
    const float z = view.depth_at(static_cast<int>(std::lround(u + du * static_cast<float>(i))),
                                  static_cast<int>(std::lround(v + dv * static_cast<float>(i))));
    if (z >= PersonView::kBackgroundM || std::abs(z - last) > kLimbEdgeM) break;
    last = z;
    out.push_back(z);
  }
  return out;
}

// An adult trunk is about 1.3 times as wide (side to side) as it is deep (front to back): chest
// and waist breadth against depth, ANSUR II's means.
constexpr float kTrunkBreadthPerDepth = 1.3f;

// Shoulders and hips lie inside the trunk: they move with it.
bool in_trunk(int j) {
  using namespace sim;
  return j == kSpineBase || j == kSpineMid || j == kSpineShoulder || j == kShoulderLeft ||
         j == kShoulderRight || j == kHipLeft || j == kHipRight;
}

}  // namespace

void place_joints_inside_limbs(std::vector<JointGuess>& joints, const PersonView& view,
                               const CameraModel& camera) {
  if (joints.size() < sim::kJoints) return;
  const std::vector<JointGuess> voted = joints;  // every joint's limb as the forest voted it
  struct TrunkSection {
    float half_width = 0, move = 0;
  };
  std::vector<TrunkSection> trunk;
  for (int j = 0; j < sim::kJoints; ++j) {
    JointGuess& joint = joints[static_cast<std::size_t>(j)];
    const Limb limb = limbs()[static_cast<std::size_t>(j)];
    if (limb.from < 0 || joint.seen <= 0 || joint.position.z() <= 0.1f) continue;
    const Eigen::Vector3f a = voted[static_cast<std::size_t>(limb.from)].position;
    const Eigen::Vector3f b = voted[static_cast<std::size_t>(limb.to)].position;
    if (a.z() <= 0.1f || b.z() <= 0.1f) continue;
    const Pixel pa = pixel_of(camera, a), pb = pixel_of(camera, b);
    const float bone_px = std::hypot(pb.u - pa.u, pb.v - pa.v);
    const float bone_m = (b - a).norm();
    const float z = joint.position.z();
    if (bone_m < 0.03f || bone_px * z / static_cast<float>(camera.fx) < kAcrossShare * bone_m)
      continue;
    const Pixel p = pixel_of(camera, joint.position);
    const float surface =
        surface_at(view, static_cast<int>(std::lround(p.u)), static_cast<int>(std::lround(p.v)), z);
    if (surface <= 0) continue;
    // Across the bone in the image, both ways from the joint's pixel.
    const float du = -(pb.v - pa.v) / bone_px, dv = (pb.u - pa.u) / bone_px;
    const std::vector<float> ahead = run(view, p.u, p.v, du, dv, surface);
    const std::vector<float> behind = run(view, p.u, p.v, -du, -dv, surface);
    const float radius = 0.5f * static_cast<float>(1 + ahead.size() + behind.size()) * surface /
                         static_cast<float>(camera.fx);
    if (radius > kMaxRadiusM) continue;
    float target = surface + radius;
    if (in_trunk(j)) {
      // The trunk is wider than deep: seen across at an angle phi between its side-to-side
      // axis (the shoulders' line) and the ray, an ellipse of depth semi-axis D shows the
      // half-width D sqrt(k^2 sin^2 phi + cos^2 phi) and lies D sqrt(k^2 cos^2 phi + sin^2 phi)
      // behind its nearest surface (k = breadth / depth).
      const Eigen::Vector3f side =
          voted[sim::kShoulderLeft].position - voted[sim::kShoulderRight].position;
      if (side.norm() < 0.05f) continue;
      const float c = std::abs(side.normalized().dot(joint.position.normalized()));
      const float c2 = c * c, s2 = 1 - c2, k2 = kTrunkBreadthPerDepth * kTrunkBreadthPerDepth;
      const float depth = radius / std::sqrt(k2 * s2 + c2);
      trunk.push_back({radius, surface + depth * std::sqrt(k2 * c2 + s2) - z});
      continue;
    }
    if (std::abs(target - z) > kMaxMoveM) continue;
    joint.position *= target / z;
  }
  // One correction for the whole trunk, from its widest sections: an arm in front of it cuts
  // the silhouette across the others short.
  float widest = 0;
  for (const TrunkSection& t : trunk) widest = std::max(widest, t.half_width);
  float move = 0, n = 0;
  for (const TrunkSection& t : trunk)
    if (t.half_width >= 0.8f * widest) {
      move += t.move;
      n += 1;
    }
  if (n == 0) return;
  move /= n;
  if (std::abs(move) > kMaxMoveM) return;
  for (int j = 0; j < sim::kJoints; ++j) {
    JointGuess& joint = joints[static_cast<std::size_t>(j)];
    if (!in_trunk(j) || joint.seen <= 0 || joint.position.z() <= 0.1f) continue;
    joint.position *= (joint.position.z() + move) / joint.position.z();
  }
}

}  // namespace pairlab::tracker
