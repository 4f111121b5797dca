#include "capture/depth_stream.h"

#include <algorithm>

#include "capture/oni_file_records.h"
#include "capture/take_depth.h"

namespace pairlab::capture {
bool DepthKeeper::connected() const {
  std::lock_guard lock(mutex_);
  return stream_ != nullptr;
}

void DepthKeeper::start(const std::filesystem::path& file) {
  std::lock_guard lock(mutex_);
  if (!file_.empty())
    throw TrackerError("depth " + file.string() + ": " + file_.string() + " is still being kept");
  if (stream_ == nullptr)
    throw TrackerError("depth " + file.string() + ": no depth stream is open to keep");
  refuse_existing_depth(file, "depth");
  const bool made = make_depth_folder(file);
  try {
    stream_->begin_file(file);
  } catch (const TrackerError&) {
    remove_unkept_depth(file, made);
    throw;
  }
  file_ = file;
  folder_made_ = made;
}

void DepthKeeper::stop(bool remove) {
  std::lock_guard lock(mutex_);
  if (file_.empty()) return;
  if (stream_ != nullptr) stream_->end_file();
  if (remove) remove_unkept_depth(file_, folder_made_);
  file_.clear();
}

std::filesystem::path DepthKeeper::file() const {
  std::lock_guard lock(mutex_);
  return file_;
}

void DepthKeeper::connect(DepthStream* stream) {
  std::lock_guard lock(mutex_);
  stream_ = stream;
}

void DepthKeeper::disconnect(const DepthStream* stream) {
  std::lock_guard lock(mutex_);
  if (stream_ != stream) return;
  // The file ends with the stream: every frame the recorder was given is written. It stays
  // the keeper's until stop(), since only whoever started it knows whether a take kept it.
  stream_->end_file();
  stream_ = nullptr;
}

DepthStream::DepthStream(const std::string& uri_or_file, const std::filesystem::path& oni_path,
                         std::shared_ptr<DepthKeeper> keeper)
    : uri_(uri_or_file), keeper_(std::move(keeper)) {
  bool folder_made = false;
  bool file_begun = false;
  try {
    sensor_.open(uri_or_file);
    request_.color = false;
    if (sensor_.is_playback()) {
      // OpenNI2 writes a recording's frame count and seek table only when it closes the file;
      // of one whose recorder was killed its player gives the first frame and then nothing.
      bool closed = true;
      try {
        closed = read_oni_records(uri_or_file).complete;
      } catch (const std::exception&) {
        // Not readable as records: OpenNI2 opened it, so let it play what it can.
      }
      if (!closed) {
        throw TrackerError("depth of " + uri_ +
                           ": the recording was never closed (the program recording it was "
                           "stopped before it could end the file), so OpenNI2 cannot play it; "
                           "pairlab retrack finishes it first");
      }
      if (!oni_path.empty()) {
        throw TrackerError("depth of " + uri_ + ": a recording is not recorded again");
      }
      sensor_.set_playback_speed(0);  // every frame, as fast as the tracker reads them
    } else if (!oni_path.empty()) {
      // Before the stream starts, so the file's first frame is the stream's first frame: a
      // retrack pairs the take's frames with the file's by their order and device times.
      folder_made = begin_depth_recording(sensor_, oni_path, "depth of " + uri_);
      file_begun = true;  // from here on the file is this stream's (never one that was there)
    }
    sensor_.start(request_);
  } catch (const SensorError& e) {
    sensor_.close();
    // A file the recording began is no take's: nothing is left of a stream that never ran.
    if (file_begun) remove_unkept_depth(oni_path, folder_made);
    throw TrackerError("depth of " + uri_ + ": " + e.what());
  }
  if (keeper_) keeper_->connect(this);
}

DepthStream::~DepthStream() {
  if (keeper_) keeper_->disconnect(this);
  sensor_.close();
}

void DepthStream::begin_file(const std::filesystem::path& file) {
  try {
    sensor_.stop();
    try {
      sensor_.start_recording(file.string());
    } catch (const SensorError&) {
      sensor_.start(request_);  // the preview goes on without the file
      throw;
    }
    sensor_.start(request_);
  } catch (const SensorError& e) {
    if (sensor_.recording()) {
      try {
        sensor_.stop_recording();
      } catch (const SensorError&) {
      }
    }
    throw TrackerError("depth " + file.string() + " of " + uri_ + ": " + e.what());
  }
}

void DepthStream::end_file() {
  if (!sensor_.recording()) return;
  try {
    sensor_.stop_recording();  // flushes every frame it was given and closes the file
  } catch (const SensorError&) {
    // A stream that failed shows it at its next read; what was written stays.
  }
}

const Layout& DepthStream::layout() const {
  return kinect_v2_layout();
}

std::string DepthStream::description() const {
  const DeviceInfo& info = sensor_.info();
  return "depth of " + uri_ + (info.name.empty() ? "" : " (" + info.name + ")");
}

std::optional<BodyFrame> DepthStream::next_frame(std::chrono::milliseconds timeout) {
  try {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      if (sensor_.at_end()) throw TrackerError("depth of " + uri_ + ": end of the recording");
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      auto frame = sensor_.read(std::max(left, std::chrono::milliseconds(0)));
      if (!frame) {
        if (sensor_.at_end()) throw TrackerError("depth of " + uri_ + ": end of the recording");
        return std::nullopt;
      }
      if (frame->kind != StreamKind::Depth) continue;
      BodyFrame out;
      out.sequence = frame->index;
      out.device_time_us = static_cast<long long>(frame->device_time_us);
      out.host_time_us = frame->host_time_us();
      if (!frame->depth.empty()) out.depth = sensor_.depth_image(*frame);
      return out;
    }
  } catch (const SensorError& e) {
    throw TrackerError("depth of " + uri_ + ": " + e.what());
  }
}

bool DepthStream::perform(const std::string& cell_query) {
  if (!sensor_.is_virtual() || sensor_.is_playback()) return false;
  try {
    sensor_.virtual_perform(cell_query);
  } catch (const SensorError& e) {
    throw TrackerError("depth of " + uri_ + ": " + e.what());
  }
  return true;
}

}  // namespace pairlab::capture
