// The predicted contact: when, with which hands and where A's and B's hands will meet if they
// keep moving as they do now. Constant-velocity extrapolation of every hand pair from the last
// two frames; the pair that meets first (within `horizon_frames`) wins. A robot controller
// uses it to time its own hand; the studio shows it as a countdown.
#pragma once

#include <optional>

#include "dataset/layout.h"
#include "dataset/pose.h"
#include "dataset/types.h"

namespace pairlab::live {

struct ContactOptions {
  float contact_m = 0.12f;  // hands this close touch (a fist bump)
  int horizon_frames = 90;  // no forecast further ahead than this
};

struct ContactForecast {
  int frames_ahead = 0;  // 0: touching now
  Hand a_hand = Hand::Right;
  Hand b_hand = Hand::Right;
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // metres, camera space: between the hands
  float distance_m = 0.0f;                             // between the two hands now
};

class ContactForecaster {
 public:
  ContactForecaster(const Layout& layout, ContactOptions options = {});
  // One frame of A (tracked) and B (generated); nothing when no hand pair is closing in.
  std::optional<ContactForecast> update(const Pose& a, const Pose& b);
  void reset();

 private:
  const Layout& layout_;
  ContactOptions options_;
  // [person][hand 0: left, 1: right]: the previous frame's position, when known.
  std::optional<Eigen::Vector3f> previous_[2][2];
};

}  // namespace pairlab::live
