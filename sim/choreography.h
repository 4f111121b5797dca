// The plan of one fist bump, made from a scenario's seed before any frame is drawn: where the
// two people stand, who leads, when each hand sets off, where and when the fists meet, how
// long they hold, how they return; and the posture of each person at any time of the take.
#pragma once

#include <Eigen/Core>
#include <array>

#include "sim/kinematics.h"
#include "sim/performer.h"

namespace pairlab::sim {

// Minimum-jerk position profile (Flash & Hogan 1985): 0 at u <= 0, 1 at u >= 1, zero velocity
// and acceleration at both ends.
double minimum_jerk(double u);

// Small involuntary body sway of quiet standing: two sinusoids per axis.
struct Sway {
  std::array<double, 2> pitch_amplitude{}, pitch_hz{}, pitch_phase{};
  std::array<double, 2> roll_amplitude{}, roll_hz{}, roll_phase{};
  double pitch(double t) const;
  double roll(double t) const;
};

// One arm's part in the bump. Times in seconds from the take's first frame.
struct ArmMove {
  bool active = false;
  double start_s = 0;       // leaves the resting position
  double arrive_s = 0;      // reaches `contact` (<= contact_s: the leader may wait)
  double contact_s = 0;     // fists meet
  double truncation = 1.0;  // fraction of its minimum-jerk profile the arm completes before
                            // contact: 1 arrives at rest; below 1 strikes with some speed
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();  // hand joint at contact, world
  Eigen::Vector3d bulge = Eigen::Vector3d::Zero();    // path's mid-way offset from the line
  double recoil_end_s = 0;  // fist bounces back a little after contact until then
  Eigen::Vector3d recoil = Eigen::Vector3d::Zero();
  double return_end_s = 0;  // back at rest
};

struct PersonPlan {
  Body body;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // floor point between the ankles
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
  Eigen::Vector3d step = Eigen::Vector3d::Zero();  // shift of the whole body toward the partner
  double lean = 0;                                 // rad at contact
  double twist = 0;                                // rad at contact
  std::array<double, 2> swivel_rest{}, swivel_reach{};
  double body_start_s = 0, body_peak_s = 0, body_release_s = 0, body_end_s = 0;
  std::array<ArmMove, 2> arms;  // index Side
  Sway sway;
  double clock_offset_s = 0;
};

struct TakePlan {
  std::array<PersonPlan, 2> people;  // A, B
  int frame_count = 0;
  double contact_s = 0;
  int leader = 0;
  double reaction_delay_s = 0;
};

TakePlan plan_take(const TakeScenario& scenario);
Posture posture_at(const PersonPlan& person, double t);

}  // namespace pairlab::sim
