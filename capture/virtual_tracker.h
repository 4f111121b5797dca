// Bodies from the virtual Kinect: the simulator's ground truth, read per depth frame through
// the real OpenNI2 runtime and the virtual driver (Sensor::virtual_bodies). The ground truth's
// A/B roles are deliberately not passed on: pair assignment has to find A and B the way it does
// with a real tracker, so the virtual path tests the same code. Layout: kinect_v2.
#pragma once

#include <string>

#include "capture/body_tracker.h"
#include "capture/sensor.h"
#include "dataset/types.h"

namespace pairlab::capture {

class VirtualTracker : public BodyTracker {
 public:
  // Opens `uri` (a pairlab-virtual:// URI, or an .oni file recorded from the virtual Kinect is
  // refused: it carries no bodies) and starts its depth stream. Throws TrackerError naming the
  // URI when it cannot be opened or is not the virtual Kinect.
  explicit VirtualTracker(const std::string& uri, StreamRequest request = {});
  ~VirtualTracker() override;

  const Layout& layout() const override;
  std::string description() const override;
  std::optional<BodyFrame> next_frame(std::chrono::milliseconds timeout) override;

  Sensor& sensor() { return sensor_; }
  const std::string& uri() const { return uri_; }

 private:
  std::string uri_;
  Sensor sensor_;
};

// The virtual Kinect playing a plan cell: the participants' heights and handedness, the
// condition's hands and height, the repetition; `extra` (e.g. "speed=0&depth=off") is appended.
std::string virtual_kinect_uri(const Participant& a, const Participant& b,
                               const Condition& condition, int repetition, unsigned seed,
                               const std::string& extra = {});

// Picks the tracker for a device URI: the virtual Kinect's ground truth for pairlab-virtual://
// URIs, NiTE2 (on OpenNI2's default device) for anything else.
std::unique_ptr<BodyTracker> open_tracker(const std::string& uri);

}  // namespace pairlab::capture
