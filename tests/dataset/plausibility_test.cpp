// The one rule for values a sensor can give (dataset/plausibility.h) at its edges, and the
// regular-files-only reader every importer opens its files with (dataset/input_file.h).
#include "dataset/plausibility.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "dataset/input_file.h"
#include "fixtures.h"

namespace pairlab {
namespace {

TEST(Plausibility, TheBoundsAreInclusiveAndEverythingBeyondIsRefusedWithTheRange) {
  EXPECT_EQ(frame_rate_problem(1), "");
  EXPECT_EQ(frame_rate_problem(29.97), "");
  EXPECT_EQ(frame_rate_problem(500), "");
  EXPECT_EQ(frame_rate_problem(0.5),
            "0.5 frames per second is not a sensor's frame rate "
            "(PairLab takes 1 to 500)");
  EXPECT_NE(frame_rate_problem(1e-300), "");
  EXPECT_NE(frame_rate_problem(500.5), "");
  EXPECT_EQ(frame_time_problem(0), "");
  EXPECT_EQ(frame_time_problem(86400), "");
  EXPECT_NE(frame_time_problem(86400.5), "");
  EXPECT_NE(frame_time_problem(-1e-9), "");
  EXPECT_EQ(time_order_problem(1.0, 1.0), "");  // two frames at one time: not going back
  EXPECT_NE(time_order_problem(0.9, 1.0), "");
  EXPECT_EQ(coordinate_problem(-20.0f), "");
  EXPECT_EQ(coordinate_problem(0.54f), "");
  EXPECT_EQ(coordinate_problem(1.8497e38f),
            "1.8497e+38 m is not within 20 m of the sensor (a damaged value, or not metres)");
  EXPECT_NE(coordinate_problem(540.0f), "");  // millimetres read as metres
  EXPECT_EQ(annotation_time_problem(0, 3800), "");
  EXPECT_EQ(annotation_time_problem(3800, 3800), "");
  EXPECT_EQ(annotation_time_problem(900000, 3800),
            "time 900000 ms is after the take's end (3800 ms)");
}

TEST(Plausibility, OnlyTrackedJointsOfAPoseCountAndTheJointIsNamed) {
  Pose pose(25);
  pose.position(1, 7) = 1e30f;  // not tracked: never stored, no matter
  EXPECT_EQ(pose_problem(pose, kinect_v2_layout()), "");
  pose.state[7] = JointState::Inferred;
  EXPECT_EQ(pose_problem(pose, kinect_v2_layout()).rfind("HandLeft_y 1e+30 m", 0), 0u);
  EXPECT_EQ(frame_problem(0.1, 0.2, Pose(25), pose, kinect_v2_layout()).rfind("time 0.1 s", 0), 0u);
  EXPECT_EQ(frame_problem(0.3, 0.2, Pose(25), pose, kinect_v2_layout()).rfind("person B, ", 0), 0u);
}

TEST(InputFile, OnlyARegularFileIsOpenedAndAFifoIsRefusedWithoutWaiting) {
  testing::TempDir dir;
  const auto fifo = dir / "f";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(InputFile(fifo).problem(), "not a regular file but a FIFO");
  EXPECT_EQ(InputFile(dir.path()).problem(), "not a regular file but a folder");
  EXPECT_EQ(InputFile("/dev/zero").problem(), "not a regular file but a character device");
  EXPECT_EQ(InputFile(dir / "none").problem(), "cannot open it: No such file or directory");
  { std::ofstream(dir / "t.txt") << "one\r\ntwo\n\nthree"; }
  InputFile file(dir / "t.txt");
  ASSERT_TRUE(file.is_open()) << file.problem();
  std::string line;
  ASSERT_TRUE(file.read_line(line));
  EXPECT_EQ(line, "one\r");
  ASSERT_TRUE(file.read_line(line));
  EXPECT_EQ(line, "two");
  ASSERT_TRUE(file.read_line(line));
  EXPECT_EQ(line, "");
  EXPECT_EQ(file.read_all(), "three");
  EXPECT_FALSE(file.read_line(line));
}

}  // namespace
}  // namespace pairlab
