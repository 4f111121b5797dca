// The live partner through real ZeroMQ sockets: what a robot's subscriber sees, and that a
// subscriber that stops reading costs the capture and the recording nothing.
#include <gtest/gtest.h>

#include <zmq.hpp>

#include "live/live_partner.h"
#include "tests/live/live_fixture.h"

namespace pairlab::live_test {
namespace {

zmq::socket_t subscriber(zmq::context_t& context, const std::string& endpoint, int rcvhwm) {
  zmq::socket_t sub(context, zmq::socket_type::sub);
  sub.set(zmq::sockopt::rcvhwm, rcvhwm);
  sub.set(zmq::sockopt::linger, 0);
  sub.set(zmq::sockopt::subscribe, "");
  sub.connect(endpoint);
  return sub;
}

std::vector<live::LiveMessage> receive(zmq::socket_t& sub, long long count) {
  std::vector<live::LiveMessage> out;
  sub.set(zmq::sockopt::rcvtimeo, 20000);  // only a broken build waits this long
  while (static_cast<long long>(out.size()) < count) {
    zmq::message_t msg;
    if (!sub.recv(msg)) break;
    out.push_back(live::live_message_from_json(msg.to_string_view()));
  }
  return out;
}

Take live_take(const TrainedStudy& s) {
  Take take;
  take.key = "live-take";
  take.participant_a = s.participant("P01").id;
  take.participant_b = s.participant("P02").id;
  take.layout = "kinect_v2";
  take.source = TakeSource::Live;
  take.source_detail = std::string(kLivePartnerDetail) + "test";
  return take;
}

TEST(LiveTransport, ASubscriberReceivesEveryMessageInOrderWithMonotonicTimes) {
  TrainedStudy s("pairlab_live_subscriber");
  constexpr long long kFrames = 200;
  zmq::context_t context;
  // Room for the whole run in ZeroMQ's queues: this subscriber must lose nothing.
  auto publisher = std::make_shared<live::ZmqPublisher>("tcp://127.0.0.1:*", 4 * kFrames);
  zmq::socket_t sub = subscriber(context, publisher->endpoint(), 4 * kFrames);
  ASSERT_EQ(publisher->wait_for_subscribers(1, std::chrono::seconds(20)), 1);

  live::LivePartnerOptions options;
  options.queue_frames = 2 * kFrames;
  live::LivePartner partner(s.model, "kinect_v2", options, publisher);
  auto first = std::make_shared<FirstFrames>(partner.sink(), kFrames);
  capture::LiveCaptureOptions capture_options;
  capture_options.sinks.push_back(first);
  capture::LiveCapture capture(tracker_for(scene_uri()), capture_options);

  const auto messages = receive(sub, kFrames);
  ASSERT_EQ(static_cast<long long>(messages.size()), kFrames);
  for (long long k = 0; k < kFrames; ++k) {
    const auto& m = messages[k];
    EXPECT_EQ(m.seq, k);
    EXPECT_EQ(m.layout, "kinect_v2");
    EXPECT_EQ(m.b.joint_count(), 25);
    EXPECT_GE(m.generated_us, m.host_time_us);
    if (k > 0) {
      const auto& p = messages[k - 1];
      EXPECT_GT(m.frame, p.frame);
      EXPECT_GT(m.device_time_us, p.device_time_us);
      EXPECT_GE(m.host_time_us, p.host_time_us);
      EXPECT_GE(m.generated_us, p.generated_us);
    }
  }
  partner.stop();
  EXPECT_EQ(partner.stats().published, kFrames);
  EXPECT_EQ(partner.stats().dropped, 0);
}

TEST(LiveTransport, AStalledSubscriberLeavesCaptureAndRecordingUntouched) {
  TrainedStudy s("pairlab_live_stalled");
  constexpr long long kFrames = 300;
  zmq::context_t context;
  // ZeroMQ holds at most a few messages for the stalled one; the healthy one has room for all.
  auto publisher = std::make_shared<live::ZmqPublisher>("tcp://127.0.0.1:*", 2 * kFrames);
  zmq::socket_t stalled = subscriber(context, publisher->endpoint(), 1);
  stalled.set(zmq::sockopt::rcvbuf, 4096);
  zmq::socket_t healthy = subscriber(context, publisher->endpoint(), 2 * kFrames);
  ASSERT_EQ(publisher->wait_for_subscribers(2, std::chrono::seconds(20)), 2);

  auto recorder = std::make_shared<capture::Recorder>(s.path, live_take(s));
  live::LivePartnerOptions options;
  options.queue_frames = 2 * kFrames;
  live::LivePartner partner(s.model, "kinect_v2", options, publisher, recorder);
  auto first = std::make_shared<FirstFrames>(partner.sink(), kFrames);
  {
    capture::LiveCaptureOptions capture_options;
    capture_options.sinks.push_back(first);
    capture::LiveCapture capture(tracker_for(scene_uri()), capture_options);
    const auto messages = receive(healthy, kFrames);
    EXPECT_EQ(static_cast<long long>(messages.size()), kFrames);
    // Capture goes on past the frames handed to the partner: nothing waits for the stalled one.
    EXPECT_TRUE(eventually([&] { return capture.snapshot().frames > kFrames + 30; }));
  }
  partner.stop();
  EXPECT_EQ(recorder->finish(), TakeStatus::Complete);
  const auto r = recorder->stats();
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.committed, kFrames);
  EXPECT_EQ(partner.stats().dropped, 0);
  EXPECT_EQ(partner.stats().published, kFrames);
  // The stored take is A as tracked and B as generated, frame for frame.
  const auto frames = s.study.frames(recorder->take_id());
  ASSERT_EQ(static_cast<long long>(frames.size()), kFrames);
  EXPECT_TRUE(s.study.take(recorder->take_id()).has_generated_partner());
}

TEST(LiveTransport, ADeviceLostMidLiveIsSurvivedAndBStartsAfresh) {
  TrainedStudy s("pairlab_live_disconnect");
  constexpr long long kFrames = 100;
  std::mutex mutex;
  std::vector<live::LiveMessage> messages;
  live::LivePartnerOptions options;
  options.queue_frames = 2 * kFrames;
  options.on_message = [&](const live::LiveMessage& m) {
    std::lock_guard lock(mutex);
    messages.push_back(m);
  };
  live::LivePartner partner(s.model, "kinect_v2", options);
  auto first = std::make_shared<FirstFrames>(partner.sink(), kFrames);
  capture::LiveCaptureOptions capture_options;
  capture_options.sinks.push_back(first);
  capture_options.reconnect_every = std::chrono::milliseconds(100);
  capture::LiveCapture capture(tracker_for(scene_uri("disconnect_after=40&return_after_ms=200")),
                               capture_options);
  ASSERT_TRUE(eventually([&] { return first->passed() == kFrames; }));
  partner.stop();
  EXPECT_EQ(capture.snapshot().disconnects, 1);
  const auto stats = partner.stats();
  EXPECT_EQ(stats.frames, kFrames);
  EXPECT_EQ(stats.segments, 2);
  std::lock_guard lock(mutex);
  ASSERT_EQ(static_cast<long long>(messages.size()), kFrames);
  EXPECT_EQ(messages.front().segment, 1);
  EXPECT_EQ(messages.back().segment, 2);
  for (long long k = 0; k < kFrames; ++k) EXPECT_EQ(messages[k].seq, k);
}

TEST(LiveScene, OneBodyInViewIsTheHumanAndBStartsAtTheTrainingMean) {
  TrainedStudy s("pairlab_live_one_body");
  constexpr long long kFrames = 90;
  std::mutex mutex;
  std::vector<live::LiveMessage> messages;
  live::LivePartnerOptions options;  // start: partner, but none is tracked
  options.queue_frames = 2 * kFrames;
  options.on_message = [&](const live::LiveMessage& m) {
    std::lock_guard lock(mutex);
    messages.push_back(m);
  };
  live::LivePartner partner(s.model, "kinect_v2", options);
  auto kept = std::make_shared<KeepFrames>();
  auto first = std::make_shared<FirstFrames>(partner.sink(), kFrames);
  auto first_kept = std::make_shared<FirstFrames>(kept, kFrames);
  capture::LiveCaptureOptions capture_options;
  // The sensor's right side (-x) is B's by default: the lone person is found anyway.
  capture_options.pairing.a_side = -1;
  capture_options.sinks = {first, first_kept};
  capture::LiveCapture capture(tracker_for(scene_uri("b=untracked")), capture_options);
  ASSERT_TRUE(
      eventually([&] { return first->passed() == kFrames && first_kept->passed() == kFrames; }));
  partner.stop();

  const auto frames = kept->frames();
  std::lock_guard lock(mutex);
  ASSERT_EQ(static_cast<long long>(messages.size()), kFrames);
  const int root = layout_by_name("kinect_v2").root;
  // B's first pose is the training mean pose where the training partners stood on average.
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(messages[0].b.position(d, root), s.model.norm.output_mean(3 * root + d), 1e-5);
  int with_human = 0;
  for (long long k = 0; k < kFrames; ++k) {
    ASSERT_LE(frames[k].bodies.size(), 1u);
    if (frames[k].bodies.empty()) continue;
    ++with_human;
    EXPECT_EQ(messages[k].human_body, frames[k].bodies[0].id);
    EXPECT_EQ(max_difference(messages[k].a, frames[k].bodies[0].pose), 0.0f);
    EXPECT_TRUE(messages[k].b.position.allFinite());
  }
  EXPECT_GT(with_human, 0);
}

}  // namespace
}  // namespace pairlab::live_test
