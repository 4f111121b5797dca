// The virtual Kinect as the real OpenNI2 runtime sees it: found without any environment set,
// presenting itself like libfreenect2's Kinect v2.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "capture/device_list.h"
#include "capture/openni_threads.h"
#include "capture/sensor.h"
#include "capture/session_capture.h"
#include "capture/virtual_tracker.h"

namespace pairlab::capture {
namespace {

TEST(VirtualKinect, AppearsInTheDeviceListAsAKinectV2) {
  const auto devices = Sensor::devices(true);
  auto it = std::find_if(devices.begin(), devices.end(),
                         [](const DeviceInfo& d) { return d.is_virtual(); });
  ASSERT_NE(it, devices.end()) << "the OpenNI2 runtime did not load the virtual Kinect driver";
  EXPECT_EQ(it->uri, "pairlab-virtual://kinect/0");
  EXPECT_EQ(it->vendor, "Microsoft");
  EXPECT_EQ(it->name, "Kinect");
  EXPECT_EQ(it->usb_vendor_id, 0x045e);
  EXPECT_EQ(it->usb_product_id, 0x02d8);
  ASSERT_EQ(it->depth_modes.size(), 2u);
  EXPECT_EQ(it->depth_modes[0].text(), "512x424@30 depth-1mm");
  EXPECT_EQ(it->depth_modes[1].text(), "640x480@30 depth-1mm");
  EXPECT_TRUE(it->color_modes.empty());
}

// The studio lists devices (opening each one for its modes) while a session may be opening or
// streaming from the very device listed; the session's stream must not notice.
TEST(VirtualKinect, ListingDevicesDoesNotDisturbAStreamFromTheListedDevice) {
  std::atomic<bool> stop{false};
  std::atomic<int> listed{0};
  auto lister = OpenniThreads::run([&] {
    while (!stop) {
      const DeviceListing listing = list_devices(false);
      listed += static_cast<int>(std::count_if(listing.devices.begin(), listing.devices.end(),
                                               [](const DeviceInfo& d) { return d.is_virtual(); }));
    }
  });
  for (int session = 0; session < 4; ++session) {
    std::mutex mutex;
    std::string lost;
    LiveCaptureOptions options;
    options.on_device_lost = [&](const std::string& why) {
      std::lock_guard lock(mutex);
      lost += why + "\n";
    };
    LiveCapture live([] { return std::make_unique<VirtualTracker>("pairlab-virtual://kinect/0"); },
                     options);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (live.snapshot().frames < 15 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const LiveSnapshot after = live.snapshot();
    EXPECT_GE(after.frames, 15) << after.error;
    std::lock_guard lock(mutex);
    EXPECT_EQ(after.disconnects, 0) << lost;
    EXPECT_TRUE(after.sensor_open) << after.error;
  }
  stop = true;
  lister->wait();
  EXPECT_GT(listed.load(), 4);
}

TEST(VirtualKinect, RejectsAnUnknownScenarioKeyNamingIt) {
  Sensor sensor;
  try {
    sensor.open("pairlab-virtual://kinect/0?seed=3&sped=2");
    FAIL() << "opened a device with a misspelt scenario key";
  } catch (const SensorError& e) {
    EXPECT_EQ(e.call(), "Device::open");
    EXPECT_NE(std::string(e.what()).find("sped=2: unknown scenario key"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(sensor.state(), SensorState::Closed);
}

TEST(VirtualKinect, RejectsAnOutOfRangeValueNamingTheKey) {
  Sensor sensor;
  try {
    sensor.open("pairlab-virtual://kinect/0?drop_p=1.5");
    FAIL() << "accepted a drop probability of 1.5";
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("drop_p=1.5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pairlab::capture
