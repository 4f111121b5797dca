// The fakenect dump `pairlab simulate-kinect1` writes: laid out as fakenect-record lays it out
// and as Debian's fakenect (0.5.3) parses it, the depth being the rendered people in raw 11-bit.
#include "capture/fakenect_dump.h"

#include <gtest/gtest.h>
#include <libfreenect.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/kinect_v1.h"
#include "tests/support/temp_folder.h"

namespace pairlab::capture {
namespace {

namespace fs = std::filesystem;

class FakenectDump : public ::testing::Test {
 protected:
  std::vector<std::string> index_lines() const {
    std::ifstream in(dir_ / "INDEX.txt");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }

  test_support::TempFolder folder_{"fakenect"};
  const std::filesystem::path& dir_ = folder_.path();
};

TEST_F(FakenectDump, IndexNamesEachDepthFrameThenItsAccelerometerAsFakenectParsesThem) {
  const FakenectDumpSummary summary = write_fakenect_dump(dir_, {3, 4, "capsules"});
  EXPECT_EQ(summary.depth_frames, 4);
  const auto lines = index_lines();
  ASSERT_EQ(lines.size(), 8u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    char type = 0;
    double host_s = 0;
    unsigned stamp = 0;
    // fakenect's own parse of an index line (fakenect.c, parse_line).
    ASSERT_EQ(std::sscanf(lines[i].c_str(), "%c-%lf-%u-", &type, &host_s, &stamp), 3) << lines[i];
    EXPECT_EQ(type, i % 2 == 0 ? 'd' : 'a') << lines[i];
    const unsigned frame = static_cast<unsigned>(i / 2);
    EXPECT_EQ(stamp, frame * sim::kKinectV1TicksPerFrame) << "60 MHz stamps, 30 Hz";
    EXPECT_NEAR(host_s, 1.0 + frame / 30.0, 1e-6) << "fakenect paces replay by these";
    EXPECT_TRUE(fs::exists(dir_ / lines[i])) << lines[i];
  }
  EXPECT_EQ(fs::file_size(dir_ / lines[1]), sizeof(freenect_raw_tilt_state));
}

TEST_F(FakenectDump, DepthIsA640x480PgmOfRawValuesShowingTwoPeopleAtAboutThreeMetres) {
  write_fakenect_dump(dir_, {3, 1, "capsules"});
  const std::string pgm = read(dir_ / index_lines().at(0));
  const std::string header = "P5 640 480 65535\n";
  ASSERT_EQ(pgm.substr(0, header.size()), header);
  ASSERT_EQ(pgm.size(), header.size() + 640u * 480u * 2u);
  std::vector<std::uint16_t> raw(640 * 480);
  std::memcpy(raw.data(), pgm.data() + header.size(), raw.size() * 2);
  int people = 0, none = 0;
  for (std::uint16_t r : raw) {
    ASSERT_LE(r, sim::kKinectV1NoReading);
    const int mm = sim::kinect_v1_raw_to_mm(r);
    if (r == sim::kKinectV1NoReading) ++none;
    if (mm > 2500 && mm < 3500) ++people;
  }
  EXPECT_GT(people, 5000) << "two adults at ~3 m fill thousands of pixels";
  EXPECT_GT(none, 1000) << "beyond 4 m the v1 reports nothing";
}

TEST_F(FakenectDump, TheSameSeedWritesTheSameBytesAndAnotherSeedOthers) {
  write_fakenect_dump(dir_ / "one", {5, 2, "capsules"});
  write_fakenect_dump(dir_ / "two", {5, 2, "capsules"});
  write_fakenect_dump(dir_ / "six", {6, 2, "capsules"});
  const std::string last = "d-1.033333-2000000.pgm";
  EXPECT_EQ(read(dir_ / "one" / last), read(dir_ / "two" / last));
  EXPECT_NE(read(dir_ / "one" / last), read(dir_ / "six" / last));
}

TEST_F(FakenectDump, AnExistingDumpIsRefusedAndLeftAsItWas) {
  write_fakenect_dump(dir_, {3, 2, "capsules"});
  const std::string before = read(dir_ / "INDEX.txt");
  try {
    write_fakenect_dump(dir_, {4, 5, "capsules"});
    FAIL() << "overwrote a dump";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir_.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("INDEX.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(dir_ / "INDEX.txt"), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 5);
}

TEST_F(FakenectDump, AnUnknownBodyModelIsRefusedByNameBeforeAnythingIsWritten) {
  try {
    write_fakenect_dump(dir_ / "new", {3, 2, "robots"});
    FAIL() << "accepted body model robots";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'robots'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("capsules"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "new"));
}

}  // namespace
}  // namespace pairlab::capture
