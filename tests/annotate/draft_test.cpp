#include "annotate/draft.h"

#include <gtest/gtest.h>

#include "annotate/records.h"
#include "tests/annotate/study_fixture.h"

namespace pairlab::annotate {
namespace {

using DraftTest = testing::StudyTest;

TEST_F(DraftTest, EditsUndoRedoAndOneSaveMakesOneVersion) {
  const Id id = add_take("T1");
  AnnotationDraft draft(study().take(id), Annotation{}, "alice");
  EXPECT_FALSE(draft.dirty());
  draft.set_contact(40);
  draft.set_hand_a(Hand::Left);
  draft.set_contact(44);
  EXPECT_EQ(draft.undo_text(), "contact_frame 40 -> 44");
  draft.undo();
  EXPECT_EQ(draft.annotation().contact_frame, 40);
  draft.redo();
  EXPECT_EQ(draft.annotation().contact_frame, 44);
  draft.undo();
  draft.toggle_flag(kFlagOcclusion);  // a new edit drops the redo
  EXPECT_FALSE(draft.can_redo());
  EXPECT_TRUE(draft.dirty());
  draft.save(study());
  EXPECT_FALSE(draft.dirty());
  const auto history = study().annotation_history(id);
  ASSERT_EQ(history.size(), 1u);
  EXPECT_EQ(history[0].contact_frame, 40);
  EXPECT_EQ(history[0].hand_a, Hand::Left);
  EXPECT_EQ(history[0].flags, kFlagOcclusion);
  draft.undo();
  EXPECT_TRUE(draft.dirty());
}

TEST_F(DraftTest, AnInvalidDraftIsNotSavedAndStaysDirty) {
  const Id id = add_take("T1");
  AnnotationDraft draft(study().take(id), Annotation{}, "alice");
  draft.set_trim_start(50);
  draft.set_trim_end(10);
  EXPECT_THROW(draft.save(study()), AnnotationError);
  EXPECT_TRUE(draft.dirty());
  EXPECT_TRUE(study().annotation_history(id).empty());
}

TEST_F(DraftTest, ADraftOfATakeListedWhileRecordingSavesOnceTheTakeIsRefreshed) {
  Take recording;
  recording.key = "T1";
  recording.participant_a = a_;
  recording.participant_b = b_;
  recording.source = TakeSource::Virtual;
  recording.status = TakeStatus::Recording;
  const Id id = study().begin_take(recording);
  AnnotationDraft draft(study().take(id), Annotation{}, "alice");  // no frames yet
  study().append_frames(id, testing::make_fist_bump({}));
  study().set_take_status(id, TakeStatus::Complete);
  draft.set_contact(10);
  EXPECT_THROW(draft.save(study()), AnnotationError);  // as listed: frames 0..-1
  draft.refresh_take(study().take(id));
  EXPECT_TRUE(draft.dirty());  // the edit stays
  draft.save(study());
  ASSERT_EQ(study().annotation_history(id).size(), 1u);
  EXPECT_EQ(study().annotation_history(id)[0].contact_frame, 10);
  EXPECT_THROW(draft.refresh_take(study().take(add_take("T2"))), AnnotationError);
}

TEST_F(DraftTest, ADraftFromTheSavedVersionSavedUnchangedStoresNothing) {
  const Id id = add_take("T1");
  Annotation mine;
  mine.take_id = id;
  mine.annotator = "alice";
  mine.contact_frame = 41;
  mine.hand_a = Hand::Left;
  mine.flags = kFlagTrackingGlitch;
  mine.accepted = true;
  save_annotation(study(), mine);
  AnnotationDraft draft(study().take(id), *study().current_annotation(id, "alice"), "alice");
  EXPECT_EQ(draft.base_version(), 1);
  draft.set_contact(44);
  draft.set_contact(41);  // back by hand, not by undo: dirty, yet equal to version 1
  EXPECT_TRUE(draft.dirty());
  EXPECT_FALSE(draft.save(study()));
  EXPECT_FALSE(draft.dirty());
  EXPECT_EQ(study().annotation_history(id).size(), 1u);
}

TEST_F(DraftTest, AVersionSavedElsewhereAfterTheDraftStartedIsAConflictAndNothingIsWritten) {
  const Id id = add_take("T1");
  AnnotationDraft draft(study().take(id), Annotation{}, "alice");
  draft.set_contact(40);
  draft.save(study());
  draft.set_contact(42);
  // `pairlab annotate set` by the same annotator meanwhile.
  Study other = Study::open(study_path());
  Annotation theirs = *other.current_annotation(id, "alice");
  theirs.contact_frame = 47;
  save_annotation(other, theirs);
  try {
    draft.save(study());
    FAIL() << "saved over version 2";
  } catch (const DraftConflict& e) {
    ASSERT_TRUE(e.current());
    EXPECT_EQ(e.current()->version, 2);
    EXPECT_EQ(e.current()->contact_frame, 47);
    EXPECT_NE(std::string(e.what()).find("saved version 2"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(draft.dirty());
  EXPECT_EQ(study().annotation_history(id).size(), 2u);
  // The user saw it and keeps theirs after it.
  draft.rebase(*study().current_annotation(id, "alice"));
  ASSERT_TRUE(draft.save(study()));
  const auto now = study().current_annotation(id, "alice");
  EXPECT_EQ(now->version, 3);
  EXPECT_EQ(now->contact_frame, 42);
  EXPECT_EQ(draft.base_version(), 3);
}

TEST_F(DraftTest, AKeptDraftRestoresAsOneUndoableEditAndSavingDiscardsIt) {
  const Id id = add_take("T1");
  AnnotationDraft first(study().take(id), Annotation{}, "alice");
  first.set_contact(40);
  first.set_hand_b(Hand::Both);
  first.toggle_flag(kFlagOcclusion);
  study().keep_draft(first.kept());

  const auto kept = study().kept_drafts(std::string("alice"));
  ASSERT_EQ(kept.size(), 1u);
  AnnotationDraft again(study().take(id), Annotation{}, "alice");
  again.restore(kept[0]);
  EXPECT_TRUE(again.dirty());
  EXPECT_EQ(again.annotation().contact_frame, 40);
  EXPECT_EQ(again.annotation().hand_b, Hand::Both);
  EXPECT_EQ(again.annotation().flags, kFlagOcclusion);
  again.undo();
  EXPECT_EQ(again.annotation().contact_frame, std::nullopt);
  again.redo();
  again.save(study());
  EXPECT_TRUE(study().kept_drafts().empty());
  EXPECT_EQ(study().current_annotation(id, "alice")->contact_frame, 40);
}

}  // namespace
}  // namespace pairlab::annotate
