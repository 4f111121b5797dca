#include "tracker/limb_depth.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/body.h"
#include "tracker/persons.h"

namespace pairlab::tracker {
namespace {

// The bone whose cross-section holds each joint (its two ends), or -1 where none is measured:
// the arms and the knees. The trunk is wider than deep and, seen from the side, mostly behind
// the near arm; the hips and ankles are seen where the legs meet the seat or the foot.
struct Limb {
  int from = -1, to = -1;
};

const std::array<Limb, sim::kJoints>& limbs() {
  using namespace sim;
  static const std::array<Limb, kJoints> table = [] {
    std::array<Limb, kJoints> t{};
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
    for (const auto& [hip, knee] :
         {std::array{kHipLeft, kKneeLeft}, std::array{kHipRight, kKneeRight}})
      t[knee] = {hip, knee};
    return t;
  }();
  return table;
}

// A step in depth larger than this between two neighbouring pixels ends the limb: what lies
// beyond is another limb or the trunk behind it. A limb's own rim curves away by less.
constexpr float kLimbEdgeM = 0.05f;
// A bone seen within 30 degrees of end-on (its image length per metre of its length below this) has
// no width across it worth measuring.
constexpr float kAcrossShare = 0.5f;
// No limb of an adult is thicker than this (a radius); a wider run is the limb merged with
// something of the same depth.
constexpr float kMaxRadiusM = 0.2f;
// The correction is the clothes' thickness, not a new joint: clothes only bring the surface
// nearer, so a joint moves away from the sensor by up to this much, toward it by less (a
// surface much nearer than the forest's joint is another limb in front of it).
constexpr float kMaxMoveAwayM = 0.1f;
constexpr float kMaxMoveNearerM = 0.03f;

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

// How many pixels the limb runs from (u, v) along (du, dv) before its silhouette ends, or -1
// when it ends on the partner: a limb behind someone else's shows no width.
int run_length(const PersonView& view, float u, float v, float du, float dv, float z0) {
  float last = z0;
  for (int i = 1; i < 200; ++i) {
    const int x = static_cast<int>(std::lround(u + du * static_cast<float>(i)));
    const int y = static_cast<int>(std::lround(v + dv * static_cast<float>(i)));
    const float z = view.depth_at(x, y);
    if (z >= PersonView::kBackgroundM || std::abs(z - last) > kLimbEdgeM) {
      const bool inside = x >= 0 && y >= 0 && x < view.width && y < view.height;
      const std::uint8_t owner =
          inside ? view.owner[static_cast<std::size_t>(y) * view.width + x] : 0;
      return owner != 0 && owner != view.person ? -1 : i - 1;
    }
    last = z;
  }
  return 199;
}

}  // namespace

void place_joints_inside_limbs(std::vector<JointGuess>& joints, const PersonView& view,
                               const CameraModel& camera) {
  if (joints.size() < sim::kJoints) return;
  const std::vector<JointGuess> voted = joints;  // every joint's limb as the forest voted it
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
    const int ahead = run_length(view, p.u, p.v, du, dv, surface);
    const int behind = run_length(view, p.u, p.v, -du, -dv, surface);
    if (ahead < 0 || behind < 0) continue;
    const int across = 1 + ahead + behind;
    const float radius =
        0.5f * static_cast<float>(across) * surface / static_cast<float>(camera.fx);
    if (radius > kMaxRadiusM) continue;
    const float move = surface + radius - z;
    if (move > kMaxMoveAwayM || move < -kMaxMoveNearerM) continue;
    joint.position *= (z + move) / z;
  }
}

}  // namespace pairlab::tracker
