// Bodies from the virtual Kinect: the simulator's ground truth, read per depth frame through
// the real OpenNI2 runtime and the virtual driver (Sensor::virtual_bodies). The ground truth's
// A/B roles are deliberately not passed on: pair assignment has to find A and B the way it does
// with a real tracker, so the virtual path tests the same code. Layout: kinect_v2.
#pragma once

#include <filesystem>
#include <string>

#include "capture/body_tracker.h"
#include "capture/sensor.h"
// open_tracker, for the callers that found it here before the choice of tracker existed.
#include "capture/tracker_choice.h"
#include "dataset/types.h"

namespace pairlab::capture {

class VirtualTracker : public BodyTracker {
 public:
  // Opens `uri` (a pairlab-virtual:// URI, or an .oni file recorded from the virtual Kinect is
  // refused: it carries no bodies) and starts its depth stream. Throws TrackerError naming the
  // URI when it cannot be opened or is not the virtual Kinect. With `oni`, the depth is kept
  // there from the stream's first frame (begin_depth_recording, capture/take_depth.h); the
  // file is closed with the tracker.
  explicit VirtualTracker(const std::string& uri, StreamRequest request = {},
                          const std::filesystem::path& oni = {});
  ~VirtualTracker() override;

  const Layout& layout() const override;
  std::string description() const override;
  std::string name() const override { return "virtual"; }
  std::optional<BodyFrame> next_frame(std::chrono::milliseconds timeout) override;
  // Switches the virtual pair to the plan cell (Sensor::virtual_perform): the frames that follow
  // are the new take's from its first one. Frames the driver made before it took the request
  // (the old take, waiting in OpenNI2 or in flight) are skipped, as a loaded machine reads them
  // late: a session would otherwise record the end of the last performance into the new take.
  // Throws TrackerError when the driver refuses the query.
  bool perform(const std::string& cell_query) override;
  // The ground truth of the frame next_frame() returned last: where it sits in the performed
  // take (take_cycle, frame_in_take, take_frames, contact_frame) and the bodies with their roles.
  const std::optional<sim::VirtualBodies>& last_truth() const { return last_truth_; }

  Sensor& sensor() { return sensor_; }
  const std::string& uri() const { return uri_; }

 private:
  std::string uri_;
  Sensor sensor_;
  std::optional<sim::VirtualBodies> last_truth_;
  int performances_ = 0;  // perform requests the driver took (it counts mod 256)
  bool awaiting_new_take_ = false;
  int skipped_ = 0;  // old frames skipped since the request
  static constexpr int kMaxStaleFrames = 30;
};

// The plan-cell keys of the virtual Kinect's scenario for a cell: the participants' codes
// (with the study seed they fix the bodies), heights and handedness, the hands, the height and
// the repetition. Good for the device URI and for Sensor::virtual_perform.
std::string virtual_cell_query(const Participant& a, const Participant& b,
                               const HandCombination& hands, Height height, int repetition);

// The virtual Kinect playing a plan cell (virtual_cell_query) with a seed; `extra` (e.g.
// "speed=0&depth=off") is appended, and wins over the cell's keys.
std::string virtual_kinect_uri(const Participant& a, const Participant& b,
                               const Condition& condition, int repetition, unsigned seed,
                               const std::string& extra = {});

// Opens the tracker for `uri` once and closes it again, on a pooled OpenNI2 thread (callers may
// be threads that end: capture/openni_threads.h), to check an address before anything starts.
// Returns its layout name and description; throws what opening it threw.
struct TrackerProbe {
  std::string layout;
  std::string description;
};
TrackerProbe probe_tracker(const std::string& uri, const TrackerRequest& request = {});

}  // namespace pairlab::capture
