// A small hand-written fist bump for tests that need exact answers (the cleaning operations,
// the signal filters): two kinect_v2 skeletons facing each other across x, the chosen hands
// meeting at a known frame, optional jitter and untracked frames. The simulator (sim/)
// is the realistic source; this one is simple enough to reason about.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "dataset/layout.h"
#include "dataset/pose.h"
#include "dataset/types.h"

namespace pairlab::annotate::testing {

struct FistBump {
  int frames = 90;
  int contact = 45;
  Hand hand_a = Hand::Right;
  Hand hand_b = Hand::Right;
  double jitter_m = 0.0;  // standard deviation per coordinate
  unsigned seed = 1;
  bool with_b = true;
};

inline Pose standing(const Layout& layout, const Eigen::Vector3f& chest, float facing_x) {
  Pose p(layout.joint_count());
  // Right of a person facing f with +y up is f x up: facing -x gives right = -z.
  const Eigen::Vector3f right(0, 0, facing_x);
  auto put = [&](const char* name, const Eigen::Vector3f& at) {
    const int j = layout.index_of(name);
    p.position.col(j) = at;
    p.state[j] = JointState::Tracked;
  };
  const Eigen::Vector3f up(0, 1, 0);
  put("SpineShoulder", chest);
  put("Neck", chest + 0.08f * up);
  put("Head", chest + 0.25f * up);
  put("SpineMid", chest - 0.25f * up);
  put("SpineBase", chest - 0.5f * up);
  for (int side = 0; side < 2; ++side) {
    const float s = side == 0 ? 1.0f : -1.0f;  // right, left
    const std::string n = side == 0 ? "Right" : "Left";
    const Eigen::Vector3f shoulder = chest + 0.18f * s * right;
    put(("Shoulder" + n).c_str(), shoulder);
    put(("Elbow" + n).c_str(), shoulder - 0.28f * up);
    put(("Wrist" + n).c_str(), shoulder - 0.52f * up);
    put(("Hand" + n).c_str(), shoulder - 0.58f * up);
    put(("HandTip" + n).c_str(), shoulder - 0.66f * up);
    put(("Thumb" + n).c_str(), shoulder - 0.60f * up);
    const Eigen::Vector3f hip = chest - 0.5f * up + 0.1f * s * right;
    put(("Hip" + n).c_str(), hip);
    put(("Knee" + n).c_str(), hip - 0.45f * up);
    put(("Ankle" + n).c_str(), hip - 0.85f * up);
    put(("Foot" + n).c_str(), hip - 0.9f * up + Eigen::Vector3f(0.1f * facing_x, 0, 0));
  }
  return p;
}

// Moves the hand (and wrist, elbow, tip, thumb) of `side` toward `target` by `s` in [0, 1].
inline void reach(const Layout& layout, Pose& p, Hand side, const Eigen::Vector3f& target,
                  float s) {
  const std::string n = side == Hand::Left ? "Left" : "Right";
  const int hand = layout.index_of("Hand" + n);
  const Eigen::Vector3f rest = p.position.col(hand);
  const Eigen::Vector3f delta = s * (target - rest);
  for (const char* part : {"Hand", "HandTip", "Thumb", "Wrist"}) {
    p.position.col(layout.index_of(std::string(part) + n)) += delta;
  }
  p.position.col(layout.index_of("Elbow" + n)) += 0.5f * delta;
}

inline std::vector<Frame> make_fist_bump(const FistBump& spec) {
  const Layout& layout = kinect_v2_layout();
  std::mt19937 rng(spec.seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(spec.jitter_m));
  const Eigen::Vector3f chest_a(0.45f, 0.35f, 3.0f);
  const Eigen::Vector3f chest_b(-0.45f, 0.33f, 3.0f);
  auto side_z = [](Hand hand, float facing_x) {
    return (hand == Hand::Right ? 0.18f : -0.18f) * facing_x;
  };
  std::vector<Frame> frames;
  for (int f = 0; f < spec.frames; ++f) {
    Frame frame;
    frame.index = f;
    frame.time_s = f / 30.0;
    frame.host_time_us = 1000 + static_cast<long long>(f) * 33333;
    frame.a = standing(layout, chest_a, -1.0f);
    frame.b = spec.with_b ? standing(layout, chest_b, +1.0f) : Pose(layout.joint_count());
    // Minimum-jerk approach over 20 frames and the same way back, symmetric about the contact.
    const double u = std::clamp(1.0 - std::abs(f - spec.contact) / 20.0, 0.0, 1.0);
    const float s = static_cast<float>(u * u * u * (10.0 - 15.0 * u + 6.0 * u * u));
    auto meet = [&](Hand a, Hand b, float gap) {
      const float z = 3.0f + 0.5f * (side_z(a, -1.0f) + side_z(b, 1.0f));
      return Eigen::Vector3f(gap, 0.2f, z);
    };
    auto move = [&](Pose& p, Hand used, Hand partner, float facing_x) {
      const float gap = -0.04f * facing_x;  // fists touch: centres 8 cm apart
      if (used == Hand::Both) {
        for (Hand h : {Hand::Left, Hand::Right}) {
          const Hand other = h == Hand::Left ? Hand::Right : Hand::Left;
          reach(layout, p, h, facing_x < 0 ? meet(h, other, gap) : meet(other, h, gap), s);
        }
      } else {
        const Hand other =
            partner == Hand::Both ? (used == Hand::Left ? Hand::Right : Hand::Left) : partner;
        reach(layout, p, used, facing_x < 0 ? meet(used, other, gap) : meet(other, used, gap), s);
      }
    };
    move(frame.a, spec.hand_a, spec.hand_b, -1.0f);
    if (spec.with_b) move(frame.b, spec.hand_b, spec.hand_a, 1.0f);
    if (spec.jitter_m > 0.0) {
      for (Pose* p : {&frame.a, &frame.b}) {
        for (int j = 0; j < p->joint_count(); ++j) {
          if (!p->known(j)) continue;
          for (int axis = 0; axis < 3; ++axis) p->position(axis, j) += noise(rng);
        }
      }
    }
    frames.push_back(frame);
  }
  return frames;
}

}  // namespace pairlab::annotate::testing
