#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

class Annotations : public ::testing::Test {
 protected:
  void SetUp() override {
    auto [a, b] = testing::add_two_participants(study);
    take_id = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(60));
  }
  Annotation by(const std::string& who, int contact) {
    Annotation note;
    note.take_id = take_id;
    note.annotator = who;
    note.contact_frame = contact;
    note.hand_a = Hand::Right;
    note.hand_b = Hand::Left;
    return note;
  }
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  Id take_id = 0;
};

TEST_F(Annotations, HistoryKeepsEveryVersionAndCurrentIsTheLatestPerAnnotator) {
  study.add_annotation(by("ana", 30));
  study.add_annotation(by("ben", 33));
  Annotation revised = by("ana", 31);
  revised.trim_start = 5;
  revised.trim_end = 55;
  revised.accepted = true;
  revised.flags = kFlagOcclusion | kFlagTrackingGlitch;
  revised.note = "fixed after replay";
  study.add_annotation(revised);
  const auto history = study.annotation_history(take_id);
  ASSERT_EQ(history.size(), 3u);
  EXPECT_EQ(history[0].contact_frame, 30);
  EXPECT_EQ(history[0].version, 1);
  EXPECT_EQ(history[2].version, 2);
  const auto ana = study.current_annotation(take_id, "ana");
  ASSERT_TRUE(ana);
  EXPECT_EQ(ana->contact_frame, 31);
  EXPECT_EQ(ana->trim_end, 55);
  EXPECT_EQ(ana->accepted, true);
  EXPECT_EQ(ana->flags, kFlagOcclusion | kFlagTrackingGlitch);
  EXPECT_EQ(ana->note, "fixed after replay");
  EXPECT_EQ(study.current_annotation(take_id, "ben")->contact_frame, 33);
  EXPECT_FALSE(study.current_annotation(take_id, "cleo"));
  EXPECT_EQ(study.annotators(), (std::vector<std::string>{"ana", "ben"}));
}

TEST_F(Annotations, AdjudicatedIsTheLatestMarkedCurrentVersion) {
  EXPECT_FALSE(study.adjudicated_annotation(take_id));
  study.add_annotation(by("ana", 30));
  Annotation decided = by("ben", 32);
  decided.adjudicated = true;
  study.add_annotation(decided);
  EXPECT_EQ(study.adjudicated_annotation(take_id)->contact_frame, 32);
  study.add_annotation(by("ben", 34));  // ben revises without the mark: withdrawn
  EXPECT_FALSE(study.adjudicated_annotation(take_id));
}

TEST_F(Annotations, SimulatorNameIsReservedForGroundTruth) {
  EXPECT_THROW(study.add_annotation(by(kSimulatorAnnotator, 30)), StudyError);
  study.add_annotation(by(kSimulatorAnnotator, 30), /*allow_reserved=*/true);
  EXPECT_EQ(study.current_annotation(take_id, kSimulatorAnnotator)->contact_frame, 30);
}

TEST_F(Annotations, ContactBeyondTheTakeOrReversedTrimIsRefused) {
  EXPECT_THROW(study.add_annotation(by("ana", 60)), StudyError);
  Annotation reversed = by("ana", 10);
  reversed.trim_start = 20;
  reversed.trim_end = 10;
  EXPECT_THROW(study.add_annotation(reversed), StudyError);
  EXPECT_TRUE(study.annotation_history(take_id).empty());
}

}  // namespace
}  // namespace pairlab
