#include "capture/driver/scene.h"

#include <cmath>

#include "dataset/layout.h"

namespace pairlab::capture::driver {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Joint heights and side offsets of a 1.75 m adult standing upright (metres, feet at 0).
struct JointTemplate {
  const char* name;
  double side;  // towards the person's own left (negative x when facing the sensor)
  double up;
  double forward;  // towards the sensor
};
constexpr JointTemplate kStanding[] = {
    {"SpineBase", 0.00, 0.95, 0.00},     {"SpineMid", 0.00, 1.20, 0.00},
    {"Neck", 0.00, 1.52, 0.00},          {"Head", 0.00, 1.64, 0.01},
    {"SpineShoulder", 0.00, 1.45, 0.00}, {"ShoulderLeft", 0.18, 1.42, 0.00},
    {"ElbowLeft", 0.22, 1.15, 0.00},     {"WristLeft", 0.24, 0.90, 0.02},
    {"HandLeft", 0.24, 0.83, 0.02},      {"HandTipLeft", 0.24, 0.75, 0.02},
    {"ThumbLeft", 0.21, 0.84, 0.04},     {"ShoulderRight", -0.18, 1.42, 0.00},
    {"ElbowRight", -0.22, 1.15, 0.00},   {"WristRight", -0.24, 0.90, 0.02},
    {"HandRight", -0.24, 0.83, 0.02},    {"HandTipRight", -0.24, 0.75, 0.02},
    {"ThumbRight", -0.21, 0.84, 0.04},   {"HipLeft", 0.09, 0.93, 0.00},
    {"KneeLeft", 0.10, 0.50, 0.02},      {"AnkleLeft", 0.10, 0.08, 0.00},
    {"FootLeft", 0.10, 0.03, 0.10},      {"HipRight", -0.09, 0.93, 0.00},
    {"KneeRight", -0.10, 0.50, 0.02},    {"AnkleRight", -0.10, 0.08, 0.00},
    {"FootRight", -0.10, 0.03, 0.10},
};

}  // namespace

Pose standing_person(double height_m, double sensor_height_m, double x, double z,
                     double stride_phase) {
  const Layout& layout = kinect_v2_layout();
  Pose pose(layout.joint_count());
  const double scale = height_m / 1.75;
  const double swing = 0.25 * std::sin(stride_phase);
  for (const JointTemplate& t : kStanding) {
    const int j = layout.index_of(t.name);
    const std::string name = t.name;
    double forward = t.forward;
    const bool left = name.find("Left") != std::string::npos;
    const double sign = left ? 1.0 : -1.0;
    if (name.find("Knee") != std::string::npos) forward += sign * swing * 0.5;
    if (name.find("Ankle") != std::string::npos || name.find("Foot") != std::string::npos)
      forward += sign * swing;
    if (name.find("Hand") != std::string::npos || name.find("Wrist") != std::string::npos ||
        name.find("Thumb") != std::string::npos)
      forward -= sign * swing * 0.6;
    // Facing the sensor, the person's left is the sensor's right (-x).
    pose.position.col(j) << static_cast<float>(x - t.side * scale),
        static_cast<float>(t.up * scale - sensor_height_m), static_cast<float>(z - forward * scale);
    pose.state[j] = JointState::Tracked;
  }
  return pose;
}

struct Scene::Take {};

Scene::Scene(const Scenario& scenario) : scenario_(scenario) {}

void Scene::simulate_cycle(int cycle) {
  // PLACEHOLDER until the performer simulator lands (branch sim): A and B stand 1 m apart and
  // A's bumping hand moves towards B and back over a three-second take.
  constexpr int kFrames = 90;
  constexpr int kContact = 45;
  take_.clear();
  for (int f = 0; f < kFrames; ++f) {
    SceneFrame frame;
    frame.take_cycle = cycle;
    frame.frame_in_take = f;
    frame.take_frames = kFrames;
    frame.contact_frame = kContact;
    frame.hand_a = scenario_.hands[0];
    frame.hand_b = scenario_.hands[1];
    ScenePerson a{standing_person(scenario_.a_height_m, 1.0, 0.5, 2.5, 0.0), 1001, 'A', true};
    ScenePerson b{standing_person(scenario_.b_height_m, 1.0, -0.5, 2.5, 0.0), 1002, 'B', true};
    const double reach = 0.4 * std::sin(kPi * f / kFrames);
    const int hand = kinect_v2_layout().index_of("HandRight");
    a.pose.position(0, hand) -= static_cast<float>(reach);
    a.pose.position(1, hand) += static_cast<float>(reach);
    frame.people = {std::move(a), std::move(b)};
    take_.push_back(std::move(frame));
  }
}

SceneFrame Scene::frame(int sequence) {
  if (cycle_ < 0 || sequence - cycle_start_ >= static_cast<int>(take_.size())) {
    if (cycle_ >= 0) cycle_start_ += static_cast<int>(take_.size());
    simulate_cycle(++cycle_);
    while (sequence - cycle_start_ >= static_cast<int>(take_.size())) {
      cycle_start_ += static_cast<int>(take_.size());
      simulate_cycle(++cycle_);
    }
  }
  SceneFrame out = take_[sequence - cycle_start_];
  const int since = sequence - scenario_.intruder_at;
  if (scenario_.intruder_at >= 0 && since >= 0 && since < scenario_.intruder_frames) {
    // Walks left to right behind the pair, 1.4 m/s, so they cross the whole view.
    const double t = static_cast<double>(since) / scenario_.intruder_frames;
    const double x = 2.2 - 4.4 * t;
    ScenePerson intruder{standing_person(1.80, 1.0, x, 3.6, since * 2 * kPi / 30.0),
                         static_cast<std::uint64_t>(9000 + scenario_.intruder_at), 'X', true};
    out.people.push_back(std::move(intruder));
  }
  return out;
}

}  // namespace pairlab::capture::driver
