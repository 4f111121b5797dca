// Streaming from the virtual Kinect through the real OpenNI2 runtime: frames, clocks, modes and
// the ground truth that travels beside them.
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <thread>

#include "dataset/names.h"
#include "driver_support.h"
#include "sim/depth_render.h"
#include "sim/performer.h"

namespace pairlab::capture {
namespace {

using testing::next_depth;
using testing::pixel;
using testing::virtual_uri;

TEST(VirtualKinectStream, DeliversDepthFramesWithDeviceAndHostTimestamps) {
  Sensor sensor;
  sensor.open(virtual_uri("stream", "speed=0&seed=4"));
  EXPECT_EQ(sensor.state(), SensorState::Open);
  EXPECT_TRUE(sensor.is_virtual());
  sensor.start();
  EXPECT_EQ(sensor.state(), SensorState::Streaming);
  std::vector<SensorFrame> frames;
  for (int i = 0; i < 12; ++i) frames.push_back(next_depth(sensor));
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(frames[i].index, i);
    EXPECT_EQ(frames[i].device_time_us, static_cast<std::uint64_t>(i) * 33369u);
    EXPECT_EQ(frames[i].width, 512);
    EXPECT_EQ(frames[i].height, 424);
    ASSERT_EQ(frames[i].depth.size(), 512u * 424u);
    if (i > 0) {
      EXPECT_GE(frames[i].host_time, frames[i - 1].host_time);
    }
  }
  const SensorCounters counters = sensor.counters();
  EXPECT_GE(counters.frames, 12);  // the next frame may already be waiting in the queue
  EXPECT_EQ(counters.dropped, 0);
  EXPECT_EQ(counters.timestamp_jumps, 0);
  sensor.stop();
  EXPECT_EQ(sensor.state(), SensorState::Open);
  sensor.close();
  EXPECT_EQ(sensor.state(), SensorState::Closed);
}

TEST(VirtualKinectStream, DepthShowsBothPeopleAsSolidsInFrontOfTheFloor) {
  Sensor sensor;
  sensor.open(virtual_uri("solids", "speed=0"));
  sensor.start();
  const SensorFrame frame = next_depth(sensor);
  const auto bodies = sensor.virtual_bodies(frame);
  ASSERT_TRUE(bodies);
  ASSERT_GE(bodies->bodies.size(), 2u);
  const auto k = sim::DepthIntrinsics::kinect_v2(frame.width, frame.height);
  const int spine = 1;  // SpineMid
  for (int person = 0; person < 2; ++person) {
    const Eigen::Vector3d chest = bodies->bodies[person].pose.position.col(spine).cast<double>();
    const Eigen::Vector2d px = k.project(chest);
    const int mm = pixel(frame, static_cast<int>(px.x()), static_cast<int>(px.y()));
    // The surface of the torso is a little nearer than the joint at its centre.
    EXPECT_GT(mm, chest.z() * 1000 - 250) << "person " << person;
    EXPECT_LT(mm, chest.z() * 1000 + 1) << "person " << person;
  }
  // The bottom row sees the floor one metre below the sensor, nearer than the people.
  const int floor = pixel(frame, frame.width / 2, frame.height - 1);
  EXPECT_GT(floor, 500);
  EXPECT_LT(floor, 2000);
  // The top corner looks over everyone's head at nothing in range.
  EXPECT_EQ(pixel(frame, 0, 0), 0);
}

TEST(VirtualKinectStream, GroundTruthBodiesBelongToTheFrameTheyAreAskedFor) {
  Sensor sensor;
  sensor.open(virtual_uri("truth", "speed=0&seed=9&hands=LR"));
  sensor.start();
  SensorFrame first = next_depth(sensor);
  SensorFrame later = first;
  for (int i = 0; i < 5; ++i) later = next_depth(sensor);
  const auto a = sensor.virtual_bodies(first);
  const auto b = sensor.virtual_bodies(later);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->frame_index, first.index);
  EXPECT_EQ(b->frame_index, later.index);
  EXPECT_EQ(b->timestamp_us, later.device_time_us);
  EXPECT_EQ(a->seed, 9u);
  EXPECT_EQ(a->hand_a, Hand::Left);
  EXPECT_EQ(a->hand_b, Hand::Right);
  ASSERT_EQ(a->bodies.size(), 2u);
  EXPECT_EQ(a->bodies[0].role, sim::VirtualRole::A);
  EXPECT_EQ(a->bodies[1].role, sim::VirtualRole::B);
  EXPECT_NE(a->bodies[0].body_id, a->bodies[1].body_id);
  EXPECT_EQ(a->bodies[0].pose.joint_count(), 25);
  // A stands on the sensor's left (+x), B on its right.
  EXPECT_GT(a->bodies[0].pose.position(0, 0), a->bodies[1].pose.position(0, 0));
  EXPECT_NE(sensor.virtual_scenario().find("seed=9"), std::string::npos);
}

TEST(VirtualKinectStream, SwitchesTo640x480WhileStreaming) {
  Sensor sensor;
  sensor.open(virtual_uri("modes", "speed=0"));
  sensor.start();
  EXPECT_EQ(next_depth(sensor).width, 512);
  const StreamMode vga = sensor.modes(StreamKind::Depth)[1];
  sensor.set_mode(StreamKind::Depth, vga);
  EXPECT_EQ(sensor.mode(StreamKind::Depth), vga);
  const SensorFrame frame = next_depth(sensor);
  EXPECT_EQ(frame.width, 640);
  EXPECT_EQ(frame.height, 480);
  EXPECT_EQ(frame.depth.size(), 640u * 480u);
  EXPECT_GT(std::count_if(frame.depth.begin(), frame.depth.end(), [](auto d) { return d > 0; }),
            1000);
}

TEST(VirtualKinectStream, StartsIn640x480WhenTheScenarioAsks) {
  Sensor sensor;
  sensor.open(virtual_uri("vga", "speed=0&mode=640x480"));
  sensor.start();
  EXPECT_EQ(next_depth(sensor).width, 640);
}

TEST(VirtualKinectStream, DepthOffSendsBlankFramesButKeepsTheBodies) {
  Sensor sensor;
  sensor.open(virtual_uri("nodepth", "speed=0&depth=off"));
  sensor.start();
  const SensorFrame frame = next_depth(sensor);
  EXPECT_TRUE(std::all_of(frame.depth.begin(), frame.depth.end(), [](auto d) { return d == 0; }));
  const auto bodies = sensor.virtual_bodies(frame);
  ASSERT_TRUE(bodies);
  EXPECT_EQ(bodies->bodies.size(), 2u);
}

TEST(VirtualKinectStream, LockstepSpeedLosesNoFrameWhenTheReaderIsSlow) {
  Sensor sensor;
  sensor.open(virtual_uri("lockstep", "speed=0"));
  StreamRequest request;
  request.queue_capacity = 2;
  sensor.start(request);
  int expected = 0;
  for (int i = 0; i < 20; ++i) {
    const SensorFrame frame = next_depth(sensor);
    EXPECT_EQ(frame.index, expected++);
    if (i % 5 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  EXPECT_EQ(sensor.counters().queue_overflows, 0);
  EXPECT_EQ(sensor.counters().dropped, 0);
}

TEST(VirtualKinectStream, CallbackReceivesFramesOnTheReaderThread) {
  Sensor sensor;
  std::mutex mutex;
  std::vector<int> indices;
  sensor.set_frame_callback([&](const SensorFrame& frame) {
    std::lock_guard lock(mutex);
    indices.push_back(frame.index);
  });
  sensor.open(virtual_uri("callback", "speed=0"));
  sensor.start();
  // A deadline, not a rate: a sanitizer build renders depth a few frames a second.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < until) {
    {
      std::lock_guard lock(mutex);
      if (indices.size() >= 10) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  sensor.stop();
  std::lock_guard lock(mutex);
  ASSERT_GE(indices.size(), 10u);
  for (std::size_t i = 0; i < indices.size(); ++i) EXPECT_EQ(indices[i], static_cast<int>(i));
}

}  // namespace
}  // namespace pairlab::capture

namespace pairlab::capture {
namespace {

TEST(VirtualKinectStream, ThePairPerformsTheCellTheSessionPrompts) {
  Sensor sensor;
  sensor.open(testing::virtual_uri("perform", "speed=0&hands=RR&height=middle&noise=off"));
  sensor.start();
  const auto before = sensor.virtual_bodies(testing::next_depth(sensor));
  ASSERT_TRUE(before);
  EXPECT_EQ(before->hand_a, Hand::Right);
  sensor.virtual_perform("hands=LL&height=low&repetition=2");
  auto after = sensor.virtual_bodies(testing::next_depth(sensor));
  // A frame already on its way belongs to the old take.
  if (after->hand_a == Hand::Right) after = sensor.virtual_bodies(testing::next_depth(sensor));
  EXPECT_EQ(after->hand_a, Hand::Left);
  EXPECT_EQ(after->hand_b, Hand::Left);
  EXPECT_EQ(after->frame_in_take, 0);
  EXPECT_GT(after->take_cycle, before->take_cycle);
  EXPECT_NE(sensor.virtual_scenario().find("hands=LL&height=low&repetition=2"), std::string::npos);
  EXPECT_THROW(sensor.virtual_perform("speed=2"), SensorError);
}

// What a consumer (pairlab simulate) rebuilds as the truth of a recorded take is what the
// device plays, for the repetition in the URI, not only the first.
TEST(VirtualKinectStream, PlaysTheTakeOfTheCellAndRepetitionItWasOpenedWith) {
  Sensor sensor;
  sensor.open(virtual_uri("repetition",
                          "speed=0&depth=off&seed=5&hands=RL&height=low&"
                          "repetition=2&a_code=P07&b_code=P11"));
  sensor.start();
  const auto truth = sensor.virtual_bodies(next_depth(sensor));
  ASSERT_TRUE(truth && truth->contact_frame);
  const Participant a{0, "P07", 1.75, Handedness::Right, "", ""};
  const Participant b{0, "P11", 1.68, Handedness::Right, "", ""};
  const sim::SimulatedTake expected = sim::simulate_take(sim::performed_cell_scenario(
      sim::cell_scenario(a, b, HandCombination::from_code("RL"), Height::Low, 2, 5), 0));
  EXPECT_EQ(truth->frame_in_take, 0);
  EXPECT_EQ(truth->take_frames, static_cast<int>(expected.frames.size()));
  EXPECT_EQ(*truth->contact_frame, expected.contact_frame);
}

TEST(VirtualKinectStream, NoiseOffReportsTheTruthEveryJointTracked) {
  Sensor sensor;
  sensor.open(testing::virtual_uri("noise-off", "speed=0&noise=off"));
  sensor.start();
  const auto bodies = sensor.virtual_bodies(testing::next_depth(sensor));
  ASSERT_TRUE(bodies);
  for (const sim::VirtualBody& body : bodies->bodies) {
    EXPECT_TRUE(body.pose == body.truth);
    for (JointState s : body.pose.state) EXPECT_EQ(s, JointState::Tracked);
  }
}

// The virtual Kinect plays every participant code a study can hold (dataset/names.h: up to 32
// characters, '.' included) and refuses the others with the store's own sentence.
TEST(VirtualKinectStream, PlaysEveryParticipantCodeAStudyCanHold) {
  const std::string code = "lab.B-participant_2026.07";  // 25 characters, a '.'
  ASSERT_TRUE(participant_problems(Participant{0, code, 1.7, Handedness::Right, "", ""}).empty());
  Sensor sensor;
  sensor.open(virtual_uri("long-code", "speed=0&depth=off&a_code=" + code + "&b_code=P02"));
  EXPECT_NE(sensor.virtual_scenario().find("a_code=" + code), std::string::npos)
      << sensor.virtual_scenario();

  Sensor refused;
  try {
    refused.open(virtual_uri("dash-code", "speed=0&depth=off&a_code=-P01"));
    ADD_FAILURE() << "a code starting with '-' was played";
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("participant code '-P01' must not start with '-'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pairlab::capture
