// The capture thread's seam: every tracker frame, after pair assignment, goes to each sink
// attached to the live capture (the recorder of a take, the live partner, ...). A sink is
// called on the capture thread and must return at once; one that has slow work to do queues
// the frame (QueuedSink: bounded, drop-oldest, counted) and does it on its own thread, so no
// consumer can hold back the sensor or another consumer.
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

#include "capture/body_tracker.h"
#include "capture/frame_queue.h"
#include "capture/pair_assignment.h"

namespace pairlab::capture {

// One tracker frame as the sinks get it.
struct CapturedFrame {
  PairedFrame paired;               // A and B as pair assignment found them
  long long sequence = 0;           // the device's frame number (restarts on a reopened device)
  long long device_time_us = 0;     // device clock
  long long host_time_us = 0;       // host steady clock at arrival (host_now_us())
  std::vector<TrackedBody> bodies;  // every body in view, as the tracker gave them
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // On the capture thread, once per frame: must never wait for anything slow.
  virtual void offer(const CapturedFrame& frame) = 0;
};

// Frames queued for a consumer thread; when the consumer falls behind the oldest frame is
// dropped and counted (FrameQueue).
class QueuedSink : public FrameSink {
 public:
  explicit QueuedSink(std::size_t capacity) : queue_(capacity) {}
  void offer(const CapturedFrame& frame) override { queue_.push(frame); }
  std::vector<CapturedFrame> take(std::size_t max_frames, std::chrono::milliseconds timeout) {
    return queue_.pop_batch(max_frames, timeout);
  }
  // Later frames are dropped (and counted); queued ones can still be taken.
  void close() { queue_.close(); }
  bool closed_and_empty() const { return queue_.closed_and_empty(); }
  long long offered() const { return queue_.pushed(); }
  long long dropped() const { return queue_.dropped(); }

 private:
  FrameQueue<CapturedFrame> queue_;
};

}  // namespace pairlab::capture
