// Finishing a recording OpenNI2 never closed (capture/oni_finish.h). The file a kill leaves is
// made here from a real recording the way the kill leaves it (measured on recordings killed
// with SIGKILL, SessionDepth.KilledMidTake...): the records up to the last one written, the
// stream record still as the recorder began it (frame count and last time stamp at their
// maximum, no seek table), no closing records, and the kill's cut record at the end.
#include "capture/oni_finish.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "capture/oni_file_records.h"
#include "dataset/errors.h"
#include "driver_support.h"
#include "tests/support/temp_folder.h"

namespace pairlab::capture {
namespace {

using test_support::bytes_of;
using testing::play_all;
using testing::record;
using testing::virtual_uri;

class OniFinish : public ::testing::Test {
 protected:
  test_support::TempFolder folder_{"oni-finish"};
  const std::filesystem::path& dir_ = folder_.path();
};

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// The recording as a kill after its first `frames` frames, and `cut` bytes into the next
// record, leaves it.
std::string as_killed(const std::filesystem::path& closed, int frames, std::size_t cut) {
  const std::string bytes = bytes_of(closed);
  std::size_t end = 0;
  std::size_t next = 0;
  int seen = 0;
  std::string out;
  for (const oni::Record& r : oni::complete_records(closed.string())) {
    if (r.type == oni::kNewData && seen++ == frames) {
      next = r.at;
      break;
    }
    if (r.type == oni::kNodeRemoved) {  // killed after its last frame: nothing cut
      next = r.at;
      break;
    }
    end = r.at + r.size;
  }
  EXPECT_GT(next, 0u) << "the recording has no frame " << frames + 1;
  out = bytes.substr(0, end) + bytes.substr(next, cut);
  for (const oni::Record& r : oni::complete_records(closed.string())) {
    if (r.type != oni::kNodeAdded) continue;
    std::uint32_t name_size;
    std::memcpy(&name_size, out.data() + r.at + oni::kRecordHeader, 4);
    const std::size_t fields = r.at + oni::kRecordHeader + 4 + name_size;
    const std::uint32_t unknown_frames = 0xFFFFFFFFu;
    const std::uint64_t unknown_time = ~std::uint64_t{0};
    const std::uint64_t no_table = 0;
    std::memcpy(out.data() + fields + 8, &unknown_frames, 4);
    std::memcpy(out.data() + fields + 20, &unknown_time, 8);
    std::memcpy(out.data() + fields + 28, &no_table, 8);
  }
  return out;
}

TEST_F(OniFinish, AKilledRecordingPlaysEveryFrameItHeldWithItsDepthAndTimes) {
  const auto file = dir_ / "take.oni";
  const auto closed = dir_ / "closed.oni";
  const auto recorded = record(virtual_uri("oni-finish", "speed=0&seed=3"), closed, 12);
  write_bytes(file, as_killed(closed, 9, 5000));
  ASSERT_FALSE(read_oni_records(file.string()).complete);

  const auto finished = finish_unclosed_recording(file);
  ASSERT_TRUE(finished.has_value());
  EXPECT_EQ(finished->frames, 9);
  EXPECT_EQ(finished->cut_bytes, 5000u);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "take.oni.finishing"));
  const OniFileRecords records = read_oni_records(file.string());
  EXPECT_TRUE(records.complete);
  EXPECT_EQ(records.frames, 9);

  Sensor player;
  player.open(file.string());
  EXPECT_EQ(player.playback_frame_count(), 9);
  player.set_playback_speed(0);
  player.start();
  const auto played = play_all(player);
  ASSERT_EQ(played.size(), 9u);
  for (std::size_t i = 0; i < played.size(); ++i) {
    EXPECT_TRUE(played[i].depth == recorded[i].depth) << "frame " << i << " differs";
    EXPECT_EQ(played[i].device_time_us - played[0].device_time_us,
              recorded[i].device_time_us - recorded[0].device_time_us);
  }
  // Finished once is finished: asked again, the file is left as it is.
  const std::string now = bytes_of(file);
  EXPECT_FALSE(finish_unclosed_recording(file).has_value());
  EXPECT_EQ(bytes_of(file), now);
}

TEST_F(OniFinish, AClosedRecordingIsLeftAsItIs) {
  const auto file = dir_ / "take.oni";
  record(virtual_uri("oni-finish-closed", "speed=0&depth=off"), file, 3);
  const std::string before = bytes_of(file);
  EXPECT_FALSE(finish_unclosed_recording(file).has_value());
  EXPECT_EQ(bytes_of(file), before);
}

// Killed before its first frame was whole: nothing to play, and nothing changes.
TEST_F(OniFinish, ARecordingWithoutACompleteFrameIsRefusedByNameAndLeftAsItIs) {
  const auto file = dir_ / "take.oni";
  const auto closed = dir_ / "closed.oni";
  record(virtual_uri("oni-finish-empty", "speed=0&depth=off"), closed, 2);
  write_bytes(file, as_killed(closed, 0, 300));
  const std::string before = bytes_of(file);
  try {
    finish_unclosed_recording(file);
    ADD_FAILURE() << "a recording without a frame was finished";
  } catch (const RefusedInput& e) {
    EXPECT_EQ(std::string(e.what()), file.string() +
                                         ": the recording was never closed and holds no complete "
                                         "frame; there is nothing to play");
  }
  EXPECT_EQ(bytes_of(file), before);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "take.oni.finishing"));
}

// A finish killed before its rename leaves its half-written file beside the recording, which
// it never touched: the next finish starts again from the recording.
TEST_F(OniFinish, WhatAFinishKilledHalfWayLeftIsWrittenAgainFromTheRecording) {
  const auto file = dir_ / "take.oni";
  const auto closed = dir_ / "closed.oni";
  record(virtual_uri("oni-finish-again", "speed=0&depth=off"), closed, 4);
  write_bytes(file, as_killed(closed, 4, 0));
  write_bytes(dir_ / "take.oni.finishing", bytes_of(file).substr(0, 700));
  const auto finished = finish_unclosed_recording(file);
  ASSERT_TRUE(finished.has_value());
  EXPECT_EQ(finished->frames, 4);
  EXPECT_EQ(finished->cut_bytes, 0u);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "take.oni.finishing"));
  Sensor player;
  player.open(file.string());
  EXPECT_EQ(player.playback_frame_count(), 4);
}

// Two studio windows (or a window and `pairlab retrack`) retracking one killed take at once
// finish its depth at once: one finishes it, the others find it finished, none fails, and the
// file plays every frame it held. Round after round, as the moments they meet vary.
TEST_F(OniFinish, FinishesOfOneFileAtOnceFinishItOnceAndItPlaysEveryFrame) {
  const auto file = dir_ / "take.oni";
  const auto closed = dir_ / "closed.oni";
  record(virtual_uri("oni-finish-together", "speed=0&seed=7"), closed, 12);
  const std::string killed = as_killed(closed, 9, 700);
  constexpr int kFinishers = 4;
  for (int round = 0; round < 8; ++round) {
    write_bytes(file, killed);
    std::vector<std::optional<FinishedRecording>> finished(kFinishers);
    std::vector<std::string> failures(kFinishers);
    std::vector<std::thread> finishers;
    for (int i = 0; i < kFinishers; ++i) {
      finishers.emplace_back([&, i] {
        try {
          finished[i] = finish_unclosed_recording(file);
        } catch (const std::exception& e) {
          failures[i] = e.what();
        }
      });
    }
    for (std::thread& t : finishers) t.join();
    int finishes = 0;
    for (int i = 0; i < kFinishers; ++i) {
      EXPECT_EQ(failures[i], "") << "round " << round;
      if (finished[i]) {
        ++finishes;
        EXPECT_EQ(finished[i]->frames, 9);
      }
    }
    EXPECT_EQ(finishes, 1) << "round " << round;
    const OniFileRecords records = read_oni_records(file.string());
    ASSERT_TRUE(records.complete) << "round " << round;
    ASSERT_EQ(records.frames, 9) << "round " << round;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "take.oni.finishing"));
  }
  Sensor player;
  player.open(file.string());
  EXPECT_EQ(player.playback_frame_count(), 9);
  player.set_playback_speed(0);
  player.start();
  EXPECT_EQ(play_all(player).size(), 9u);
}

}  // namespace
}  // namespace pairlab::capture
