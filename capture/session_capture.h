// The live side of a session: one thread reads the body tracker, assigns A and B, keeps the
// latest frame for the preview and pre-flight, and hands frames to the recorder of the take
// under way. When the tracker fails (device unplugged) the thread reports it, drops the
// tracker and keeps trying to open a new one from the factory, so the next take records once
// the device is back.
//
// A take's depth: attached with a file, the take's frames begin with the file's first frame
// (DepthKeeper restarts the stream with its recorder attached), so the take's frame i is the
// file's frame at the take's time_s as for `pairlab record`, and retrack lines them up.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "capture/body_tracker.h"
#include "capture/depth_stream.h"
#include "capture/frame_sink.h"
#include "capture/openni_threads.h"
#include "capture/pair_assignment.h"
#include "capture/preflight.h"
#include "capture/recorder.h"

namespace pairlab::capture {

// Opens the tracker (and its device); throws TrackerError (or any std::exception) on failure.
using TrackerFactory = std::function<std::unique_ptr<BodyTracker>()>;

struct LiveCaptureOptions {
  PairAssignmentOptions pairing;
  std::chrono::milliseconds frame_wait{200};       // one tracker wait; bounds stop latency
  std::chrono::milliseconds reconnect_every{500};  // between attempts to reopen the device
  // Receive every frame from the first one on (add_sink() for later ones).
  std::vector<std::shared_ptr<FrameSink>> sinks;
  // The depth stream of the tracker the factory opens, when it is PairLab's (the same keeper as
  // its TrackerRequest::depth_keeper): takes attached with a file keep their depth through it.
  std::shared_ptr<DepthKeeper> depth;
  // Both called on the capture thread: keep them short (the studio posts a queued signal).
  std::function<void()> on_frame;
  std::function<void(const std::string& why)> on_device_lost;
};

// What became of the depth of the take last attached (LiveCapture::take_depth).
struct TakeDepth {
  std::filesystem::path file;  // kept here: the take's frames begin with the file's first
  std::string not_kept;        // asked for and not kept: why (the file is deleted)
};

struct LiveSnapshot {
  bool sensor_open = false;
  std::string description;  // the tracker's
  std::string tracker;      // its name (BodyTracker::name)
  std::string layout;       // the tracker's layout name, empty until one opened
  std::string error;        // the last failure (open or stream), empty when none
  long long frames = 0;     // since the capture started
  int disconnects = 0;
  double since_last_frame_s = 1e9;
  std::optional<PairedFrame> latest;
  std::shared_ptr<const DepthImage> depth;  // of the latest frame, when the tracker gives it
  int bodies_in_view = 0;
  std::optional<Eigen::Vector3f> a_centre;
  std::optional<Eigen::Vector3f> b_centre;
  PairReport take_report;  // of the frames since the last attach()
  bool recording = false;
  // The plan cell the virtual performers act (a perform() query); empty when none was asked
  // for or the tracker cannot be told (real people).
  std::string performing;
  std::string perform_error;  // why the last perform() was refused, empty when it was not
};

class LiveCapture {
 public:
  LiveCapture(TrackerFactory factory, LiveCaptureOptions options = {});
  ~LiveCapture();
  LiveCapture(const LiveCapture&) = delete;
  LiveCapture& operator=(const LiveCapture&) = delete;

  LiveSnapshot snapshot() const;
  PreflightInput preflight_input() const;

  // From the next frame on, frames go to `recorder`, numbered from 0 with a fresh pair report.
  // With `depth_file`, the depth is kept there (LiveCaptureOptions::depth) and the take's frames
  // begin with the file's first frame; a file that cannot begin is deleted and the take goes
  // on without it (take_depth() says why).
  void attach(std::shared_ptr<Recorder> recorder, const std::filesystem::path& depth_file = {});
  // Stops handing frames over; returns the recorder that was attached. Its depth file ends on
  // the capture thread before its next read.
  std::shared_ptr<Recorder> detach();
  // The depth of the take last attached, as it stands (final once detached).
  TakeDepth take_depth() const;

  // From the next frame on, `sink` gets every frame (besides the recorder of the take), until
  // removed. The frames keep the numbering of the take under way.
  void add_sink(std::shared_ptr<FrameSink> sink);
  void remove_sink(const FrameSink* sink);

  // The virtual performers act this plan cell (virtual_cell_query) from the next frame. The
  // tracker belongs to the capture thread, so the request is run there before its next read,
  // and again on a tracker reopened after a device loss (a new device plays its URI's cell).
  void perform(const std::string& cell_query);

 private:
  void run();
  void read_frame();
  void handle(const BodyFrame& frame);
  void run_perform();
  void run_depth();
  void give_up_depth(const std::string& why);
  bool take_waits_for_depth();

  // How far the depth of the take under way has come (guarded by mutex_).
  enum class DepthPhase {
    None,       // no file asked for
    Asked,      // the file is to begin before the next read
    Begun,      // the file began: the next frame read is its first, and the take's
    Kept,       // the take began with the file's first frame
    Abandoned,  // not kept: depth_why_ says why
  };

  TrackerFactory factory_;
  LiveCaptureOptions options_;
  std::atomic<bool> stop_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_;

  mutable std::mutex
      mutex_;  // guards the snapshot, the recorder, the sinks, restart_ and perform_*
  LiveSnapshot snapshot_;
  long long last_frame_host_us_ = 0;
  std::shared_ptr<Recorder> recorder_;
  std::vector<std::shared_ptr<FrameSink>> sinks_;
  bool restart_ = false;
  std::string perform_query_;  // the last perform() request, kept for a reopened tracker
  bool perform_pending_ = false;
  std::filesystem::path depth_wanted_;  // the take's file; empty: none
  DepthPhase depth_phase_ = DepthPhase::None;
  std::string depth_why_;
  TakeDepth depth_outcome_;  // of the take last detached

  // The file the keeper writes and whether a take kept it (capture thread only).
  std::filesystem::path depth_open_;
  bool depth_open_kept_ = false;

  std::unique_ptr<BodyTracker> tracker_;    // capture thread only
  std::unique_ptr<PairAssigner> assigner_;  // capture thread only
  // A pooled thread, not a std::thread: this thread calls OpenNI2 (the tracker opens the
  // sensor) and such a thread must never exit (see capture/openni_threads.h).
  std::shared_ptr<OpenniThreads::Ticket> thread_;
};

}  // namespace pairlab::capture
