// The live path against `pairlab generate`: the virtual Kinect plays a pair, the take is
// recorded; it plays the same pair again with the live partner; B must be the offline B.
#include <gtest/gtest.h>

#include "live/live_partner.h"
#include "tests/live/live_fixture.h"

namespace pairlab::live_test {
namespace {

constexpr long long kFrames = 120;

struct RecordedTake {
  Id id = 0;
  std::vector<Frame> frames;
};

RecordedTake record_scene(TrainedStudy& s, const std::string& uri) {
  Take take;
  take.key = "recorded-" + std::to_string(s.study.takes().size());
  take.participant_a = s.participant("P01").id;
  take.participant_b = s.participant("P02").id;
  take.layout = "kinect_v2";
  take.source = TakeSource::Virtual;
  capture::RecorderOptions options;
  options.queue_frames = 2 * kFrames;
  auto recorder = std::make_shared<capture::Recorder>(s.path, take, options);
  auto first = std::make_shared<FirstFrames>(recorder, kFrames);
  {
    capture::LiveCaptureOptions capture_options;
    capture_options.sinks.push_back(first);
    capture::LiveCapture capture(tracker_for(uri), capture_options);
    EXPECT_TRUE(eventually([&] { return first->passed() == kFrames; }));
  }
  EXPECT_EQ(recorder->finish(), TakeStatus::Complete);
  EXPECT_EQ(recorder->stats().dropped, 0);
  RecordedTake out;
  out.id = recorder->take_id();
  out.frames = s.study.frames(out.id);
  return out;
}

std::vector<live::LiveMessage> run_live(const TrainedStudy& s, const std::string& uri,
                                        live::LivePartnerOptions options) {
  std::mutex mutex;
  std::vector<live::LiveMessage> messages;
  options.queue_frames = 2 * kFrames;  // nothing may be dropped: the comparison is per frame
  options.on_message = [&](const live::LiveMessage& m) {
    std::lock_guard lock(mutex);
    messages.push_back(m);
  };
  live::LivePartner partner(s.model, "kinect_v2", options);
  auto first = std::make_shared<FirstFrames>(partner.sink(), kFrames);
  {
    capture::LiveCaptureOptions capture_options;
    capture_options.sinks.push_back(first);
    capture::LiveCapture capture(tracker_for(uri), capture_options);
    EXPECT_TRUE(eventually([&] { return first->passed() == kFrames; }));
  }
  partner.stop();
  EXPECT_EQ(partner.stats().dropped, 0);
  EXPECT_EQ(partner.stats().segments, 1);
  std::lock_guard lock(mutex);
  return messages;
}

void expect_same_partner(const std::vector<live::LiveMessage>& live,
                         const std::vector<Frame>& offline) {
  ASSERT_EQ(live.size(), offline.size());
  for (std::size_t f = 0; f < live.size(); ++f) {
    ASSERT_EQ(max_difference(live[f].a, offline[f].a), 0.0f) << "A differs at frame " << f;
    ASSERT_LE(max_difference(live[f].b, offline[f].b), 1e-4f) << "B differs at frame " << f;
  }
}

TEST(LiveEqualsOffline, LiveBIsGenerateBForARecordedTakeStartingFromThePartner) {
  TrainedStudy s("pairlab_live_offline_true");
  const std::string uri = scene_uri();
  const RecordedTake recorded = record_scene(s, uri);
  ASSERT_EQ(recorded.frames.size(), static_cast<std::size_t>(kFrames));

  live::LivePartnerOptions options;
  options.start = live::parse_partner_start("partner");
  const auto live = run_live(s, uri, options);

  const Id generated = trainer::generate_take(s.study, s.model_id, s.model, recorded.id,
                                              trainer::StartPose::TrueFirstFrame);
  expect_same_partner(live, s.study.frames(generated));
}

TEST(LiveEqualsOffline, LiveBFromAFixedRobotPositionIsGenerateWithTheMeanStart) {
  TrainedStudy s("pairlab_live_offline_mean");
  const std::string uri = scene_uri("hands=LL&repetition=2");
  const RecordedTake recorded = record_scene(s, uri);
  ASSERT_EQ(recorded.frames.size(), static_cast<std::size_t>(kFrames));

  // The robot stands where the recorded partner's root was in the first frame.
  const int root = layout_by_name("kinect_v2").root;
  ASSERT_TRUE(recorded.frames[0].b.known(root));
  live::LivePartnerOptions options;
  options.start.at = live::StartAt::Fixed;
  options.start.root = recorded.frames[0].b.position.col(root);
  const auto live = run_live(s, uri, options);

  const Id generated = trainer::generate_take(s.study, s.model_id, s.model, recorded.id,
                                              trainer::StartPose::MeanPose);
  expect_same_partner(live, s.study.frames(generated));
}

}  // namespace
}  // namespace pairlab::live_test
