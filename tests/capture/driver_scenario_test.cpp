// Where the virtual Kinect's scenario comes from: configuration file, environment, URI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "driver_support.h"

namespace pairlab::capture {
namespace {

// The driver reads the environment when a device is opened; restore it for the other tests.
class ScenarioEnvironment : public ::testing::Test {
 protected:
  void TearDown() override {
    unsetenv("PAIRLAB_VIRTUAL_KINECT");
    unsetenv("PAIRLAB_VIRTUAL_KINECT_CONFIG");
  }
};

TEST_F(ScenarioEnvironment, TheEnvironmentSetsTheDefaultDevicesScenario) {
  setenv("PAIRLAB_VIRTUAL_KINECT", "seed=42&hands=BB&speed=0", 1);
  Sensor sensor;
  sensor.open("pairlab-virtual://kinect/0");
  const std::string scenario = sensor.virtual_scenario();
  EXPECT_NE(scenario.find("seed=42"), std::string::npos) << scenario;
  EXPECT_NE(scenario.find("hands=BB"), std::string::npos) << scenario;
}

TEST_F(ScenarioEnvironment, TheUriWinsOverTheEnvironmentAndTheFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("pairlab-virtual-" + std::to_string(::getpid()) + ".conf");
  {
    std::ofstream out(path);
    out << "# lab defaults\nseed = 7\nheight = low\nspeed = 0\n";
  }
  setenv("PAIRLAB_VIRTUAL_KINECT_CONFIG", path.c_str(), 1);
  setenv("PAIRLAB_VIRTUAL_KINECT", "height=high", 1);
  Sensor sensor;
  sensor.open("pairlab-virtual://kinect/layers?hands=LR");
  const std::string scenario = sensor.virtual_scenario();
  EXPECT_NE(scenario.find("seed=7"), std::string::npos) << scenario;
  EXPECT_NE(scenario.find("height=high"), std::string::npos) << scenario;
  EXPECT_NE(scenario.find("hands=LR"), std::string::npos) << scenario;
  std::filesystem::remove(path);
}

TEST_F(ScenarioEnvironment, ABadConfigurationLineIsNamedWithFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("pairlab-virtual-bad-" + std::to_string(::getpid()) + ".conf");
  {
    std::ofstream out(path);
    out << "seed = 7\nspeed = fast\n";
  }
  setenv("PAIRLAB_VIRTUAL_KINECT_CONFIG", path.c_str(), 1);
  Sensor sensor;
  try {
    sensor.open("pairlab-virtual://kinect/0");
    FAIL() << "opened with a bad configuration file";
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":2: speed=fast: not a number"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pairlab::capture
