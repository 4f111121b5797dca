// The people in front of the virtual Kinect, frame by frame: the performer simulator's take for
// the scenario's plan cell, repeated (next seed) while the stream runs, plus an intruder who
// walks through the view when the scenario asks for one.
#pragma once

#include <cstdint>
#include <vector>

#include "capture/driver/scenario.h"
#include "dataset/pose.h"

namespace pairlab::capture::driver {

struct ScenePerson {
  Pose pose;  // kinect_v2 layout, camera space
  std::uint64_t body_id = 0;
  char role = 'A';  // A, B, X (intruder)
  bool tracked = true;
};

struct SceneFrame {
  std::vector<ScenePerson> people;
  int take_cycle = 0;
  int frame_in_take = 0;
  int take_frames = 0;
  int contact_frame = -1;
  char hand_a = 'R';
  char hand_b = 'R';
};

class Scene {
 public:
  explicit Scene(const Scenario& scenario);
  // Frames are asked for in increasing order (the stream's sequence number).
  SceneFrame frame(int sequence);

 private:
  struct Take;
  void simulate_cycle(int cycle);

  Scenario scenario_;
  int cycle_ = -1;
  int cycle_start_ = 0;
  std::vector<SceneFrame> take_;  // the current cycle's frames (without the intruder)
};

// A standing or walking adult of the given height whose feet touch the floor `sensor_height_m`
// below the sensor, centred at (x, z), facing the sensor; `stride_phase` swings the legs.
Pose standing_person(double height_m, double sensor_height_m, double x, double z,
                     double stride_phase);

}  // namespace pairlab::capture::driver
