#include "capture/sensor.h"

#include <OpenNI.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "capture/oni_file_records.h"
#include "capture/oni_trim.h"
#include "capture/openni_threads.h"
#include "dataset/timeouts.h"

namespace pairlab::capture {
namespace {

using Clock = std::chrono::steady_clock;

std::string pixel_format_name(int format) {
  switch (static_cast<openni::PixelFormat>(format)) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM:
      return "depth-1mm";
    case openni::PIXEL_FORMAT_DEPTH_100_UM:
      return "depth-100um";
    case openni::PIXEL_FORMAT_SHIFT_9_2:
      return "shift-9-2";
    case openni::PIXEL_FORMAT_SHIFT_9_3:
      return "shift-9-3";
    case openni::PIXEL_FORMAT_RGB888:
      return "rgb888";
    case openni::PIXEL_FORMAT_YUV422:
      return "yuv422";
    case openni::PIXEL_FORMAT_GRAY8:
      return "gray8";
    case openni::PIXEL_FORMAT_GRAY16:
      return "gray16";
    case openni::PIXEL_FORMAT_JPEG:
      return "jpeg";
    case openni::PIXEL_FORMAT_YUYV:
      return "yuyv";
  }
  return "format-" + std::to_string(format);
}

StreamMode to_mode(const openni::VideoMode& m) {
  return {m.getResolutionX(), m.getResolutionY(), m.getFps(), static_cast<int>(m.getPixelFormat())};
}

openni::VideoMode to_openni(const StreamMode& m) {
  openni::VideoMode v;
  v.setResolution(m.width, m.height);
  v.setFps(m.fps);
  v.setPixelFormat(static_cast<openni::PixelFormat>(m.pixel_format));
  return v;
}

std::vector<StreamMode> modes_of(const openni::SensorInfo* info) {
  std::vector<StreamMode> out;
  if (info == nullptr) return out;
  const auto& modes = info->getSupportedVideoModes();
  for (int i = 0; i < modes.getSize(); ++i) out.push_back(to_mode(modes[i]));
  return out;
}

bool virtual_uri(const std::string& uri) {
  return uri.rfind("pairlab-virtual://", 0) == 0;
}

}  // namespace

std::string sensor_state_name(SensorState state) {
  switch (state) {
    case SensorState::Closed:
      return "closed";
    case SensorState::Open:
      return "open";
    case SensorState::Streaming:
      return "streaming";
    case SensorState::Failed:
      return "failed";
  }
  return "unknown";
}

std::string StreamMode::text() const {
  return std::to_string(width) + "x" + std::to_string(height) + "@" + std::to_string(fps) + " " +
         pixel_format_name(pixel_format);
}

bool DeviceInfo::is_virtual() const {
  return virtual_uri(uri);
}

long long SensorFrame::host_time_us() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(host_time.time_since_epoch())
      .count();
}

// ---- the sensor's state ------------------------------------------------------------------

struct Sensor::Impl {
  mutable std::mutex mutex;
  std::condition_variable arrived;
  std::condition_variable room;  // read() took a frame from the queue
  SensorState state = SensorState::Closed;
  std::string failure;
  DeviceInfo info;
  bool is_virtual = false;
  bool playback = false;

  openni::Device device;
  openni::VideoStream depth;
  openni::VideoStream color;
  bool color_started = false;
  float depth_hfov = 0.0f;  // radians, as the depth stream reports them; 0: not said
  float depth_vfov = 0.0f;
  std::unique_ptr<openni::Recorder> recorder;
  std::string recording_path;  // the recorder's file

  std::shared_ptr<OpenniThreads::Ticket> reader;  // the pooled thread running reader_loop
  std::atomic<bool> stop_reader{false};
  std::deque<SensorFrame> queue;
  StreamRequest request;
  std::function<void(const SensorFrame&)> on_frame;
  std::function<void(const std::string&)> on_failure;
  SensorCounters counters;
  int last_depth_index = -1;
  std::uint64_t last_depth_time = 0;
  long long depth_delivered = 0;
  int playback_total = -1;
  Clock::time_point last_frame_at;

  void fail(const std::string& reason);
  void reader_loop();
  void stop_reading();
  // Closes the recorder (every queued frame written) and cuts the padding its close leaves.
  void end_recording();
  void acknowledge(int index);
  void guard(const char* call, std::initializer_list<SensorState> allowed) const;
};

// OpenNI2 reports disconnects to process-wide listeners; this one forwards them to the sensors
// that have that device open. Lock order: the watch, then a sensor's own mutex.
class DisconnectWatch : public openni::OpenNI::DeviceDisconnectedListener,
                        public openni::OpenNI::DeviceStateChangedListener {
 public:
  using Notify = std::function<void(const std::string& reason)>;
  static DisconnectWatch& instance() {
    static DisconnectWatch* watch = [] {
      auto* w = new DisconnectWatch;  // lives as long as the OpenNI2 runtime
      openni::OpenNI::addDeviceDisconnectedListener(w);
      openni::OpenNI::addDeviceStateChangedListener(w);
      return w;
    }();
    return *watch;
  }
  void add(const std::string& uri, const void* sensor, Notify notify) {
    std::lock_guard lock(mutex_);
    sensors_[uri][sensor] = std::move(notify);
  }
  void remove(const void* sensor) {
    std::lock_guard lock(mutex_);
    for (auto& [uri, map] : sensors_) map.erase(sensor);
  }
  void onDeviceDisconnected(const openni::DeviceInfo* info) override {
    notify(info->getUri(), "device disconnected");
  }
  void onDeviceStateChanged(const openni::DeviceInfo* info, openni::DeviceState state) override {
    if (state == openni::DEVICE_STATE_ERROR) notify(info->getUri(), "device reported an error");
  }

 private:
  void notify(const std::string& uri, const std::string& what) {
    std::lock_guard lock(mutex_);
    auto it = sensors_.find(uri);
    if (it == sensors_.end()) return;
    for (auto& [sensor, callback] : it->second) callback(what + ": " + uri);
  }
  std::mutex mutex_;
  std::map<std::string, std::map<const void*, Notify>> sensors_;
};

// The devices this process has open through a Sensor, with their modes. A second
// openni::Device on a URI a Sensor streams from (the device list reading modes while a session
// streams) broke that Sensor: its ground-truth requests then found no frames ("no ground truth
// for frame 0"), seen as a lost device. So Sensor::devices reads an open device's modes from
// here instead of opening it again, and the list's short opens and the Sensors' opens and closes
// take turns, so neither sees the other half done.
class OpenDevices {
 public:
  static OpenDevices& instance() {
    static OpenDevices* devices = new OpenDevices;  // lives as long as the OpenNI2 runtime
    return *devices;
  }
  std::mutex turn;  // around a Sensor's open or close, and around a listing's open..close
  void add(const void* sensor, const DeviceInfo& info) {
    std::lock_guard lock(mutex_);
    open_[sensor] = info;
  }
  void remove(const void* sensor) {
    std::lock_guard lock(mutex_);
    open_.erase(sensor);
  }
  std::optional<DeviceInfo> find(const std::string& uri) {
    std::lock_guard lock(mutex_);
    for (const auto& [sensor, info] : open_)
      if (info.uri == uri) return info;
    return std::nullopt;
  }

 private:
  std::mutex mutex_;
  std::map<const void*, DeviceInfo> open_;
};

void Sensor::Impl::fail(const std::string& reason) {
  std::function<void(const std::string&)> callback;
  {
    std::lock_guard lock(mutex);
    if (state == SensorState::Failed || state == SensorState::Closed) return;
    state = SensorState::Failed;
    failure = reason;
    callback = on_failure;
  }
  arrived.notify_all();
  if (callback) callback(reason);
}

void Sensor::Impl::guard(const char* call, std::initializer_list<SensorState> allowed) const {
  const SensorState now = state;
  for (SensorState s : allowed)
    if (s == now) return;
  std::string need;
  for (SensorState s : allowed) need += (need.empty() ? "" : " or ") + sensor_state_name(s);
  std::string detail = "the sensor is " + sensor_state_name(now) + ", this needs it " + need;
  if (now == SensorState::Failed) detail += " (" + failure + ")";
  throw SensorError(call, info.uri, detail);
}

void Sensor::Impl::acknowledge(int index) {
  if (!is_virtual) return;
  std::int32_t frame = index;
  // A failed acknowledgement only slows a lockstep stream down to the driver's patience.
  device.invoke(sim::kVirtualCommandAcknowledge, &frame, sizeof frame);
}

void Sensor::Impl::reader_loop() {
  openni::VideoStream* streams[2] = {&depth, &color};
  const int count = color_started ? 2 : 1;
  while (!stop_reader) {
    if (playback && playback_total >= 0 && depth_delivered >= playback_total) {
      // The whole file is delivered: stop asking, or the player would start it again.
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    if (playback) {
      // A file is read at the pace of whoever reads its frames: with the queue full the reader
      // waits rather than drop the oldest, which is what a live stream must do (measured: a
      // retrack's first slow frames cost a 6 s recording frames 14 to 110, and with them the
      // retrack). OpenNI's manual speed gives the next frame only when it is asked for.
      std::unique_lock lock(mutex);
      room.wait_for(lock, std::chrono::milliseconds(100), [&] {
        return queue.size() < request.queue_capacity || on_frame || stop_reader;
      });
      if (queue.size() >= request.queue_capacity && !on_frame) continue;
    }
    int which = -1;
    const openni::Status waited = openni::OpenNI::waitForAnyStream(streams, count, &which, 100);
    if (stop_reader) break;
    if (waited == openni::STATUS_TIME_OUT) {
      const auto silent = Clock::now() - last_frame_at;
      const bool finished = playback && playback_total >= 0 && depth_delivered >= playback_total;
      const auto stall = scaled(request.stall_timeout);
      if (!playback && !finished && silent > stall) {
        fail("no frames from " + info.uri + " for " + std::to_string(stall.count()) + " ms");
      }
      {
        std::lock_guard lock(mutex);
        if (state == SensorState::Failed) break;
      }
      continue;
    }
    if (waited != openni::STATUS_OK) {
      fail("OpenNI::waitForAnyStream on " + info.uri + ": " + openni_status_name(waited) + " (" +
           openni::OpenNI::getExtendedError() + ")");
      break;
    }
    openni::VideoFrameRef ref;
    const openni::Status read = streams[which]->readFrame(&ref);
    const auto host_time = Clock::now();
    if (read != openni::STATUS_OK || !ref.isValid()) {
      fail("VideoStream::readFrame on " + info.uri + ": " + openni_status_name(read) + " (" +
           openni::OpenNI::getExtendedError() + ")");
      break;
    }
    SensorFrame frame;
    frame.kind = which == 0 ? StreamKind::Depth : StreamKind::Color;
    frame.index = ref.getFrameIndex();
    frame.device_time_us = ref.getTimestamp();
    frame.host_time = host_time;
    frame.width = ref.getWidth();
    frame.height = ref.getHeight();
    const auto* bytes = static_cast<const std::uint8_t*>(ref.getData());
    const int stride = ref.getStrideInBytes();
    if (frame.kind == StreamKind::Depth) {
      frame.depth.resize(static_cast<std::size_t>(frame.width) * frame.height);
      for (int y = 0; y < frame.height; ++y)
        std::memcpy(frame.depth.data() + static_cast<std::size_t>(y) * frame.width,
                    bytes + static_cast<std::size_t>(y) * stride, frame.width * 2);
    } else {
      frame.color.assign(bytes, bytes + ref.getDataSize());
    }

    std::function<void(const SensorFrame&)> callback;
    {
      std::lock_guard lock(mutex);
      last_frame_at = host_time;
      ++counters.frames;
      if (frame.kind == StreamKind::Depth) {
        ++depth_delivered;
        if (last_depth_index >= 0) {
          const int step = frame.index - last_depth_index;
          if (step > 1) counters.dropped += step - 1;
          const int fps = std::max(1, ref.getVideoMode().getFps());
          const double period = 1e6 / fps;
          const double expected = period * std::max(step, 1);
          const double actual =
              static_cast<double>(frame.device_time_us) - static_cast<double>(last_depth_time);
          if (actual < 0 || std::abs(actual - expected) > period / 2) ++counters.timestamp_jumps;
        }
        last_depth_index = frame.index;
        last_depth_time = frame.device_time_us;
      }
      callback = on_frame;
      if (!callback) {
        if (queue.size() >= request.queue_capacity) {
          queue.pop_front();
          ++counters.queue_overflows;
        }
        queue.push_back(frame);
      }
    }
    if (callback) {
      callback(frame);
      if (request.auto_acknowledge && frame.kind == StreamKind::Depth) acknowledge(frame.index);
    } else {
      arrived.notify_all();
    }
  }
}

void Sensor::Impl::end_recording() {
  recorder->stop();
  recorder->destroy();  // flushes every queued frame and closes the file
  recorder.reset();
  trim_closed_recording(recording_path);  // OpenNI2's close doubles the file (oni_trim.h)
  sync_closed_recording(recording_path);
  recording_path.clear();
}

void Sensor::Impl::stop_reading() {
  stop_reader = true;
  if (reader) reader->wait();
  reader.reset();
  stop_reader = false;
}

// ---- public API ----------------------------------------------------------------------------

Sensor::Sensor() : impl_(std::make_unique<Impl>()) {}

Sensor::~Sensor() {
  close();
}

std::vector<DeviceInfo> Sensor::devices(bool with_modes) {
  ensure_openni();
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<DeviceInfo> out;
  for (int i = 0; i < list.getSize(); ++i) {
    DeviceInfo info;
    info.uri = list[i].getUri();
    info.vendor = list[i].getVendor();
    info.name = list[i].getName();
    info.usb_vendor_id = list[i].getUsbVendorId();
    info.usb_product_id = list[i].getUsbProductId();
    if (with_modes) {
      std::lock_guard turn(OpenDevices::instance().turn);
      if (auto open = OpenDevices::instance().find(info.uri)) {
        info.depth_modes = open->depth_modes;
        info.color_modes = open->color_modes;
        out.push_back(std::move(info));
        continue;
      }
      openni::Device device;
      if (device.open(info.uri.c_str()) == openni::STATUS_OK) {
        info.depth_modes = modes_of(device.getSensorInfo(openni::SENSOR_DEPTH));
        info.color_modes = modes_of(device.getSensorInfo(openni::SENSOR_COLOR));
        device.close();
      } else {
        info.modes_error = openni::OpenNI::getExtendedError();
      }
    }
    out.push_back(std::move(info));
  }
  return out;
}

bool Sensor::wait_for_device(const std::string& uri, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (true) {
    for (const DeviceInfo& d : devices(false))
      if (d.uri == uri) return true;
    if (Clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
}

void Sensor::open(const std::string& uri) {
  ensure_openni();
  Impl& s = *impl_;
  std::lock_guard turn(OpenDevices::instance().turn);
  std::unique_lock lock(s.mutex);
  s.guard("Sensor::open", {SensorState::Closed});
  s.info = DeviceInfo{};
  s.info.uri = uri;
  check_openni(s.device.open(uri.c_str()), "Device::open", uri);  // URI or .oni path
  try {
    const openni::DeviceInfo& di = s.device.getDeviceInfo();
    s.info.uri = di.getUri();
    s.info.vendor = di.getVendor();
    s.info.name = di.getName();
    s.info.usb_vendor_id = di.getUsbVendorId();
    s.info.usb_product_id = di.getUsbProductId();
    s.info.depth_modes = modes_of(s.device.getSensorInfo(openni::SENSOR_DEPTH));
    s.info.color_modes = modes_of(s.device.getSensorInfo(openni::SENSOR_COLOR));
    s.is_virtual = virtual_uri(s.info.uri);
    s.playback = s.device.isFile();
    if (!s.device.hasSensor(openni::SENSOR_DEPTH))
      throw SensorError("Device::hasSensor(depth)", s.info.uri, "the device has no depth stream");
    check_openni(s.depth.create(s.device, openni::SENSOR_DEPTH), "VideoStream::create(depth)",
                 s.info.uri);
    if (s.device.hasSensor(openni::SENSOR_COLOR))
      check_openni(s.color.create(s.device, openni::SENSOR_COLOR), "VideoStream::create(color)",
                   s.info.uri);
    if (s.playback) {
      openni::PlaybackControl* control = s.device.getPlaybackControl();
      // Without repeat, OniFile's player thread spins at the end of the file, racing the
      // stream's destruction (crashes seen here). With repeat it idles, and the reader stops
      // at the recorded frame count instead, so nothing is delivered twice.
      check_openni(control->setRepeatEnabled(true), "PlaybackControl::setRepeatEnabled", uri);
      s.playback_total = control->getNumberOfFrames(s.depth);
    }
  } catch (...) {
    if (s.color.isValid()) s.color.destroy();
    if (s.depth.isValid()) s.depth.destroy();
    s.device.close();
    throw;
  }
  s.counters = {};
  s.failure.clear();
  s.state = SensorState::Open;
  OpenDevices::instance().add(&s, s.info);
  lock.unlock();
  DisconnectWatch::instance().add(s.info.uri, &s, [&s](const std::string& why) { s.fail(why); });
}

void Sensor::start(const StreamRequest& request) {
  Impl& s = *impl_;
  std::lock_guard lock(s.mutex);
  s.guard("Sensor::start", {SensorState::Open});
  s.request = request;
  if (s.recorder && request.depth_mode && *request.depth_mode != to_mode(s.depth.getVideoMode()))
    throw SensorError("Sensor::start", s.info.uri,
                      "the .oni recording fixed the depth mode; set the mode before recording");
  if (request.depth_mode)
    check_openni(s.depth.setVideoMode(to_openni(*request.depth_mode)),
                 "VideoStream::setVideoMode(depth " + request.depth_mode->text() + ")", s.info.uri);
  check_openni(s.depth.start(), "VideoStream::start(depth)", s.info.uri);
  s.depth_hfov = s.depth.getHorizontalFieldOfView();
  s.depth_vfov = s.depth.getVerticalFieldOfView();
  s.color_started = false;
  if (request.color && s.color.isValid()) {
    if (request.color_mode)
      check_openni(s.color.setVideoMode(to_openni(*request.color_mode)),
                   "VideoStream::setVideoMode(color " + request.color_mode->text() + ")",
                   s.info.uri);
    const openni::Status started = s.color.start();
    if (started != openni::STATUS_OK) {
      s.depth.stop();
      check_openni(started, "VideoStream::start(color)", s.info.uri);
    }
    s.color_started = true;
  }
  s.queue.clear();
  s.last_depth_index = -1;
  s.depth_delivered = 0;
  s.last_frame_at = Clock::now();
  s.state = SensorState::Streaming;
  s.reader = OpenniThreads::run([&s] { s.reader_loop(); });
  s.acknowledge(-1);
}

void Sensor::stop() {
  Impl& s = *impl_;
  {
    std::lock_guard lock(s.mutex);
    s.guard("Sensor::stop", {SensorState::Streaming, SensorState::Failed});
  }
  s.stop_reading();
  std::lock_guard lock(s.mutex);
  if (s.depth.isValid()) s.depth.stop();
  if (s.color_started) s.color.stop();
  s.color_started = false;
  if (s.state == SensorState::Streaming) s.state = SensorState::Open;
}

void Sensor::close() noexcept {
  Impl& s = *impl_;
  DisconnectWatch::instance().remove(&s);
  s.stop_reading();
  std::lock_guard turn(OpenDevices::instance().turn);
  OpenDevices::instance().remove(&s);
  std::lock_guard lock(s.mutex);
  if (s.state == SensorState::Closed) return;
  if (s.recorder) s.end_recording();
  if (s.depth.isValid()) {
    s.depth.stop();
    s.depth.destroy();
  }
  if (s.color.isValid()) {
    s.color.stop();
    s.color.destroy();
  }
  s.color_started = false;
  s.device.close();
  s.queue.clear();
  s.state = SensorState::Closed;
  s.failure.clear();
}

SensorState Sensor::state() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->state;
}

std::string Sensor::failure() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->failure;
}

const DeviceInfo& Sensor::info() const {
  return impl_->info;
}
bool Sensor::is_virtual() const {
  return impl_->is_virtual;
}
bool Sensor::is_playback() const {
  return impl_->playback;
}

bool Sensor::has(StreamKind kind) const {
  std::lock_guard lock(impl_->mutex);
  return kind == StreamKind::Depth ? impl_->depth.isValid() : impl_->color.isValid();
}

std::vector<StreamMode> Sensor::modes(StreamKind kind) const {
  return kind == StreamKind::Depth ? impl_->info.depth_modes : impl_->info.color_modes;
}

StreamMode Sensor::mode(StreamKind kind) const {
  Impl& s = *impl_;
  std::lock_guard lock(s.mutex);
  s.guard("Sensor::mode", {SensorState::Open, SensorState::Streaming});
  openni::VideoStream& stream = kind == StreamKind::Depth ? s.depth : s.color;
  if (!stream.isValid()) throw SensorError("Sensor::mode", s.info.uri, "no such stream");
  return to_mode(stream.getVideoMode());
}

void Sensor::set_mode(StreamKind kind, const StreamMode& mode) {
  Impl& s = *impl_;
  bool streaming;
  {
    std::lock_guard lock(s.mutex);
    s.guard("Sensor::set_mode", {SensorState::Open, SensorState::Streaming});
    streaming = s.state == SensorState::Streaming;
  }
  openni::VideoStream& stream = kind == StreamKind::Depth ? s.depth : s.color;
  if (!stream.isValid()) throw SensorError("Sensor::set_mode", s.info.uri, "no such stream");
  const auto& modes = kind == StreamKind::Depth ? s.info.depth_modes : s.info.color_modes;
  if (std::find(modes.begin(), modes.end(), mode) == modes.end())
    throw SensorError("Sensor::set_mode", s.info.uri, "the device has no mode " + mode.text());
  if (recording())
    throw SensorError("Sensor::set_mode", s.info.uri,
                      "an .oni file records one mode per stream; stop recording first");
  if (!streaming) {
    std::lock_guard lock(s.mutex);
    check_openni(stream.setVideoMode(to_openni(mode)),
                 "VideoStream::setVideoMode(" + mode.text() + ")", s.info.uri);
    return;
  }
  // Drivers differ in whether a running stream may change mode: restart it around the switch.
  s.stop_reading();
  std::lock_guard lock(s.mutex);
  stream.stop();
  const openni::Status set = stream.setVideoMode(to_openni(mode));
  const openni::Status started = stream.start();
  // Frames of the old mode still queued would reach a consumer that asked for the new one (a
  // lockstep stream queues one more frame on each acknowledgement).
  s.queue.clear();
  s.last_depth_index = -1;
  s.last_frame_at = Clock::now();
  s.reader = OpenniThreads::run([&s] { s.reader_loop(); });
  s.acknowledge(-1);
  check_openni(set, "VideoStream::setVideoMode(" + mode.text() + ")", s.info.uri);
  check_openni(started, "VideoStream::start", s.info.uri);
}

std::shared_ptr<const DepthImage> Sensor::depth_image(SensorFrame& frame) const {
  auto image = std::make_shared<DepthImage>();
  image->width = frame.width;
  image->height = frame.height;
  image->mm = std::move(frame.depth);
  float hfov = 0.0f, vfov = 0.0f;
  {
    std::lock_guard lock(impl_->mutex);
    hfov = impl_->depth_hfov;
    vfov = impl_->depth_vfov;
  }
  // A field of view outside (0, pi) is no pinhole camera: left unsaid.
  auto focal = [](int pixels, float fov) {
    return fov > 0.0f && fov < 3.1f ? pixels / 2.0 / std::tan(fov / 2.0) : 0.0;
  };
  image->fx = focal(frame.width, hfov);
  image->fy = focal(frame.height, vfov);
  return image;
}

std::optional<SensorFrame> Sensor::read(std::chrono::milliseconds timeout) {
  Impl& s = *impl_;
  std::unique_lock lock(s.mutex);
  s.guard("Sensor::read", {SensorState::Streaming, SensorState::Failed});
  s.arrived.wait_for(lock, timeout,
                     [&] { return !s.queue.empty() || s.state != SensorState::Streaming; });
  if (s.queue.empty()) {
    if (s.state == SensorState::Failed) throw SensorError("Sensor::read", s.info.uri, s.failure);
    return std::nullopt;
  }
  SensorFrame frame = std::move(s.queue.front());
  s.queue.pop_front();
  lock.unlock();
  s.room.notify_all();
  if (s.request.auto_acknowledge && frame.kind == StreamKind::Depth) s.acknowledge(frame.index);
  return frame;
}

void Sensor::set_frame_callback(std::function<void(const SensorFrame&)> callback) {
  std::lock_guard lock(impl_->mutex);
  impl_->guard("Sensor::set_frame_callback", {SensorState::Closed, SensorState::Open});
  impl_->on_frame = std::move(callback);
}

void Sensor::set_failure_callback(std::function<void(const std::string&)> callback) {
  std::lock_guard lock(impl_->mutex);
  impl_->on_failure = std::move(callback);
}

void Sensor::acknowledge(const SensorFrame& frame) {
  if (frame.kind == StreamKind::Depth) impl_->acknowledge(frame.index);
}

SensorCounters Sensor::counters() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->counters;
}

bool Sensor::at_end() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->playback && impl_->playback_total >= 0 &&
         impl_->depth_delivered >= impl_->playback_total && impl_->queue.empty();
}

std::optional<sim::VirtualBodies> Sensor::virtual_bodies(const SensorFrame& frame) const {
  Impl& s = *impl_;
  if (!s.is_virtual || s.playback || frame.kind != StreamKind::Depth) return std::nullopt;
  sim::VirtualBodiesWire wire;
  std::memset(&wire, 0, sizeof wire);
  wire.frame_index = frame.index;
  check_openni(s.device.invoke(sim::kVirtualCommandBodiesForFrame, &wire, sizeof wire),
               "Device::invoke(bodies of frame " + std::to_string(frame.index) + ")", s.info.uri);
  try {
    return sim::from_wire(wire);
  } catch (const std::exception& e) {
    throw SensorError("Sensor::virtual_bodies", s.info.uri, e.what());
  }
}

std::string Sensor::virtual_scenario() const {
  Impl& s = *impl_;
  if (!s.is_virtual || s.playback) return "";
  char text[1024] = {0};
  int size = sizeof text;
  check_openni(s.device.getProperty(sim::kVirtualPropertyScenario, text, &size),
               "Device::getProperty(scenario)", s.info.uri);
  return text;
}

void Sensor::virtual_perform(const std::string& cell_query) {
  Impl& s = *impl_;
  {
    std::lock_guard lock(s.mutex);
    s.guard("Sensor::virtual_perform", {SensorState::Open, SensorState::Streaming});
  }
  if (!s.is_virtual || s.playback)
    throw SensorError("Sensor::virtual_perform", s.info.uri, "not a virtual Kinect");
  check_openni(s.device.setProperty(sim::kVirtualPropertyPerform, cell_query.c_str(),
                                    static_cast<int>(cell_query.size() + 1)),
               "Device::setProperty(perform " + cell_query + ")", s.info.uri);
}

void Sensor::start_recording(const std::string& path) {
  Impl& s = *impl_;
  std::lock_guard lock(s.mutex);
  s.guard("Sensor::start_recording", {SensorState::Open, SensorState::Streaming});
  if (s.recorder) throw SensorError("Sensor::start_recording", s.info.uri, "already recording");
  // OpenNI2 crashes when its recorder cannot open the file (it tears down a thread it never
  // started), so the path is tried here first.
  {
    std::FILE* probe = std::fopen(path.c_str(), "wb");
    if (probe == nullptr)
      throw SensorError("Recorder::create(" + path + ")", s.info.uri,
                        std::string("cannot write the file: ") + std::strerror(errno));
    std::fclose(probe);
  }
  auto recorder = std::make_unique<openni::Recorder>();
  check_openni(recorder->create(path.c_str()), "Recorder::create(" + path + ")", s.info.uri);
  check_openni(recorder->attach(s.depth, false), "Recorder::attach(depth)", s.info.uri);
  if (s.color_started)
    check_openni(recorder->attach(s.color, false), "Recorder::attach(color)", s.info.uri);
  check_openni(recorder->start(), "Recorder::start(" + path + ")", s.info.uri);
  // The recorder's own thread writes the stream headers and only then accepts frames; frames
  // raised before that are dropped silently (a lost first frame, about one recording in
  // fifteen under load). Its "data begin" record for every attached stream is the sign that it
  // has started, so that is what is waited for, with a deadline for a machine under heavy load.
  const int attached = s.color_started ? 2 : 1;
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (true) {
    OniFileRecords records;
    try {
      records = read_oni_records(path);
    } catch (const std::exception& e) {
      recorder->destroy();
      throw SensorError("Recorder::start(" + path + ")", s.info.uri, e.what());
    }
    if (records.streams_begun >= attached) break;
    if (Clock::now() >= until) {
      recorder->destroy();
      throw SensorError("Recorder::start(" + path + ")", s.info.uri,
                        "the recorder did not start its streams within 10 s (" +
                            std::to_string(records.streams_begun) + " of " +
                            std::to_string(attached) + " begun)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // The recorder marks itself started right after writing those records, still holding its
  // stream lock; a moment's grace covers those few instructions.
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  s.recorder = std::move(recorder);
  s.recording_path = path;
}

void Sensor::stop_recording() {
  Impl& s = *impl_;
  std::lock_guard lock(s.mutex);
  if (!s.recorder) throw SensorError("Sensor::stop_recording", s.info.uri, "not recording");
  s.end_recording();
}

bool Sensor::recording() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->recorder != nullptr;
}

int Sensor::playback_frame_count(StreamKind kind) const {
  Impl& s = *impl_;
  std::lock_guard lock(s.mutex);
  if (!s.playback) throw SensorError("Sensor::playback_frame_count", s.info.uri, "not a file");
  openni::VideoStream& stream = kind == StreamKind::Depth ? s.depth : s.color;
  if (!stream.isValid()) return 0;
  return s.device.getPlaybackControl()->getNumberOfFrames(stream);
}

void Sensor::set_playback_speed(double speed) {
  Impl& s = *impl_;
  std::lock_guard lock(s.mutex);
  s.guard("Sensor::set_playback_speed", {SensorState::Open, SensorState::Streaming});
  if (!s.playback) throw SensorError("Sensor::set_playback_speed", s.info.uri, "not a file");
  if (speed < 0) throw SensorError("Sensor::set_playback_speed", s.info.uri, "speed must be >= 0");
  // OpenNI's "manual" speed (-1) produces a frame each time one is waited for: nothing skipped.
  const float openni_speed = speed == 0 ? -1.0f : static_cast<float>(speed);
  check_openni(s.device.getPlaybackControl()->setSpeed(openni_speed), "PlaybackControl::setSpeed",
               s.info.uri);
}

}  // namespace pairlab::capture
