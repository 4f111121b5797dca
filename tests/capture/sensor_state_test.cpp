// The Sensor's state machine refuses calls that make no sense in its current state, and says
// which state it is in.
#include <gtest/gtest.h>

#include "driver_support.h"

namespace pairlab::capture {
namespace {

using testing::virtual_uri;

TEST(SensorState, ReadingAClosedSensorIsRefusedNamingTheState) {
  Sensor sensor;
  try {
    sensor.read(std::chrono::milliseconds(10));
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_EQ(e.call(), "Sensor::read");
    EXPECT_NE(std::string(e.what()).find("the sensor is closed"), std::string::npos) << e.what();
  }
}

TEST(SensorState, StartingTwiceIsRefused) {
  Sensor sensor;
  sensor.open(virtual_uri("twice", "speed=0"));
  sensor.start();
  EXPECT_THROW(sensor.start(), SensorError);
  EXPECT_EQ(sensor.state(), SensorState::Streaming);
}

TEST(SensorState, OpeningAnOpenSensorIsRefused) {
  Sensor sensor;
  sensor.open(virtual_uri("open-twice", "speed=0"));
  EXPECT_THROW(sensor.open(virtual_uri("open-twice", "speed=0")), SensorError);
  EXPECT_EQ(sensor.state(), SensorState::Open);
}

TEST(SensorState, AnUnknownDeviceFailsToOpenWithOpenNIsReason) {
  Sensor sensor;
  try {
    sensor.open("freenect2://7");
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_EQ(e.call(), "Device::open");
    EXPECT_EQ(e.device(), "freenect2://7");
    EXPECT_NE(std::string(e.what()).find("Couldn't open device 'freenect2://7'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(sensor.state(), SensorState::Closed);
}

TEST(SensorState, AModeTheDeviceDoesNotHaveIsRefused) {
  Sensor sensor;
  sensor.open(virtual_uri("bad-mode", "speed=0"));
  EXPECT_THROW(sensor.set_mode(StreamKind::Depth, StreamMode{320, 240, 30, 100}), SensorError);
  EXPECT_EQ(sensor.mode(StreamKind::Depth).width, 512);
}

TEST(SensorState, CloseIsAlwaysAllowedAndReturnsToClosed) {
  Sensor sensor;
  sensor.close();
  sensor.open(virtual_uri("close", "speed=0"));
  sensor.start();
  sensor.close();
  EXPECT_EQ(sensor.state(), SensorState::Closed);
  sensor.open(virtual_uri("close", "speed=0"));
  EXPECT_EQ(sensor.state(), SensorState::Open);
}

}  // namespace
}  // namespace pairlab::capture
