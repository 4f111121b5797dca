// Faults the virtual Kinect injects, seen the way a recording session sees a real Kinect fail.
#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "driver_support.h"

namespace pairlab::capture {
namespace {

using testing::next_depth;
using testing::virtual_uri;

TEST(VirtualKinectFaults, DisconnectFailsTheSensorWithAReasonAndReopenWorksOnceItReturns) {
  const std::string uri = virtual_uri("unplug", "speed=0&disconnect_after=5&return_after_ms=150");
  Sensor sensor;
  std::mutex mutex;
  std::string reported;
  sensor.set_failure_callback([&](const std::string& reason) {
    std::lock_guard lock(mutex);
    reported = reason;
  });
  sensor.open(uri);
  sensor.start();
  int frames = 0;
  try {
    for (int i = 0; i < 20; ++i) {
      if (sensor.read(std::chrono::milliseconds(500))) ++frames;
    }
    FAIL() << "the sensor kept streaming after the device disconnected";
  } catch (const SensorError& e) {
    EXPECT_EQ(e.call(), "Sensor::read");
    EXPECT_NE(std::string(e.what()).find("device disconnected"), std::string::npos) << e.what();
  }
  EXPECT_EQ(frames, 5);
  EXPECT_EQ(sensor.state(), SensorState::Failed);
  EXPECT_NE(sensor.failure().find("device disconnected: " + uri), std::string::npos)
      << sensor.failure();
  // The callback runs on the thread that noticed, possibly just after read() threw.
  for (int i = 0; i < 100; ++i) {
    {
      std::lock_guard lock(mutex);
      if (!reported.empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  {
    std::lock_guard lock(mutex);
    EXPECT_EQ(reported, sensor.failure());
  }
  EXPECT_THROW(sensor.set_mode(StreamKind::Depth, sensor.modes(StreamKind::Depth)[1]), SensorError);

  sensor.close();
  EXPECT_EQ(sensor.state(), SensorState::Closed);
  ASSERT_TRUE(Sensor::wait_for_device(uri, std::chrono::seconds(3)))
      << "the device never came back";
  sensor.open(uri);
  sensor.start();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(next_depth(sensor).index, i);
  EXPECT_EQ(sensor.state(), SensorState::Streaming);
}

TEST(VirtualKinectFaults, OpeningWhileTheDeviceIsAwayFailsNamingTheDevice) {
  const std::string uri = virtual_uri("away", "speed=0&disconnect_after=2&return_after_ms=2000");
  Sensor sensor;
  sensor.open(uri);
  sensor.start();
  while (sensor.state() == SensorState::Streaming) {
    try {
      sensor.read(std::chrono::milliseconds(200));
    } catch (const SensorError&) {
    }
  }
  sensor.close();
  Sensor again;
  try {
    again.open(uri);
    FAIL() << "opened a device that is unplugged";
  } catch (const SensorError& e) {
    EXPECT_EQ(e.call(), "Device::open");
    EXPECT_EQ(e.device(), uri);
  }
  EXPECT_EQ(again.state(), SensorState::Closed);
}

TEST(VirtualKinectFaults, DroppedFramesAreMissingAndCounted) {
  Sensor sensor;
  sensor.open(virtual_uri("drops", "speed=0&drop_frames=3,4,7"));
  sensor.start();
  std::vector<int> indices;
  while (indices.empty() || indices.back() < 10) indices.push_back(next_depth(sensor).index);
  EXPECT_EQ(indices, (std::vector<int>{0, 1, 2, 5, 6, 8, 9, 10}));
  EXPECT_EQ(sensor.counters().dropped, 3);
  EXPECT_EQ(sensor.counters().timestamp_jumps, 0);
}

TEST(VirtualKinectFaults, RandomDropsFollowTheSeed) {
  auto run = [](unsigned seed) {
    Sensor sensor;
    sensor.open(virtual_uri("random-drops-" + std::to_string(seed),
                            "speed=0&drop_p=0.3&seed=" + std::to_string(seed)));
    sensor.start();
    std::vector<int> indices;
    while (indices.empty() || indices.back() < 40) indices.push_back(next_depth(sensor).index);
    const long long dropped = sensor.counters().dropped;
    // Frames lost before the first one that arrives cannot be told from a late start.
    EXPECT_EQ(dropped,
              indices.back() + 1 - indices.front() - static_cast<long long>(indices.size()));
    return std::make_pair(indices, dropped);
  };
  const auto first = run(5);
  const auto second = run(5);
  EXPECT_EQ(first.first, second.first);
  EXPECT_GT(first.second, 3);
}

TEST(VirtualKinectFaults, TimestampJumpIsVisibleInTheDeviceClock) {
  Sensor sensor;
  sensor.open(virtual_uri("jump", "speed=0&jump_at=5&jump_us=750000"));
  sensor.start();
  std::vector<SensorFrame> frames;
  for (int i = 0; i < 8; ++i) frames.push_back(next_depth(sensor));
  EXPECT_EQ(frames[4].device_time_us, 4u * 33369u);
  EXPECT_EQ(frames[5].device_time_us, 5u * 33369u + 750000u);
  EXPECT_EQ(frames[7].device_time_us - frames[6].device_time_us, 33369u);
  EXPECT_EQ(sensor.counters().timestamp_jumps, 1);
  EXPECT_EQ(sensor.counters().dropped, 0);
}

TEST(VirtualKinectFaults, AThirdPersonWalksInAndOut) {
  Sensor sensor;
  sensor.open(virtual_uri("intruder", "speed=0&intruder_at=3&intruder_frames=4"));
  sensor.start();
  std::vector<std::size_t> counts;
  for (int i = 0; i < 9; ++i)
    counts.push_back(sensor.virtual_bodies(next_depth(sensor))->bodies.size());
  EXPECT_EQ(counts, (std::vector<std::size_t>{2, 2, 2, 3, 3, 3, 3, 2, 2}));
}

TEST(VirtualKinectFaults, TheIntruderIsRenderedInTheDepthImage) {
  Sensor with;
  with.open(virtual_uri("intruder-depth", "speed=0&intruder_at=0"));
  with.start();
  Sensor without;
  without.open(virtual_uri("no-intruder-depth", "speed=0"));
  without.start();
  const SensorFrame a = next_depth(with);
  const SensorFrame b = next_depth(without);
  const auto bodies = with.virtual_bodies(a);
  ASSERT_EQ(bodies->bodies.size(), 3u);
  EXPECT_EQ(bodies->bodies[2].role, sim::VirtualRole::Intruder);
  EXPECT_NE(a.depth, b.depth);
}

}  // namespace
}  // namespace pairlab::capture
