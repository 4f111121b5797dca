// Two connections (studio and CLI, or recorder thread and studio) writing one study at once.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <future>
#include <thread>
#include <tuple>

#include "backend.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

TEST(StudyConcurrency, TwoConnectionsAnnotatingAtOnceNeverSeeDatabaseLocked) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Id take_id = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    auto [a, b] = testing::add_two_participants(study);
    take_id = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(50));
  }
  constexpr int kEach = 60;
  std::vector<std::string> errors(2);
  const auto annotate = [&](int worker) {
    try {
      Study study = Study::open(testing::study_at(path));
      for (int i = 0; i < kEach; ++i) {
        Annotation note;
        note.take_id = take_id;
        note.annotator = worker == 0 ? "ana" : "ben";
        note.contact_frame = i % 50;
        study.add_annotation(note);
        (void)study.current_annotation(take_id, note.annotator);  // reads interleave writes
      }
    } catch (const std::exception& e) {
      errors[worker] = e.what();
    }
  };
  std::thread first(annotate, 0);
  std::thread second(annotate, 1);
  first.join();
  second.join();
  EXPECT_EQ(errors[0], "");
  EXPECT_EQ(errors[1], "");
  Study study = Study::open(testing::study_at(path));
  EXPECT_EQ(study.annotation_history(take_id).size(), 2u * kEach);
  EXPECT_EQ(study.current_annotation(take_id, "ben")->version, kEach);
}

TEST(StudyConcurrency, TwoProcessesWritingTakesAtOnceBothSucceed) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Id a = 0;
  Id b = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    std::tie(a, b) = testing::add_two_participants(study);
  }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  const auto write_takes = [&](const std::string& prefix) {
    Study study = Study::open(testing::study_at(path));
    for (int i = 0; i < 20; ++i) {
      study.add_take(testing::sample_take(prefix + std::to_string(i), a, b),
                     testing::sample_frames(30));
    }
  };
  if (child == 0) {
    int code = 0;
    try {
      write_takes("child-");
    } catch (...) {
      code = 1;
    }
    ::_exit(code);
  }
  EXPECT_NO_THROW(write_takes("parent-"));
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(Study::open(testing::study_at(path)).takes().size(), 40u);
}

TEST(StudyConcurrency, OpeningAndReadingDoNotWaitForAnotherConnectionsWrite) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  {
    Study study = Study::create(testing::study_at(path), {});
    testing::add_two_participants(study);
  }
  std::promise<void> holding;
  std::promise<void> release;
  std::thread writer([&] {
    Study study = Study::open(testing::study_at(path));
    study.transaction([&] {
      Participant p;
      p.code = "P03";
      study.add_participant(p);
      holding.set_value();
      release.get_future().wait();  // keeps the write lock until the reader is done
    });
  });
  holding.get_future().wait();
  std::string error;
  std::size_t seen = 0;
  try {
    Study reader =
        Study::open(testing::study_at(path));  // would need the lock if opening wrote anything
    seen = reader.participants().size();
  } catch (const std::exception& e) {
    error = e.what();
  }
  release.set_value();
  writer.join();
  EXPECT_EQ(error, "");
  EXPECT_EQ(seen, 2u);  // the uncommitted participant is not visible
  EXPECT_EQ(Study::open(testing::study_at(path)).participants().size(), 3u);
}

TEST(StaleRecordings, TakeOfALiveConnectionIsKeptAndOfAClosedOneIsInterrupted) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Study studio = Study::create(testing::study_at(path), {});
  auto [a, b] = testing::add_two_participants(studio);
  Id live = 0;
  Id closed = 0;
  Study recorder = Study::open(testing::study_at(path));
  live = recorder.begin_take(testing::sample_take("live", a, b));
  {
    Study crashed = Study::open(testing::study_at(path));
    closed = crashed.begin_take(testing::sample_take("closed", a, b));
  }
  EXPECT_EQ(studio.mark_stale_recordings_interrupted(), std::vector<Id>{closed});
  EXPECT_EQ(studio.take(live).status, TakeStatus::Recording);
  EXPECT_EQ(studio.take(closed).status, TakeStatus::Interrupted);
  recorder.append_frames(live, testing::sample_frames(5));
}

TEST(StaleRecordings, TakeOfADeadProcessIsInterrupted) {
  TempDir dir;
  const auto path = dir / "s.pairlab";
  Id a = 0;
  Id b = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    std::tie(a, b) = testing::add_two_participants(study);
  }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int code = 0;
    try {
      Study study = Study::open(testing::study_at(path));
      const Id take_id = study.begin_take(testing::sample_take("dies", a, b));
      study.append_frames(take_id, testing::sample_frames(10));
    } catch (...) {
      code = 1;
    }
    ::_exit(code);  // the recorder "crashes": the take stays `recording`
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  Study study = Study::open(testing::study_at(path));
  const Take dead = *study.find_take("dies");
  // Every reader sees it interrupted at once; marking then stores what they see.
  EXPECT_EQ(dead.status, TakeStatus::Interrupted);
  EXPECT_EQ(study.mark_stale_recordings_interrupted(), std::vector<Id>{dead.id});
  EXPECT_EQ(study.take(dead.id).status, TakeStatus::Interrupted);
  EXPECT_EQ(study.frame_count(dead.id), 10);
}

}  // namespace
}  // namespace pairlab

namespace pairlab {
namespace {

// The studio's watch (app/studio/study_watcher.h) reads what a second station wrote from the
// parts of the summary that changed; frames appended to a take being recorded change none.
TEST(StudyConcurrency, ChangeSummaryNamesWhatAnotherConnectionChanged) {
  testing::TempDir dir;
  const auto path = dir / "s.pairlab";
  Id a = 0;
  Id b = 0;
  {
    Study study = Study::create(testing::study_at(path), {});
    std::tie(a, b) = testing::add_two_participants(study);
  }
  const Study window = Study::open(testing::study_at(path), StudyAccess::ReadOnly);
  Study station = Study::open(testing::study_at(path));
  Study::ChangeSummary seen = window.change_summary();
  EXPECT_EQ(window.change_summary(), seen);

  const Id take = station.begin_take(testing::sample_take("t1", a, b));
  Study::ChangeSummary now = window.change_summary();
  EXPECT_NE(now.takes, seen.takes);
  EXPECT_EQ(now.participants, seen.participants);
  EXPECT_EQ(now.annotations, seen.annotations);
  seen = now;

  station.append_frames(take, testing::sample_frames(30));
  EXPECT_EQ(window.change_summary(), seen) << "frames alone do not make the window read again";
  station.set_take_status(take, TakeStatus::Complete);
  now = window.change_summary();
  EXPECT_NE(now.takes, seen.takes);
  seen = now;

  Participant p = station.participant(a);
  p.height_m += 0.05;  // an edit, not a new row
  station.update_participant(p);
  now = window.change_summary();
  EXPECT_NE(now.participants, seen.participants);
  EXPECT_EQ(now.takes, seen.takes);
  seen = now;

  Annotation note;
  note.take_id = take;
  note.annotator = "ana";
  note.contact_frame = 12;
  station.add_annotation(note);
  now = window.change_summary();
  EXPECT_NE(now.annotations, seen.annotations);
  EXPECT_EQ(now.training, seen.training);
}

}  // namespace
}  // namespace pairlab
