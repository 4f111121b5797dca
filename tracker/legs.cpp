#include "tracker/legs.h"

#include <array>
#include <cmath>

#include "sim/body.h"

namespace pairlab::tracker {
namespace {

// A joint the legs' fit starts from or leans on: the depth showed it (joints.cpp's Tracked).
constexpr float kShown = 3.0f;
// cos(25 degrees): a trunk leaning further is not standing upright.
constexpr float kUpright = 0.906f;
// cos(60 degrees): a standing person's shin and thigh rise from the ankle and the knee at least
// this steeply. A knee voted above its voted hip gave a thigh pointing down, the hip at the ankle
// and the spine base 30-50 cm low, frame after frame, in the depth-only sessions of seeds 41-43.
constexpr float kRising = 0.5f;

// Per metre of stature: the spine shoulder's height above the floor standing, the shin's and
// the thigh's lengths, and how far the spine base stands above the hips' midpoint.
struct Proportions {
  float spine_shoulder = 0, shin = 0, thigh = 0, spine_base = 0;
};

const Proportions& proportions() {
  static const Proportions p = [] {
    const sim::Body body = sim::make_body(1.70, Handedness::Right, 0);
    const auto& r = body.rest;
    const auto h = static_cast<float>(body.height_m);
    Proportions out;
    out.spine_shoulder = static_cast<float>(r[sim::kSpineShoulder].y()) / h;
    out.spine_base = static_cast<float>(r[sim::kSpineBase].y() -
                                        0.5 * (r[sim::kHipLeft] + r[sim::kHipRight]).y()) /
                     h;
    out.shin = static_cast<float>((r[sim::kKneeLeft] - r[sim::kAnkleLeft]).norm()) / h;
    out.thigh = static_cast<float>((r[sim::kHipLeft] - r[sim::kKneeLeft]).norm()) / h;
    return out;
  }();
  return p;
}

bool shown(const JointGuess& joint) {
  return joint.support >= kShown && joint.seen >= kShown;
}

// The direction a leg's bone rises along: the voted one, else toward the voted upper joint from
// the lower one just placed, else straight up from the floor.
Eigen::Vector3f rising(const Eigen::Vector3f& voted, const Eigen::Vector3f& from_placed,
                       const Eigen::Vector3f& up) {
  for (const Eigen::Vector3f& d : {voted, from_placed})
    if (d.norm() > 1e-3f && d.normalized().dot(up) >= kRising) return d.normalized();
  return up;
}

}  // namespace

void fit_legs_to_stature(std::vector<JointGuess>& joints, const Plane& floor) {
  if (joints.size() <= sim::kSpineShoulder) return;
  const JointGuess& top = joints[sim::kSpineShoulder];
  if (!shown(top) || !shown(joints[sim::kAnkleLeft]) || !shown(joints[sim::kAnkleRight])) return;
  const Eigen::Vector3f trunk =
      joints[sim::kSpineShoulder].position - joints[sim::kSpineBase].position;
  if (trunk.norm() < 0.1f || trunk.normalized().dot(floor.normal) < kUpright) return;
  const Proportions& p = proportions();
  const float stature = floor.height(top.position) / p.spine_shoulder;
  if (stature < 1.0f || stature > 2.3f) return;  // the trunk or the floor is not where it seems

  Eigen::Vector3f hips = Eigen::Vector3f::Zero();
  for (const auto& [hip, knee, ankle] :
       {std::array{sim::kHipLeft, sim::kKneeLeft, sim::kAnkleLeft},
        std::array{sim::kHipRight, sim::kKneeRight, sim::kAnkleRight}}) {
    const Eigen::Vector3f a = joints[ankle].position;
    const Eigen::Vector3f to_knee = joints[knee].position - a;
    const Eigen::Vector3f k = a + rising(to_knee, to_knee, floor.normal) * (p.shin * stature);
    const Eigen::Vector3f h = k + rising(joints[hip].position - joints[knee].position,
                                         joints[hip].position - k, floor.normal) *
                                      (p.thigh * stature);
    joints[knee].position = k;
    hips += 0.5f * h;
    joints[hip].position = h;
  }
  // The spine base stands above the hips' midpoint (its place along the floor kept).
  Eigen::Vector3f& base = joints[sim::kSpineBase].position;
  base += floor.normal * (floor.height(hips) + p.spine_base * stature - floor.height(base));
}

}  // namespace pairlab::tracker
