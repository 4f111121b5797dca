// The Kinect v1 through the real libfreenect API: run under Debian's `fakenect` wrapper
// (FAKENECT_PATH = a dump from `pairlab simulate-kinect1`, LD_LIBRARY_PATH = fakenect's
// libfreenect), so PairLab's driver, OpenNI2 and the Sensor see a Kinect v1 replaying the dump.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "capture/depth_stream.h"
#include "capture/pair_assignment.h"
#include "capture/pairlab_tracker.h"
#include "capture/recorder.h"
#include "capture/sensor.h"
#include "dataset/study.h"
#include "sim/kinect_v1.h"
#include "tests/capture/session_fixture.h"
#include "tests/support/temp_folder.h"

namespace pairlab::capture {
namespace {

namespace fs = std::filesystem;

const char* const kUri = "freenect://0";

fs::path dump_dir() {
  const char* path = std::getenv("FAKENECT_PATH");
  return path == nullptr ? fs::path() : fs::path(path);
}

// The millimetres the driver should make of dump frame `n` (the n-th d- line of INDEX.txt).
std::vector<std::uint16_t> dumped_mm(int n) {
  std::ifstream index(dump_dir() / "INDEX.txt");
  int seen = 0;
  for (std::string line; std::getline(index, line);) {
    if (line.empty() || line[0] != 'd' || seen++ != n) continue;
    std::ifstream in(dump_dir() / line, std::ios::binary);
    std::string header;
    std::getline(in, header);
    std::vector<std::uint16_t> raw(640 * 480);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size() * 2));
    for (auto& value : raw) value = sim::kinect_v1_raw_to_mm(value);
    return raw;
  }
  return {};
}

SensorFrame next_depth(Sensor& sensor) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until) {
    auto frame = sensor.read(std::chrono::milliseconds(500));
    if (frame && frame->kind == StreamKind::Depth) return std::move(*frame);
  }
  ADD_FAILURE() << "no depth frame from " << sensor.info().uri << " in 20 s";
  return {};
}

class Kinect1ThroughFakenect : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(dump_dir().empty()) << "run under `fakenect DUMP` (tests/kinect1/CMakeLists.txt)";
    ASSERT_TRUE(fs::exists(dump_dir() / "INDEX.txt")) << dump_dir();
  }
};

TEST_F(Kinect1ThroughFakenect, OpenNI2ListsTheKinectV1WithItsDepthMode) {
  const auto devices = Sensor::devices(true);
  const DeviceInfo* v1 = nullptr;
  for (const auto& d : devices)
    if (d.uri == kUri) v1 = &d;
  ASSERT_NE(v1, nullptr) << "freenect://0 not among " << devices.size() << " devices";
  EXPECT_EQ(v1->usb_vendor_id, 0x045e);
  EXPECT_EQ(v1->usb_product_id, 0x02ae);
  EXPECT_FALSE(v1->is_virtual());
  ASSERT_EQ(v1->depth_modes.size(), 1u) << v1->modes_error;
  EXPECT_EQ(v1->depth_modes[0].text(), "640x480@30 depth-1mm");
}

TEST_F(Kinect1ThroughFakenect, DepthArrivesInMillimetresOnTheCamerasClock) {
  Sensor sensor;
  sensor.open(kUri);
  sensor.start();
  std::vector<SensorFrame> frames;
  for (int i = 0; i < 6; ++i) frames.push_back(next_depth(sensor));
  sensor.close();
  ASSERT_EQ(frames.size(), 6u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SensorFrame& f = frames[i];
    ASSERT_EQ(f.width, 640);
    ASSERT_EQ(f.height, 480);
    // fakenect replays one dump per process, so where this test starts depends on the tests
    // before it; the frame's own stamp says which dumped frame it is.
    const auto n = static_cast<std::uint64_t>(f.index);
    EXPECT_EQ(f.device_time_us, n * 2'000'000u / 60u) << "the 60 MHz stamp in microseconds";
    if (i > 0) {
      EXPECT_EQ(f.index, frames[i - 1].index + 1) << "no frame lost or repeated";
    }
    EXPECT_EQ(f.depth, dumped_mm(f.index)) << "frame " << f.index << " is not the dump's";
  }
}

TEST_F(Kinect1ThroughFakenect, AnOniRecordedFromItPlaysBackTheSameDepth) {
  const test_support::TempFolder folder("kinect1-oni");
  const fs::path oni = folder.path() / "v1.oni";
  std::vector<SensorFrame> live;
  {
    Sensor sensor;
    sensor.open(kUri);
    sensor.start_recording(oni.string());
    sensor.start();
    for (int i = 0; i < 5; ++i) live.push_back(next_depth(sensor));
    sensor.stop_recording();
    sensor.close();
  }
  Sensor player;
  player.open(oni.string());
  EXPECT_TRUE(player.is_playback());
  EXPECT_GE(player.playback_frame_count(), 5);
  player.set_playback_speed(0);
  player.start();
  const SensorFrame played = next_depth(player);
  player.close();
  ASSERT_FALSE(live.empty());
  EXPECT_EQ(played.width, 640);
  // The player numbers frames its own way; the first played is the first recorded.
  EXPECT_EQ(played.depth, live.front().depth);
  EXPECT_EQ(played.depth, dumped_mm(live.front().index)) << "dump frame " << live.front().index;
}

TEST_F(Kinect1ThroughFakenect, ATakeRecordedThroughItHasItsDepthAndPairLabTrackedBodies) {
  testing::StudyFixture fx;
  const fs::path oni = fx.dir / "take.oni";
  // Recorded from the stream's first frame, as `pairlab record --tracker pairlab` keeps it.
  auto depth = std::make_unique<DepthStream>(kUri, oni);
  Sensor& sensor = depth->sensor();
  auto tracker = open_pairlab_tracker(std::move(depth), default_tracker_file());
  EXPECT_NE(tracker->description().find("freenect://0"), std::string::npos)
      << tracker->description();

  Take take = fx.take("v1");
  take.source = TakeSource::Live;
  take.source_detail = tracker->description();
  Id take_id = 0;
  int frames = 0, with_two = 0;
  {
    Recorder recorder(fx.path, take);
    take_id = recorder.take_id();
    PairAssigner assigner(tracker->layout());
    while (frames < 30) {
      std::optional<BodyFrame> frame = tracker->next_frame(std::chrono::seconds(5));
      ASSERT_TRUE(frame.has_value()) << "no frame from " << tracker->description();
      ASSERT_TRUE(frame->depth) << "the tracker passes the depth on";
      EXPECT_EQ(frame->depth->width, 640);
      // The driver's field of view is the v1's 580 px focal length, not a Kinect v2's scaled.
      EXPECT_NEAR(frame->depth->fx, 580.0, 1.0);
      EXPECT_NEAR(frame->depth->fy, 580.0, 1.0);
      if (frame->bodies.size() == 2) ++with_two;
      for (const TrackedBody& body : frame->bodies) EXPECT_EQ(body.pose.joint_count(), 25);
      recorder.push(assigner.assign(*frame).frame);
      ++frames;
    }
    sensor.stop_recording();
    EXPECT_EQ(recorder.finish(), TakeStatus::Complete);
  }
  EXPECT_GE(with_two, 27) << "two people in view in every frame of the dump";

  Study study = Study::open(fx.path);
  const auto recorded = study.frames(take_id);
  ASSERT_EQ(recorded.size(), 30u);
  int both_present = 0;
  for (const Frame& f : recorded)
    if (!f.a.absent() && !f.b.absent()) ++both_present;
  EXPECT_GE(both_present, 27) << "A and B tracked in the stored take";

  Sensor player;
  player.open(oni.string());
  EXPECT_GE(player.playback_frame_count(), 30) << "the take's depth is in its .oni";
  player.close();
}

}  // namespace
}  // namespace pairlab::capture
