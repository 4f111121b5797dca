// Depth and no bodies, from any OpenNI2 device, the virtual Kinect or an .oni recording: what
// PairLab's own tracker reads (capture/pairlab_tracker.h). A recording is played with nothing
// skipped, as fast as it is read, and ends with a TrackerError ("end of the recording").
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "capture/body_tracker.h"
#include "capture/sensor.h"

namespace pairlab::capture {

class DepthStream;

// A live depth stream kept in one .oni file after another while it streams: a session keeps
// one per take, the OpenNI2 recorder attached to the very stream the tracker reads (never a
// second open of the device). The DepthStream PairLab's tracker reads connects itself
// (TrackerRequest::depth_keeper) and disconnects when it closes, which ends the file under way
// (stop() then only forgets it, or deletes it). Call it from the thread that reads the stream:
// the only one that calls OpenNI2 for it.
class DepthKeeper {
 public:
  // A depth stream is connected: files can be kept.
  bool connected() const;
  // Starts keeping the stream in `file`, making its folder when missing. The stream stops, the
  // recorder joins it and it starts again, as `pairlab record` begins its file before its
  // stream: an .oni keeps no time stamp or frame number of the device's (its own begin at 0
  // and 1), so the file's first frame is known only as the first the stream gives after this
  // returns. Throws TrackerError naming the file, with no file left behind, when no stream is
  // connected or the recorder cannot start (the stream then runs on without it, when it can).
  void start(const std::filesystem::path& file);
  // Ends the file under way (every frame it was given is written); with `remove`, deletes it,
  // and its folder when this file made it and it is left empty: a file no take kept.
  void stop(bool remove = false);
  // The file under way (or ended with its stream and not stopped yet); empty when none.
  std::filesystem::path file() const;

 private:
  friend class DepthStream;
  void connect(DepthStream* stream);
  void disconnect(const DepthStream* stream);

  mutable std::mutex mutex_;
  DepthStream* stream_ = nullptr;
  std::filesystem::path file_;
  bool folder_made_ = false;  // the file's folder was made for it
};

class DepthStream : public BodyTracker {
 public:
  // Opens `uri_or_file` and starts its depth stream; with `oni_path`, the stream is also
  // recorded there, lossless, from its first frame (a device or the virtual Kinect only; the
  // file's folder is made when missing). With `keeper`, the stream connects to it once it runs.
  // Throws TrackerError naming the URI.
  explicit DepthStream(const std::string& uri_or_file, const std::filesystem::path& oni_path = {},
                       std::shared_ptr<DepthKeeper> keeper = nullptr);
  ~DepthStream() override;

  const Layout& layout() const override;
  std::string description() const override;
  std::optional<BodyFrame> next_frame(std::chrono::milliseconds timeout) override;
  // The virtual Kinect's performers can be told; anything else returns false.
  bool perform(const std::string& cell_query) override;

  Sensor& sensor() { return sensor_; }

 private:
  friend class DepthKeeper;
  // The stream restarted with its recorder attached (DepthKeeper::start), and its end.
  void begin_file(const std::filesystem::path& file);
  void end_file();

  std::string uri_;
  Sensor sensor_;
  StreamRequest request_;
  std::shared_ptr<DepthKeeper> keeper_;
};

}  // namespace pairlab::capture
