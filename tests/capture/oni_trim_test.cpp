// A closed recording is the size of its records (capture/oni_trim.h): OpenNI2's close leaves as
// many zero bytes after its end record as come before it, and the Sensor cuts them when it
// closes its recorder; `pairlab retrack` cuts them from a recording closed before that.
#include "capture/oni_trim.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "capture/oni_file_records.h"
#include "capture/retrack.h"
#include "dataset/study.h"
#include "driver_support.h"
#include "session_fixture.h"
#include "tests/support/pairlab_process.h"
#include "tests/support/temp_folder.h"

namespace pairlab::capture {
namespace {

using test_support::bytes_of;
using test_support::PairlabProcess;
using test_support::run_pairlab;
using testing::play_all;
using testing::record;
using testing::StudyFixture;
using testing::virtual_uri;

class OniTrim : public ::testing::Test {
 protected:
  test_support::TempFolder folder_{"oni-trim"};
  const std::filesystem::path& dir_ = folder_.path();
};

// Where the records end: right after the end record of a closed file.
std::size_t records_end(const std::filesystem::path& file) {
  const auto records = oni::complete_records(file.string());
  if (records.empty() || records.back().type != oni::kEnd) return 0;
  return records.back().at + records.back().size;
}

// The file as OpenNI2's close leaves it (XnLib's ftruncate(fd, position + position) before the
// 28-byte end record): twice the size it had before its end record, the rest a hole.
std::size_t pad_as_openni2_closes(const std::filesystem::path& file) {
  const std::size_t end = records_end(file);
  const std::size_t padded = 2 * (end - oni::kRecordHeader);
  std::filesystem::resize_file(file, padded);
  return padded;
}

std::vector<SensorFrame> play(const std::filesystem::path& file) {
  Sensor player;
  player.open(file.string());
  player.set_playback_speed(0);
  player.start();
  return play_all(player);
}

TEST_F(OniTrim, AClosedRecordingIsTheSizeOfItsRecordsAndPlaysEveryFrame) {
  const auto file = dir_ / "take.oni";
  const auto recorded = record(virtual_uri("oni-trim", "speed=0&seed=5"), file, 20);
  const std::size_t end = records_end(file);
  ASSERT_GT(end, 0u) << "the recording was not closed";
  EXPECT_EQ(std::filesystem::file_size(file), end);
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_LE(static_cast<std::size_t>(st.st_blocks) * 512, end + 64 * 1024) << "on disk";

  const auto played = play(file);
  ASSERT_EQ(played.size(), recorded.size());
  for (std::size_t i = 0; i < played.size(); ++i)
    EXPECT_TRUE(played[i].depth == recorded[i].depth) << "frame " << i << " differs";
}

TEST_F(OniTrim, OpenNI2sPaddingIsCutAndTheRecordingStillPlaysEveryFrame) {
  const auto file = dir_ / "take.oni";
  const auto recorded = record(virtual_uri("oni-trim-padded", "speed=0&seed=6"), file, 8);
  const std::string records = bytes_of(file);
  const std::size_t padded = pad_as_openni2_closes(file);
  ASSERT_EQ(play(file).size(), recorded.size()) << "OpenNI2 plays its own padded file";

  EXPECT_EQ(trim_closed_recording(file), padded - records.size());
  EXPECT_EQ(bytes_of(file), records);
  EXPECT_EQ(play(file).size(), recorded.size());
  EXPECT_EQ(trim_closed_recording(file), 0u) << "cut once is cut";

  // Copied to a disk without holes (or by a copy that writes them out), the zeros are real.
  std::ofstream(file, std::ios::binary | std::ios::app)
      << std::string(padded - records.size(), '\0');
  ASSERT_EQ(std::filesystem::file_size(file), padded);
  EXPECT_EQ(trim_closed_recording(file), padded - records.size());
  EXPECT_EQ(bytes_of(file), records);
}

// Only OpenNI2's zeros go: a byte that is not zero after the end record, or a recording that
// was never closed, is left exactly as it is.
TEST_F(OniTrim, ARecordingWithAnythingButZerosAfterItsEndOrNoEndIsLeftAsItIs) {
  const auto file = dir_ / "take.oni";
  record(virtual_uri("oni-trim-other", "speed=0&depth=off"), file, 3);
  const std::size_t padded = pad_as_openni2_closes(file);
  {
    std::fstream out(file, std::ios::binary | std::ios::in | std::ios::out);
    out.seekp(static_cast<std::streamoff>(padded - 1));
    out.put('x');
  }
  const std::string before = bytes_of(file);
  EXPECT_EQ(trim_closed_recording(file), 0u);
  EXPECT_EQ(bytes_of(file), before);

  const std::size_t end = records_end(file);
  std::filesystem::resize_file(file, end - oni::kRecordHeader);  // no end record
  const std::string unclosed = bytes_of(file);
  EXPECT_EQ(trim_closed_recording(file), 0u);
  EXPECT_EQ(bytes_of(file), unclosed);
  EXPECT_EQ(trim_closed_recording(dir_ / "missing.oni"), 0u);
}

// `pairlab retrack` cuts the padding of a recording closed before the cut existed, and SIGKILL
// at any moment of it (from its start to its tracking, past the cut) leaves the file either as
// it was or cut right after its records: every byte of the records in place, every frame
// played by OpenNI2's player.
TEST(OniTrimKilled, ARetrackKilledAtAnyMomentOfItsCutLeavesARecordingThatPlaysEveryFrame) {
  StudyFixture fx(1);
  const auto run =
      run_pairlab("record " + fx.path.string() + " --cell " + std::to_string(fx.cells[0]) +
                  " --tracker pairlab --duration 1 --virtual speed=0\\&depth=on");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Take take = Study::open(fx.path, StudyAccess::ReadOnly).takes().at(0);
  const auto file = take_depth_file(fx.path, take);
  const std::string records = bytes_of(file);
  const int frames = read_oni_records(file.string()).frames;
  ASSERT_GT(frames, 10);
  ASSERT_EQ(records_end(file), records.size()) << "a new recording is already cut";
  const std::size_t padded = pad_as_openni2_closes(file);

  bool cut = false;
  for (int delay_ms = 0; !cut; delay_ms = delay_ms == 0 ? 1 : 2 * delay_ms) {
    PairlabProcess retrack({"retrack", fx.path.string(), "--take", take.key},
                           PairlabProcess::Stream::Stdout);
    ASSERT_TRUE(retrack.started());
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    retrack.send(SIGKILL);
    const bool finished = WIFEXITED(retrack.wait());
    const std::size_t size = std::filesystem::file_size(file);
    ASSERT_TRUE(size == padded || size == records.size())
        << size << " bytes after " << delay_ms << " ms";
    ASSERT_EQ(bytes_of(file).substr(0, records.size()), records) << "after " << delay_ms << " ms";
    cut = size == records.size();
    ASSERT_TRUE(cut || !finished) << "a retrack that ran to its end left the padding";
  }
  Sensor player;
  player.open(file.string());
  EXPECT_EQ(player.playback_frame_count(), frames);
  player.set_playback_speed(0);
  player.start();
  EXPECT_EQ(static_cast<int>(play_all(player).size()), frames);
}

}  // namespace
}  // namespace pairlab::capture
