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

}  // namespace
}  // namespace pairlab::annotate
