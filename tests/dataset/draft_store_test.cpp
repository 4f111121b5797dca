#include <gtest/gtest.h>

#include "backend.h"
#include "dataset/study.h"
#include "fixtures.h"

namespace pairlab {
namespace {

using testing::TempDir;

class KeptDrafts : public ::testing::Test {
 protected:
  void SetUp() override {
    auto [a, b] = testing::add_two_participants(study);
    take_id = study.add_take(testing::sample_take("t1", a, b), testing::sample_frames(60));
    other_take = study.add_take(testing::sample_take("t2", a, b), testing::sample_frames(60));
  }
  KeptDraft draft(Id take, const std::string& who, int contact) {
    KeptDraft d;
    d.annotation.take_id = take;
    d.annotation.annotator = who;
    d.annotation.contact_frame = contact;
    d.annotation.hand_a = Hand::Left;
    d.annotation.hand_b = Hand::Both;
    d.annotation.trim_start = 3;
    d.annotation.flags = kFlagTrackingGlitch | kFlagOther;
    d.annotation.accepted = false;
    d.annotation.note = "it's \"odd\"\nsee frame 12";
    d.base_version = 2;
    return d;
  }
  TempDir dir;
  Study study = Study::create(testing::study_at(dir / "s.pairlab"), {});
  Id take_id = 0;
  Id other_take = 0;
};

TEST_F(KeptDrafts, ADraftComesBackFieldForFieldFromAnotherConnection) {
  study.keep_draft(draft(take_id, "ana/b", 41));
  const auto kept = Study::open(testing::study_at(dir / "s.pairlab")).kept_drafts();
  ASSERT_EQ(kept.size(), 1u);
  const Annotation& a = kept[0].annotation;
  EXPECT_EQ(a.take_id, take_id);
  EXPECT_EQ(a.annotator, "ana/b");
  EXPECT_EQ(a.contact_frame, 41);
  EXPECT_EQ(a.hand_a, Hand::Left);
  EXPECT_EQ(a.hand_b, Hand::Both);
  EXPECT_EQ(a.trim_start, 3);
  EXPECT_EQ(a.trim_end, std::nullopt);
  EXPECT_EQ(a.flags, kFlagTrackingGlitch | kFlagOther);
  EXPECT_EQ(a.accepted, false);
  EXPECT_EQ(a.note, "it's \"odd\"\nsee frame 12");
  EXPECT_EQ(kept[0].base_version, 2);
  EXPECT_FALSE(kept[0].kept_at.empty());
}

TEST_F(KeptDrafts, KeepingAgainReplacesAndDiscardRemovesOnlyThatAnnotatorsDraft) {
  study.keep_draft(draft(take_id, "ana", 41));
  study.keep_draft(draft(take_id, "ana", 44));
  study.keep_draft(draft(take_id, "ben", 30));
  study.keep_draft(draft(other_take, "ana", 12));
  auto ana = study.kept_drafts(std::string("ana"));
  ASSERT_EQ(ana.size(), 2u);
  EXPECT_EQ(ana[0].annotation.take_id, take_id);
  EXPECT_EQ(ana[0].annotation.contact_frame, 44);
  EXPECT_EQ(ana[1].annotation.take_id, other_take);
  study.discard_draft(take_id, "ana");
  ana = study.kept_drafts(std::string("ana"));
  ASSERT_EQ(ana.size(), 1u);
  EXPECT_EQ(ana[0].annotation.take_id, other_take);
  EXPECT_EQ(study.kept_drafts().size(), 2u);  // ben's stays
}

TEST_F(KeptDrafts, ADraftIsNeverASavedVersion) {
  study.keep_draft(draft(take_id, "ana", 41));
  EXPECT_TRUE(study.annotation_history(take_id).empty());
  EXPECT_FALSE(study.current_annotation(take_id, "ana"));
}

TEST_F(KeptDrafts, ADraftOfAMissingTakeOrWithoutAnnotatorIsRefusedAndNothingIsWritten) {
  EXPECT_THROW(study.keep_draft(draft(999, "ana", 41)), StudyError);
  EXPECT_THROW(study.keep_draft(draft(take_id, "", 41)), StudyError);
  EXPECT_TRUE(study.kept_drafts().empty());
}

}  // namespace
}  // namespace pairlab
