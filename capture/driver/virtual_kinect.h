// The virtual Kinect v2 as an OpenNI2 driver: one driver object per process (created by the
// OpenNI2 runtime), devices opened by URI, one depth stream per device whose frames come from a
// generator thread rendering the Scene. Everything here runs inside the OpenNI2 runtime.
#pragma once

#define XN_NEW(type, arg) new type(arg)
#define XN_DELETE(p) delete (p)
#include <Driver/OniDriverAPI.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "capture/driver/scenario.h"
#include "capture/driver/scene.h"
#include "sim/virtual_bodies.h"

namespace pairlab::capture::driver {

class VirtualDevice;

class DepthStream : public oni::driver::StreamBase {
 public:
  explicit DepthStream(VirtualDevice& device);
  ~DepthStream() override;

  OniStatus start() override;
  void stop() override;
  OniStatus setProperty(int id, const void* data, int size) override;
  OniStatus getProperty(int id, void* data, int* size) override;
  OniBool isPropertySupported(int id) override;
  int getRequiredFrameSize() override { return 640 * 480 * 2; }

  OniVideoMode mode() const;
  void deliver(OniFrame* frame) { raiseNewFrame(frame); }
  oni::driver::StreamServices& services() { return getServices(); }

 private:
  VirtualDevice& device_;
  mutable std::mutex mutex_;
  OniVideoMode mode_;
};

class VirtualDriver;

class VirtualDevice : public oni::driver::DeviceBase {
 public:
  VirtualDevice(VirtualDriver& driver, const OniDeviceInfo& info, const Scenario& scenario);
  ~VirtualDevice() override;

  OniStatus getSensorInfoList(OniSensorInfo** sensors, int* count) override;
  oni::driver::StreamBase* createStream(OniSensorType type) override;
  void destroyStream(oni::driver::StreamBase* stream) override;
  OniStatus setProperty(int id, const void* data, int size) override;
  OniStatus getProperty(int id, void* data, int* size) override;
  OniBool isPropertySupported(int id) override;
  OniStatus invoke(int id, void* data, int size) override;
  OniBool isCommandSupported(int id) override;

  const Scenario& scenario() const { return scenario_; }
  // The stream asks the device to run or stop its generator thread.
  void start_generating(DepthStream* stream);
  void stop_generating();

 private:
  void generate();
  bool pace(std::chrono::steady_clock::time_point& next);
  void store_bodies(int sequence, std::uint64_t timestamp_us, const SceneFrame& frame);
  bool should_drop(int sequence);

  VirtualDriver& driver_;
  OniDeviceInfo info_;
  Scenario scenario_;
  OniVideoMode modes_[2];
  OniSensorInfo sensor_;
  DepthStream* stream_ = nullptr;

  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = false;
  bool gone_ = false;  // disconnected: no more frames from this device object
  int sequence_ = 0;   // next frame's sequence number; continues across stop/start
  int last_delivered_ = -1;
  int acknowledged_ = -1;
  bool awaiting_ready_ = false;  // lockstep: the first frame of a run waits for the consumer
  bool consumer_ready_ = false;
  std::mutex scene_mutex_;  // the generator reads the scene while perform() may change it
  std::unique_ptr<Scene> scene_;
  std::mt19937 drop_random_;
  std::vector<sim::VirtualBodiesWire> history_;  // ring of recent frames' ground truth
  int latest_ = -1;
};

class VirtualDriver : public oni::driver::DriverBase {
 public:
  explicit VirtualDriver(OniDriverServices* services);
  ~VirtualDriver() override;

  OniStatus initialize(oni::driver::DeviceConnectedCallback connected,
                       oni::driver::DeviceDisconnectedCallback disconnected,
                       oni::driver::DeviceStateChangedCallback state_changed,
                       void* cookie) override;
  oni::driver::DeviceBase* deviceOpen(const char* uri, const char* mode) override;
  void deviceClose(oni::driver::DeviceBase* device) override;
  OniStatus tryDevice(const char* uri) override;
  void shutdown() override;

  // From a device's generator thread: the disconnect fault fires now, if it still may.
  bool take_disconnect(const std::string& uri, int allowed);
  void disconnect(const OniDeviceInfo& info, int return_after_ms);
  void log_error(const std::string& message);

 private:
  OniDeviceInfo make_info(const std::string& uri) const;

  void bring_back_when_due();

  struct DueReturn {
    OniDeviceInfo info;
    std::chrono::steady_clock::time_point due;
  };
  std::mutex mutex_;
  std::condition_variable wake_;
  bool shutting_down_ = false;
  std::map<std::string, int> disconnects_done_;
  std::vector<DueReturn> due_returns_;  // devices coming back after a disconnect
  // One thread brings every disconnected device back when due. It lives until shutdown():
  // PairLab never shuts the runtime down, and a thread per return, finished but never joined,
  // is a leak (ThreadSanitizer reports it at exit); a thread still waiting is not.
  std::thread returner_;
};

}  // namespace pairlab::capture::driver
