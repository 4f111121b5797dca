// Raw streams recorded to .oni beside a study and played back through the same Sensor.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "capture/oni_file_records.h"
#include "driver_support.h"

namespace pairlab::capture {
namespace {

using testing::next_depth;
using testing::play_all;
using testing::record;
using testing::virtual_uri;

std::filesystem::path temp_file(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "pairlab-sensor-oni-test";
  std::filesystem::create_directories(dir);
  auto path = dir / (name + "-" + std::to_string(::getpid()) + ".oni");
  std::filesystem::remove(path);
  return path;
}

TEST(SensorOni, PlaybackHasTheRecordedFrameCountAndIdenticalDepth) {
  const auto path = temp_file("round-trip");
  const auto recorded = record(virtual_uri("oni", "speed=0&seed=2"), path, 24);
  ASSERT_TRUE(std::filesystem::exists(path));

  Sensor player;
  player.open(path.string());
  EXPECT_TRUE(player.is_playback());
  EXPECT_FALSE(player.is_virtual());
  EXPECT_EQ(player.playback_frame_count(), 24);
  player.set_playback_speed(0);
  player.start();
  const auto played = play_all(player);
  EXPECT_TRUE(player.at_end());
  ASSERT_EQ(played.size(), recorded.size());
  for (std::size_t i = 0; i < played.size(); ++i) {
    EXPECT_EQ(played[i].width, 512);
    EXPECT_EQ(played[i].height, 424);
    EXPECT_TRUE(played[i].depth == recorded[i].depth) << "frame " << i << " differs";
    // The recorder keeps the device clock's steps, counted from the first frame.
    EXPECT_EQ(played[i].device_time_us - played[0].device_time_us,
              recorded[i].device_time_us - recorded[0].device_time_us);
  }
  EXPECT_EQ(player.counters().dropped, 0);
  EXPECT_FALSE(player.virtual_bodies(played[0]).has_value());
}

// A recording is read at the pace of whoever reads it: a retrack whose tracker was slow on its
// first frames lost the frames that overflowed the queue, and with them the retrack of every
// take longer than about 2 s. Here the queue holds 2 frames and the reader waits before it
// reads at all.
TEST(SensorOni, ASlowReaderOfARecordingGetsEveryFrame) {
  const auto path = temp_file("slow-reader");
  const auto recorded = record(virtual_uri("oni-slow", "speed=0&depth=off"), path, 16);
  Sensor player;
  player.open(path.string());
  player.set_playback_speed(0);
  StreamRequest request;
  request.queue_capacity = 2;
  player.start(request);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a tracker loading its model
  const auto played = play_all(player);
  ASSERT_EQ(played.size(), recorded.size());
  for (std::size_t i = 0; i < played.size(); ++i)
    EXPECT_EQ(played[i].device_time_us - played[0].device_time_us,
              recorded[i].device_time_us - recorded[0].device_time_us)
        << "frame " << i;
  EXPECT_EQ(player.counters().queue_overflows, 0);
}

TEST(SensorOni, RecordsThe640x480ModeToo) {
  const auto path = temp_file("vga");
  const StreamMode vga{640, 480, 30, 100};  // openni::PIXEL_FORMAT_DEPTH_1_MM
  const auto recorded = record(virtual_uri("oni-vga", "speed=0"), path, 5, vga);
  Sensor player;
  player.open(path.string());
  EXPECT_EQ(player.mode(StreamKind::Depth).width, 640);
  player.set_playback_speed(0);
  player.start();
  const auto played = play_all(player);
  ASSERT_EQ(played.size(), 5u);
  for (std::size_t i = 0; i < played.size(); ++i)
    EXPECT_TRUE(played[i].depth == recorded[i].depth) << "frame " << i << " differs";
}

// The recorder starts on its own thread; before the Sensor waited for it, the first frame of
// about one recording in fifteen was missing from the file.
TEST(SensorOni, EveryRecordingKeepsItsFirstFrame) {
  for (int run = 0; run < 12; ++run) {
    const auto path = temp_file("first-frame-" + std::to_string(run));
    const auto recorded =
        record(virtual_uri("oni-first-" + std::to_string(run), "speed=0&depth=off"), path, 3);
    const OniFileRecords records = read_oni_records(path.string());
    EXPECT_TRUE(records.complete) << path;
    EXPECT_EQ(records.streams_added, 1) << path;
    EXPECT_EQ(records.frames, 3) << "run " << run << ": " << path;
    // Played back once, not twelve times: Debian's OniFile driver crashes now and then (about
    // one open-and-close in 400, in its own player thread) when a file device is closed right
    // after it was opened; the records above already show every file whole.
    if (run == 11) {
      Sensor player;
      player.open(path.string());
      EXPECT_EQ(player.playback_frame_count(), 3) << "run " << run;
    }
  }
}

TEST(SensorOni, TheModeCannotChangeWhileRecording) {
  const auto path = temp_file("mode-change");
  Sensor sensor;
  sensor.open(virtual_uri("oni-mode-change", "speed=0"));
  sensor.start_recording(path.string());
  EXPECT_THROW(sensor.set_mode(StreamKind::Depth, sensor.modes(StreamKind::Depth)[1]), SensorError);
  StreamRequest request;
  request.depth_mode = sensor.modes(StreamKind::Depth)[1];
  EXPECT_THROW(sensor.start(request), SensorError);
  EXPECT_EQ(sensor.state(), SensorState::Open);
}

TEST(SensorOni, OpeningAMissingFileNamesIt) {
  Sensor sensor;
  try {
    sensor.open("/nonexistent/take-17.oni");
    FAIL() << "opened a file that does not exist";
  } catch (const SensorError& e) {
    EXPECT_EQ(e.call(), "Device::open");
    EXPECT_EQ(e.device(), "/nonexistent/take-17.oni");
  }
  EXPECT_EQ(sensor.state(), SensorState::Closed);
}

TEST(SensorOni, RecordingToAnUnwritablePathFailsAndLeavesTheSensorOpen) {
  Sensor sensor;
  sensor.open(virtual_uri("oni-bad-path", "speed=0"));
  try {
    sensor.start_recording("/nonexistent/dir/take.oni");
    FAIL() << "recording started into a folder that does not exist";
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/take.oni"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(sensor.recording());
  EXPECT_EQ(sensor.state(), SensorState::Open);
}

}  // namespace
}  // namespace pairlab::capture
