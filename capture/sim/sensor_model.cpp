#include "capture/sim/sensor_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "capture/sim/random.h"
#include "dataset/layout.h"

namespace pairlab::sim {
namespace {

// Body parts as capsules (segment between two joints, radius as a fraction of stature), coarse
// enough for "is this joint behind that part from the sensor".
struct Part {
  int from, to;
  double radius;  // x height
  bool trunk;     // torso, pelvis, head
};
constexpr std::array<Part, 16> kParts = {{
    {kSpineBase, kSpineShoulder, 0.075, true},
    {kHipLeft, kHipRight, 0.055, true},
    {kNeck, kHead, 0.060, true},
    {kShoulderLeft, kElbowLeft, 0.030, false},
    {kShoulderRight, kElbowRight, 0.030, false},
    {kElbowLeft, kWristLeft, 0.024, false},
    {kElbowRight, kWristRight, 0.024, false},
    {kWristLeft, kHandLeft, 0.025, false},
    {kWristRight, kHandRight, 0.025, false},
    {kHipLeft, kKneeLeft, 0.042, false},
    {kHipRight, kKneeRight, 0.042, false},
    {kKneeLeft, kAnkleLeft, 0.030, false},
    {kKneeRight, kAnkleRight, 0.030, false},
    {kSpineMid, kSpineShoulder, 0.075, true},
    {kAnkleLeft, kFootLeft, 0.022, false},
    {kAnkleRight, kFootRight, 0.022, false},
}};
// A joint must lie this far behind a part's surface to count as hidden.
constexpr double kOcclusionMargin = 0.03;

bool central(int joint) {
  return joint == kSpineBase || joint == kSpineMid || joint == kSpineShoulder || joint == kNeck ||
         joint == kHead || joint == kHipLeft || joint == kHipRight;
}

bool extremity(int joint) {
  return joint == kFootLeft || joint == kFootRight || joint == kHandTipLeft ||
         joint == kHandTipRight || joint == kThumbLeft || joint == kThumbRight;
}

// Squared distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9).
double segment_distance2(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                         const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-12 && e <= 1e-12) return r.squaredNorm();
  if (a <= 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-12 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + d1 * s - (p2 + d2 * t)).squaredNorm();
}

Eigen::Vector3d at(const Pose& pose, int joint) {
  return pose.position.col(joint).cast<double>();
}

struct JointNoise {
  Eigen::Vector3d jitter = Eigen::Vector3d::Zero();
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  bool was_inferred = false;
  bool has_last = false;
};

struct PersonNoise {
  std::array<JointNoise, kJoints> joints;
  int loss_left = 0;      // frames of tracking loss still to come
  int since_loss = 1000;  // frames since the last loss ended
  std::array<bool, kJoints> lost{};
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("noise model: " + what);
}

}  // namespace

void NoiseModel::validate() const {
  auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  require(in(jitter_m, 0, 0.05), "jitter_m " + std::to_string(jitter_m) + " is outside 0-0.05 m");
  require(in(depth_jitter_m, 0, 0.05),
          "depth_jitter_m " + std::to_string(depth_jitter_m) + " is outside 0-0.05 m");
  require(in(jitter_correlation, 0, 0.95),
          "jitter_correlation " + std::to_string(jitter_correlation) + " is outside 0-0.95");
  require(in(extremity_factor, 1, 5),
          "extremity_factor " + std::to_string(extremity_factor) + " is outside 1-5");
  require(in(max_tracked_error_m, 0, 0.2),
          "max_tracked_error_m " + std::to_string(max_tracked_error_m) + " is outside 0-0.2 m");
  require(in(inferred_bias_m, 0, 0.2),
          "inferred_bias_m " + std::to_string(inferred_bias_m) + " is outside 0-0.2 m");
  require(in(inferred_lag, 0, 0.95),
          "inferred_lag " + std::to_string(inferred_lag) + " is outside 0-0.95");
  require(in(max_inferred_error_m, 0, 0.5),
          "max_inferred_error_m " + std::to_string(max_inferred_error_m) + " is outside 0-0.5 m");
  require(in(foot_flicker, 0, 1),
          "foot_flicker " + std::to_string(foot_flicker) + " is outside 0-1");
  require(in(tracking_loss_per_s, 0, 10),
          "tracking_loss_per_s " + std::to_string(tracking_loss_per_s) + " is outside 0-10");
  require(tracking_loss_min_frames >= 1 && tracking_loss_max_frames >= tracking_loss_min_frames &&
              tracking_loss_max_frames <= 300,
          "tracking loss frames " + std::to_string(tracking_loss_min_frames) + "-" +
              std::to_string(tracking_loss_max_frames) + " must be 1 <= min <= max <= 300");
}

std::vector<Capsule> body_capsules(const Pose& pose, const Body& body) {
  std::vector<Capsule> capsules;
  capsules.reserve(kParts.size());
  for (const Part& part : kParts) {
    Capsule c;
    c.from_joint = part.from;
    c.to_joint = part.to;
    c.from = at(pose, part.from);
    c.to = at(pose, part.to);
    c.radius_m = part.radius * body.height_m;
    c.trunk = part.trunk;
    capsules.push_back(c);
  }
  return capsules;
}

std::vector<bool> occluded_joints(const Frame& truth, int who, const Body& a, const Body& b) {
  const Layout& layout = kinect_v2_layout();
  // Both persons' parts, each with a bounding sphere for a cheap first test.
  struct Bounded {
    Capsule capsule;
    Eigen::Vector3d centre;
    double bound;
    int owner;
  };
  std::vector<Bounded> parts;
  parts.reserve(2 * kParts.size());
  for (int other = 0; other < 2; ++other) {
    for (const Capsule& c : body_capsules(other == 0 ? truth.a : truth.b, other == 0 ? a : b)) {
      parts.push_back({c, 0.5 * (c.from + c.to), 0.5 * (c.to - c.from).norm() + c.radius_m, other});
    }
  }
  const Pose& self = who == 0 ? truth.a : truth.b;
  std::vector<bool> hidden(kJoints, false);
  for (int j = 0; j < kJoints; ++j) {
    const Eigen::Vector3d joint = at(self, j);
    const double depth = joint.norm();
    if (depth <= kOcclusionMargin) continue;
    const Eigen::Vector3d ray = joint / depth;
    const double reach = depth - kOcclusionMargin;
    const Eigen::Vector3d stop = ray * reach;
    const int parent = layout.parent[j];
    for (const Bounded& p : parts) {
      const Capsule& c = p.capsule;
      // A thin limb in front of the trunk leaves enough trunk in view for the tracker to
      // place the trunk joints: only another person's trunk hides them.
      if (central(j) && !(c.trunk && p.owner != who)) continue;
      if (p.owner == who) {
        if (c.from_joint == j || c.to_joint == j) continue;
        if (!c.trunk && (c.from_joint == parent || c.to_joint == parent)) continue;
      }
      const double along = p.centre.dot(ray);
      if (along < -p.bound || along > reach + p.bound) continue;
      if (p.centre.squaredNorm() - along * along > p.bound * p.bound) continue;
      if (segment_distance2(Eigen::Vector3d::Zero(), stop, c.from, c.to) <
          c.radius_m * c.radius_m) {
        hidden[j] = true;
        break;
      }
    }
  }
  return hidden;
}

std::vector<Frame> observe(const std::vector<Frame>& truth, const Body& a, const Body& b,
                           const NoiseModel& noise, std::uint64_t seed) {
  noise.validate();
  if (!noise.enabled) return truth;
  Rng rng(seed);
  const double fps = truth.size() > 1 && truth[1].time_s > truth[0].time_s
                         ? 1.0 / (truth[1].time_s - truth[0].time_s)
                         : 30.0;
  const double rho = noise.jitter_correlation;
  const double innovation = std::sqrt(1.0 - rho * rho);
  std::array<PersonNoise, 2> people;
  std::vector<Frame> out;
  out.reserve(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) {
    const Frame& t = truth[f];
    Frame seen;
    seen.index = t.index;
    seen.time_s = t.time_s;
    seen.host_time_us = t.host_time_us;
    for (int who = 0; who < 2; ++who) {
      const Pose& pose = who == 0 ? t.a : t.b;
      PersonNoise& person = people[who];
      Pose observed(kJoints);
      const std::vector<bool> hidden =
          noise.occlusion ? occluded_joints(t, who, a, b) : std::vector<bool>(kJoints, false);

      // After a loss the tracker holds the re-acquired limb for a moment (~0.3 s) before it
      // can lose anything again, so losses stay short rather than chaining.
      const bool may_lose = person.loss_left == 0 && person.since_loss >= fps * 0.3;
      if (may_lose && rng.chance(noise.tracking_loss_per_s / fps)) {
        person.loss_left =
            rng.integer(noise.tracking_loss_min_frames, noise.tracking_loss_max_frames);
        person.lost.fill(false);
        const double which = rng.uniform();
        auto lose = [&](std::initializer_list<int> joints) {
          for (int j : joints) person.lost[j] = true;
        };
        if (which < 0.3) {
          lose({kElbowLeft, kWristLeft, kHandLeft, kHandTipLeft, kThumbLeft});
        } else if (which < 0.6) {
          lose({kElbowRight, kWristRight, kHandRight, kHandTipRight, kThumbRight});
        } else if (which < 0.7) {
          lose({kKneeLeft, kAnkleLeft, kFootLeft});
        } else if (which < 0.8) {
          lose({kKneeRight, kAnkleRight, kFootRight});
        } else {
          person.lost.fill(true);
        }
      }
      const bool losing = person.loss_left > 0;
      if (losing) {
        --person.loss_left;
        person.since_loss = 0;
      } else {
        ++person.since_loss;
      }

      for (int j = 0; j < kJoints; ++j) {
        JointNoise& jn = person.joints[j];
        const double scale = extremity(j) ? noise.extremity_factor : 1.0;
        const Eigen::Vector3d sd(noise.jitter_m * scale, noise.jitter_m * scale,
                                 noise.depth_jitter_m * scale);
        const Eigen::Vector3d draw(rng.normal(), rng.normal(), rng.normal());
        jn.jitter = f == 0 ? Eigen::Vector3d(sd.cwiseProduct(draw))
                           : Eigen::Vector3d(rho * jn.jitter + innovation * sd.cwiseProduct(draw));
        const bool foot = j == kFootLeft || j == kFootRight || j == kAnkleLeft || j == kAnkleRight;
        const bool flicker = foot && rng.chance(noise.foot_flicker);
        const Eigen::Vector3d bias_draw(rng.normal(), rng.normal(), rng.uniform(0.5, 1.5));
        const Eigen::Vector3d truth_j = at(pose, j);

        if (losing && person.lost[j]) {
          observed.state[j] = JointState::NotTracked;
          observed.position.col(j).setZero();
          jn.was_inferred = false;
          jn.has_last = false;
          continue;
        }
        Eigen::Vector3d error = jn.jitter;
        const double tracked_cap = noise.max_tracked_error_m * (extremity(j) ? 2.0 : 1.0);
        if (error.norm() > tracked_cap) error *= tracked_cap / error.norm();
        Eigen::Vector3d position = truth_j + error;
        if (hidden[j] || flicker) {
          if (!jn.was_inferred) {
            // A new episode: the Kinect's guess sits in front of the hidden joint, toward the
            // sensor, and off to one side.
            const Eigen::Vector3d toward_sensor = -truth_j.normalized();
            jn.bias = toward_sensor * (noise.inferred_bias_m * bias_draw.z()) +
                      Eigen::Vector3d(bias_draw.x(), bias_draw.y(), 0.0) * 0.015;
          }
          Eigen::Vector3d guess = truth_j + jn.bias + 1.5 * error;
          if (jn.has_last)
            guess = noise.inferred_lag * jn.last + (1.0 - noise.inferred_lag) * guess;
          Eigen::Vector3d off = guess - truth_j;
          if (off.norm() > noise.max_inferred_error_m)
            off *= noise.max_inferred_error_m / off.norm();
          position = truth_j + off;
          observed.state[j] = JointState::Inferred;
          jn.was_inferred = true;
        } else {
          observed.state[j] = JointState::Tracked;
          jn.was_inferred = false;
        }
        observed.position.col(j) = position.cast<float>();
        jn.last = position;
        jn.has_last = true;
      }
      (who == 0 ? seen.a : seen.b) = std::move(observed);
    }
    out.push_back(std::move(seen));
  }
  return out;
}

}  // namespace pairlab::sim
