// The session protocol against the real OpenNI2 runtime, the virtual Kinect and a real study
// file: walking the plan, retakes, skips, resuming, refusals, and a device lost mid-take.
#include <gtest/gtest.h>

#include <thread>

#include "annotate/suggest.h"
#include "capture/session.h"
#include "capture/session_order.h"
#include "capture/virtual_tracker.h"
#include "session_fixture.h"

namespace pairlab::capture {
namespace {

using namespace std::chrono_literals;
using testing::StudyFixture;

constexpr const char* kUri = "pairlab-virtual://kinect/0?seed=11&depth=off";

SessionOptions quick_options() {
  SessionOptions options;
  options.countdown_s = 0.1;
  options.duration_s = 0.5;
  return options;
}

TrackerFactory virtual_kinect(const std::string& uri = kUri) {
  return [uri] { return std::make_unique<VirtualTracker>(uri); };
}

// Ticks the session (as the studio's timer does) until `done` or 15 s.
template <typename Pred>
bool run_until(Session& session, Pred done) {
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < deadline) {
    session.tick();
    if (done(session.view())) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

bool ready(const SessionView& v) {
  return v.state == SessionState::Preparing && v.preflight.ok();
}

// Preparing -> Start -> countdown -> recording -> review.
void record_one_take(Session& session) {
  ASSERT_TRUE(run_until(session, ready)) << session.view().preflight.summary();
  ASSERT_TRUE(session.handle(SessionEvent::Start)) << session.view().message;
  ASSERT_TRUE(run_until(session, [](const SessionView& v) {
    return v.state == SessionState::Review;
  })) << session_state_name(session.view().state);
}

TEST(SessionProtocol, WalksThePlanWithPromptsAndKeepsRetakes) {
  StudyFixture fx(3);
  Id first_take = 0;
  int first_take_frames = 0;
  {
    Session session(fx.path, virtual_kinect(), quick_options());
    EXPECT_EQ(session.view().state, SessionState::ChoosePairing);
    session.choose_pairing(fx.pairing);
    auto v = session.view();
    ASSERT_EQ(v.state, SessionState::Preparing);
    ASSERT_TRUE(v.prompt);
    EXPECT_EQ(v.prompt->cell_id, fx.cells[0]);
    EXPECT_EQ(v.prompt->cell_number, 1);
    EXPECT_EQ(v.prompt->cell_total, 3);
    EXPECT_EQ(v.prompt->a.code, "P01");
    EXPECT_NE(v.prompt->text.find("A P01 on the sensor's left, right hand"), std::string::npos)
        << v.prompt->text;

    record_one_take(session);
    v = session.view();
    ASSERT_TRUE(v.last_take);
    EXPECT_EQ(v.last_take->status, TakeStatus::Complete);
    // Half a second at 30 fps; a loaded machine (the sanitizers) may deliver far fewer.
    EXPECT_GT(v.last_take->frames, 0);
    EXPECT_EQ(v.last_take->recorder.dropped, 0);
    EXPECT_FALSE(session.handle(SessionEvent::Start));  // not while reviewing
    first_take = v.last_take->take_id;
    first_take_frames = v.last_take->frames;

    ASSERT_TRUE(session.handle(SessionEvent::Retake));
    EXPECT_EQ(session.view().prompt->attempt, 2);
    record_one_take(session);
    const Id second_take = session.view().last_take->take_id;
    EXPECT_NE(first_take, second_take);
    ASSERT_TRUE(session.handle(SessionEvent::Accept));
    v = session.view();
    EXPECT_EQ(v.prompt->cell_id, fx.cells[1]);
    EXPECT_EQ(v.cells_accepted, 1);

    ASSERT_TRUE(session.handle(SessionEvent::Skip));
    EXPECT_EQ(session.view().prompt->cell_id, fx.cells[2]);
    record_one_take(session);
    ASSERT_TRUE(session.handle(SessionEvent::Accept));
    v = session.view();
    EXPECT_EQ(v.state, SessionState::Finished);
    EXPECT_EQ(v.cells_skipped, 1);
  }
  Study study = Study::open(fx.path);
  const auto takes = study.takes_of_cell(fx.cells[0]);
  ASSERT_EQ(takes.size(), 2u);  // the retake did not overwrite the first take
  EXPECT_EQ(study.frame_count(first_take), first_take_frames);  // as many as the review showed
  for (const auto& take : takes) {
    EXPECT_EQ(take.status, TakeStatus::Complete);
    EXPECT_EQ(take.source, TakeSource::Virtual);
    EXPECT_EQ(take.layout, "kinect_v2");
    EXPECT_GT(study.frame_count(take.id), 0);
  }
  EXPECT_EQ(study.plan_cell(fx.cells[0]).status, CellStatus::Accepted);
  EXPECT_EQ(study.plan_cell(fx.cells[1]).status, CellStatus::Pending);
  EXPECT_EQ(study.plan_cell(fx.cells[2]).status, CellStatus::Accepted);
}

TEST(SessionProtocol, ResumesInTheStoredShuffledOrderAfterARestart) {
  StudyFixture fx(4);
  SessionOptions options = quick_options();
  options.order = ConditionOrder::Shuffled;
  options.seed = 42;
  const auto expected = shuffled_cells(fx.cells, 42);
  {
    Session session(fx.path, virtual_kinect(), options);
    session.choose_pairing(fx.pairing);
    EXPECT_FALSE(session.view().resumed);
    EXPECT_EQ(session.view().prompt->cell_id, expected[0]);
    record_one_take(session);
    ASSERT_TRUE(session.handle(SessionEvent::Accept));
    record_one_take(session);  // recorded but not yet reviewed when the "crash" comes
  }
  options.seed = 7;  // a different seed must not reorder a session under way
  Session session(fx.path, virtual_kinect(), options);
  session.choose_pairing(fx.pairing);
  auto v = session.view();
  EXPECT_TRUE(v.resumed);
  EXPECT_EQ(v.cells_accepted, 1);
  ASSERT_EQ(v.state, SessionState::Review);  // the unreviewed take comes back for review
  EXPECT_EQ(v.prompt->cell_id, expected[1]);
  ASSERT_TRUE(session.handle(SessionEvent::Accept));
  EXPECT_EQ(session.view().prompt->cell_id, expected[2]);
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.setting(session_setting_key(fx.pairing, "seed")), "42");
  EXPECT_EQ(study.setting(session_setting_key(fx.pairing, "order")), "shuffled");
}

TEST(SessionProtocol, StartIsRefusedWhileAThirdPersonIsInViewUnlessForced) {
  StudyFixture fx(1);
  Session session(fx.path,
                  virtual_kinect("pairlab-virtual://kinect/0?seed=11&depth=off&intruder_at=0&"
                                 "intruder_frames=100000"),
                  quick_options());
  session.choose_pairing(fx.pairing);
  ASSERT_TRUE(run_until(session, [](const SessionView& v) { return v.live.bodies_in_view == 3; }));
  EXPECT_FALSE(session.handle(SessionEvent::Start));
  EXPECT_NE(session.view().message.find("bodies"), std::string::npos) << session.view().message;
  EXPECT_TRUE(session.handle(SessionEvent::StartAnyway));
  ASSERT_TRUE(
      run_until(session, [](const SessionView& v) { return v.state == SessionState::Review; }));
  const auto v = session.view();
  EXPECT_TRUE(v.last_take->pairs.third_body);
  ASSERT_FALSE(v.last_take->warnings.empty());
}

TEST(SessionProtocol, DisconnectMidTakeInterruptsItAndTheNextTakeRecordsAfterTheDeviceReturns) {
  StudyFixture fx(1);
  SessionOptions options = quick_options();
  options.duration_s = 30.0;  // the disconnect comes first
  // 1 s of frames, then the device is gone for 0.8 s.
  Session session(fx.path,
                  virtual_kinect("pairlab-virtual://kinect/0?seed=12&depth=off&"
                                 "disconnect_after=45&return_after_ms=800"),
                  options);
  session.choose_pairing(fx.pairing);
  record_one_take(session);
  auto v = session.view();
  ASSERT_TRUE(v.last_take);
  EXPECT_EQ(v.last_take->status, TakeStatus::Interrupted);
  EXPECT_NE(v.last_take->note.find("device lost"), std::string::npos) << v.last_take->note;
  const Id interrupted = v.last_take->take_id;
  const int committed = v.last_take->frames;
  EXPECT_GT(committed, 0);
  EXPECT_FALSE(session.handle(SessionEvent::Accept));  // an interrupted take cannot be accepted
  ASSERT_TRUE(session.handle(SessionEvent::Retake));

  // The session goes on: pre-flight turns green again once the device is back.
  session.tick();
  EXPECT_FALSE(ready(session.view()));
  ASSERT_TRUE(run_until(session, ready)) << session.view().preflight.summary();
  ASSERT_TRUE(session.handle(SessionEvent::Start));
  ASSERT_TRUE(run_until(session, [](const SessionView& s) {
    return s.state == SessionState::Recording && s.recorder.committed >= 10;
  }));
  ASSERT_TRUE(session.handle(SessionEvent::Stop));
  v = session.view();
  ASSERT_EQ(v.state, SessionState::Review);
  EXPECT_EQ(v.last_take->status, TakeStatus::Complete);
  EXPECT_EQ(v.live.disconnects, 1);

  Study study = Study::open(fx.path);
  EXPECT_EQ(study.take(interrupted).status, TakeStatus::Interrupted);
  EXPECT_EQ(study.frame_count(interrupted), committed);
  EXPECT_EQ(study.takes_of_cell(fx.cells[0]).size(), 2u);
}

// The device starts out playing RR; the prompts ask for other hands, so the recorded motion
// shows whether the performers were told.
TEST(SessionProtocol, VirtualPerformersActTheCellThePromptAsksFor) {
  StudyFixture fx(0);
  std::vector<Condition> prompted;
  {
    Study study = Study::open(fx.path);
    for (const char* code : {"LR", "LL"}) {
      prompted.push_back(study.condition(HandCombination::from_code(code), Height::Low));
      PlanCell cell;
      cell.pairing_id = fx.pairing;
      cell.condition_id = prompted.back().id;
      cell.repetition = 1;
      cell.position = static_cast<int>(fx.cells.size());
      fx.cells.push_back(study.add_plan_cell(cell));
    }
  }
  SessionOptions options = quick_options();
  options.duration_s = 1.6;  // a take lasts 3.6-4.7 s of device time, 0.9-1.2 s at speed 4
  {
    Session session(fx.path,
                    virtual_kinect("pairlab-virtual://kinect/0?seed=13&depth=off&speed=4&hands=RR"),
                    options);
    session.choose_pairing(fx.pairing);
    for (std::size_t i = 0; i < prompted.size(); ++i) {
      record_one_take(session);
      const auto v = session.view();
      EXPECT_NE(v.live.performing.find("hands=" + prompted[i].hands.code()), std::string::npos)
          << v.live.performing << v.live.perform_error;
      ASSERT_TRUE(session.handle(SessionEvent::Accept)) << v.message;
    }
  }
  Study study = Study::open(fx.path);
  for (std::size_t i = 0; i < prompted.size(); ++i) {
    const auto takes = study.takes_of_cell(fx.cells[i]);
    ASSERT_EQ(takes.size(), 1u);
    const auto suggestion = annotate::suggest(kinect_v2_layout(), study.frames(takes[0].id));
    ASSERT_TRUE(suggestion.hand_a && suggestion.hand_b) << takes[0].key;
    EXPECT_EQ(suggestion.hand_a->hand, prompted[i].hands.a) << takes[0].key;
    EXPECT_EQ(suggestion.hand_b->hand, prompted[i].hands.b) << takes[0].key;
  }
}

TEST(SessionProtocol, ATakeStoppedUnderTheMinimumLengthIsKeptButNotOfferedAsComplete) {
  StudyFixture fx(1);
  SessionOptions options = quick_options();
  options.duration_s = 0.0;     // until Stop
  options.min_take_s = 3600.0;  // any Stop is early, however slow the machine
  Session session(fx.path, virtual_kinect(), options);
  session.choose_pairing(fx.pairing);
  ASSERT_TRUE(run_until(session, ready)) << session.view().preflight.summary();
  ASSERT_TRUE(session.handle(SessionEvent::Start));
  ASSERT_TRUE(run_until(session, [](const SessionView& v) {
    return v.state == SessionState::Recording && v.recorder.committed >= 3;
  }));
  ASSERT_TRUE(session.handle(SessionEvent::Stop));
  const auto v = session.view();
  ASSERT_EQ(v.state, SessionState::Review);
  ASSERT_TRUE(v.last_take);
  EXPECT_EQ(v.last_take->status, TakeStatus::Interrupted);
  EXPECT_NE(v.last_take->note.find("under the minimum take length"), std::string::npos)
      << v.last_take->note;
  EXPECT_EQ(v.last_take->key.rfind("P01-P02-", 0), 0u) << v.last_take->key;
  EXPECT_FALSE(session.handle(SessionEvent::Accept));
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.take(v.last_take->take_id).status, TakeStatus::Interrupted);
  EXPECT_GT(study.frame_count(v.last_take->take_id), 0);  // kept, not thrown away
  EXPECT_EQ(study.plan_cell(fx.cells[0]).status, CellStatus::Pending);
}

TEST(SessionProtocol, UndoSkipBringsTheSkippedCellBackAndForgetsTheSkip) {
  StudyFixture fx(2);
  Session session(fx.path, virtual_kinect(), quick_options());
  session.choose_pairing(fx.pairing);
  EXPECT_FALSE(session.handle(SessionEvent::UndoSkip));  // nothing skipped yet
  ASSERT_TRUE(session.handle(SessionEvent::Skip));
  ASSERT_TRUE(session.handle(SessionEvent::Skip));
  auto v = session.view();
  ASSERT_EQ(v.state, SessionState::Finished);
  EXPECT_EQ(v.cells_skipped, 2);
  ASSERT_TRUE(v.undo_skip_cell);
  EXPECT_EQ(*v.undo_skip_cell, fx.cells[1]);
  ASSERT_TRUE(session.handle(SessionEvent::UndoSkip));
  v = session.view();
  EXPECT_EQ(v.state, SessionState::Preparing);
  EXPECT_EQ(v.prompt->cell_id, fx.cells[1]);
  EXPECT_EQ(v.cells_skipped, 1);
  Study study = Study::open(fx.path);
  EXPECT_EQ(study.setting(session_setting_key(fx.pairing, "skipped")), std::to_string(fx.cells[0]));
}

TEST(SessionProtocol, UndoAcceptPutsTheTakeBackInReviewAndTheCellAsItWas) {
  StudyFixture fx(2);
  Session session(fx.path, virtual_kinect(), quick_options());
  session.choose_pairing(fx.pairing);
  EXPECT_FALSE(session.handle(SessionEvent::UndoAccept));  // nothing accepted yet
  record_one_take(session);
  const auto take = *session.view().last_take;
  ASSERT_EQ(take.status, TakeStatus::Complete);
  ASSERT_TRUE(session.handle(SessionEvent::Accept));
  auto v = session.view();
  ASSERT_EQ(v.state, SessionState::Preparing);
  EXPECT_EQ(v.prompt->cell_id, fx.cells[1]);
  EXPECT_EQ(v.cells_accepted, 1);
  ASSERT_TRUE(v.undo_accept_cell);
  EXPECT_EQ(*v.undo_accept_cell, fx.cells[0]);
  EXPECT_EQ(Study::open(fx.path).plan_cell(fx.cells[0]).status, CellStatus::Accepted);

  ASSERT_TRUE(session.handle(SessionEvent::UndoAccept)) << session.view().message;
  v = session.view();
  EXPECT_EQ(v.state, SessionState::Review);
  EXPECT_EQ(v.prompt->cell_id, fx.cells[0]);
  ASSERT_TRUE(v.last_take);
  EXPECT_EQ(v.last_take->take_id, take.take_id);
  EXPECT_EQ(v.cells_accepted, 0);
  EXPECT_FALSE(v.undo_accept_cell);
  {
    const Study study = Study::open(fx.path);
    EXPECT_EQ(study.plan_cell(fx.cells[0]).status, CellStatus::Recorded);
    EXPECT_EQ(study.setting(session_setting_key(fx.pairing, "review")),
              std::to_string(take.take_id));
  }
  // The take is decided again: a retake this time, and the first take stays in the study.
  ASSERT_TRUE(session.handle(SessionEvent::Retake));
  EXPECT_EQ(session.view().prompt->cell_id, fx.cells[0]);
  EXPECT_EQ(Study::open(fx.path).takes_of_cell(fx.cells[0]).size(), 1u);
}

TEST(SessionProtocol, UnknownPairingIsRefusedNamingIt) {
  StudyFixture fx(1);
  Session session(fx.path, virtual_kinect(), quick_options());
  try {
    session.choose_pairing(999);
    FAIL() << "expected SessionError";
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find("pairing 999"), std::string::npos) << e.what();
  }
  EXPECT_EQ(session.view().state, SessionState::ChoosePairing);
}

TEST(SessionProtocol, ShuffleIsDeterministicForASeed) {
  const std::vector<Id> cells = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(shuffled_cells(cells, 3), shuffled_cells(cells, 3));
  EXPECT_NE(shuffled_cells(cells, 3), shuffled_cells(cells, 4));
  auto sorted = shuffled_cells(cells, 3);
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, cells);
}

TEST(SessionProtocol, EventNamesRoundTripForTheTerminal) {
  for (auto e : {SessionEvent::Start, SessionEvent::StartAnyway, SessionEvent::Stop,
                 SessionEvent::Accept, SessionEvent::Retake, SessionEvent::Skip,
                 SessionEvent::UndoSkip, SessionEvent::UndoAccept}) {
    EXPECT_EQ(session_event_from_name(session_event_name(e)), e);
  }
  EXPECT_FALSE(session_event_from_name("jump"));
}

}  // namespace
}  // namespace pairlab::capture
