#include "capture/preflight.h"

#include <gtest/gtest.h>

namespace pairlab::capture {
namespace {

PreflightInput all_good() {
  PreflightInput in;
  in.sensor_open = true;
  in.since_last_frame_s = 0.03;
  in.tracker_running = true;
  in.bodies_in_view = 2;
  in.a = Eigen::Vector3f(0.45f, 0.9f, 3.0f);
  in.b = Eigen::Vector3f(-0.45f, 0.9f, 3.1f);
  return in;
}

const PreflightCheck& check(const PreflightReport& report, const std::string& name) {
  for (const auto& c : report.checks) {
    if (c.name == name) return c;
  }
  throw std::out_of_range(name);
}

TEST(SessionPreflight, ReadyWhenTwoPeopleStandInRangeOnTheirSides) {
  const auto report = run_preflight(all_good());
  EXPECT_TRUE(report.ok());
  EXPECT_EQ(report.summary(), "ready");
  EXPECT_EQ(report.checks.size(), 6u);
}

TEST(SessionPreflight, StalledStreamIsNotReady) {
  auto in = all_good();
  in.since_last_frame_s = 2.0;
  const auto report = run_preflight(in);
  EXPECT_FALSE(check(report, "streaming").ok);
  EXPECT_EQ(report.summary().rfind("streaming:", 0), 0u);
  EXPECT_EQ(check(report, "streaming").detail, "no frame for 2000 ms");
}

TEST(SessionPreflight, SensorOpenButNoFrameYetSaysSoInsteadOfANonsenseDuration) {
  auto in = all_good();
  in.since_last_frame_s = PreflightInput{}.since_last_frame_s;  // no frame has arrived
  EXPECT_EQ(check(run_preflight(in), "streaming").detail, "no frame yet");
}

TEST(SessionPreflight, MissingSensorSaysWhy) {
  PreflightInput in;
  in.sensor_error = "Device::open on freenect2://0: LIBUSB_ERROR_ACCESS";
  const auto report = run_preflight(in);
  EXPECT_FALSE(report.ok());
  EXPECT_NE(report.summary().find("LIBUSB_ERROR_ACCESS"), std::string::npos);
}

TEST(SessionPreflight, ThreeBodiesAreNotReady) {
  auto in = all_good();
  in.bodies_in_view = 3;
  const auto report = run_preflight(in);
  EXPECT_FALSE(check(report, "bodies").ok);
  EXPECT_NE(check(report, "bodies").detail.find("step out"), std::string::npos);
}

TEST(SessionPreflight, PersonTooFarOrTooNearIsNamed) {
  auto in = all_good();
  in.b = Eigen::Vector3f(-0.4f, 0.9f, 4.8f);
  auto report = run_preflight(in);
  EXPECT_FALSE(check(report, "range").ok);
  EXPECT_NE(check(report, "range").detail.find("B is at 4.80 m"), std::string::npos);
  in = all_good();
  in.a = Eigen::Vector3f(0.4f, 0.9f, 0.3f);
  report = run_preflight(in);
  EXPECT_NE(check(report, "range").detail.find("A is at 0.30 m"), std::string::npos);
}

TEST(SessionPreflight, SwappedPlacesAreNotReady) {
  auto in = all_good();
  std::swap(in.a, in.b);
  auto report = run_preflight(in);
  EXPECT_FALSE(check(report, "sides").ok);
  PreflightOptions mirrored;
  mirrored.a_side = -1;
  EXPECT_TRUE(run_preflight(in, mirrored).ok());
}

}  // namespace
}  // namespace pairlab::capture
