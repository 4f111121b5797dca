#include "annotate/clip_review.h"

#include <gtest/gtest.h>

#include "annotate/records.h"
#include "tests/annotate/study_fixture.h"

namespace pairlab::annotate {
namespace {

// A filter with only what `change` sets.
template <typename Change>
ClipFilter with(Change change) {
  ClipFilter filter;
  change(filter);
  return filter;
}

class ClipReviewTest : public testing::StudyTest {
 protected:
  static testing::FistBump planned(Hand a, Hand b) {
    testing::FistBump spec;
    spec.hand_a = a;
    spec.hand_b = b;
    return spec;
  }
  Annotation version(Id take, const std::string& who, int contact, Hand a = Hand::Right,
                     Hand b = Hand::Right) {
    Annotation v;
    v.take_id = take;
    v.annotator = who;
    v.contact_frame = contact;
    v.hand_a = a;
    v.hand_b = b;
    return v;
  }
  void save(Annotation v, bool reserved = false) {
    save_annotation(study(), std::move(v), reserved);
  }
  std::vector<ClipRow> rows() {
    return read_clip_rows(study(), study().takes(), {{a_, "P01"}, {b_, "P02"}});
  }
  // The workspace as the page has it after reading the rows.
  ClipReviewWorkspace workspace(const std::string& me) {
    ClipReviewWorkspace w(me);
    w.set_rows(rows(), study().kept_drafts());
    return w;
  }
};

TEST_F(ClipReviewTest, ADraftStartsFromMyVersionElseTheAdjudicatedOneElseTheSuggestion) {
  const Id fresh = add_take("T1");
  const Id mine = add_take("T2");
  const Id settled = add_take("T3");
  save(version(fresh, kSuggestionAnnotator, 44, Hand::Left, Hand::Left), true);
  save(version(mine, kSuggestionAnnotator, 44), true);
  save(version(mine, "ana", 40));
  save(version(settled, "ana", 40));
  save(version(settled, "bob", 50));
  adjudicate(study(), *current_annotation(study(), settled, "bob"), "carol");

  ClipReviewWorkspace w = workspace("ana");
  for (Id take : {fresh, mine, settled}) w.ensure_draft(take);
  // The suggestion's frame and hands, as no version of ana's.
  EXPECT_EQ(w.draft(fresh)->annotation().contact_frame, 44);
  EXPECT_EQ(w.draft(fresh)->annotation().hand_a, Hand::Left);
  EXPECT_EQ(w.draft(fresh)->base_version(), 0);
  EXPECT_EQ(w.draft(mine)->annotation().contact_frame, 40);
  EXPECT_EQ(w.draft(mine)->base_version(), 1);
  // Adjudicated after ana's version: its values, saved as ana's next version.
  EXPECT_EQ(w.draft(settled)->annotation().contact_frame, 50);
  EXPECT_EQ(w.draft(settled)->base_version(), 1);
  for (Id take : {fresh, mine, settled}) EXPECT_FALSE(w.has_unsaved(take));
  EXPECT_TRUE(w.unsaved_takes().empty());
  // A take not listed has no draft.
  w.ensure_draft(9999);
  EXPECT_EQ(w.draft(9999), nullptr);
}

TEST_F(ClipReviewTest, TheListShowsTheVersionThatSpeaksAndMarksUnsavedEditsAndOtherHands) {
  const Id take = add_take("T1", planned(Hand::Left, Hand::Left));
  save(version(take, kSuggestionAnnotator, 44, Hand::Left, Hand::Left), true);
  ClipReviewWorkspace w = workspace("ana");
  ClipCells c = w.cells(*w.row(take));
  EXPECT_EQ(c.key, "T1");
  EXPECT_EQ(c.status, "-");
  EXPECT_EQ(c.annotated, "-");
  EXPECT_EQ(c.suggested, "44");
  EXPECT_EQ(c.hands, "LL");
  EXPECT_EQ(c.persons, "P01\u2013P02");
  EXPECT_FALSE(c.unsaved);

  w.ensure_draft(take);
  w.editable_draft(take)->set_hand_a(Hand::Both);
  w.editable_draft(take)->set_hand_b(Hand::Both);
  c = w.cells(*w.row(take));
  EXPECT_TRUE(c.unsaved);
  EXPECT_EQ(c.hands, "LL\u2260BB");  // the draft's hands, before they are saved
  EXPECT_EQ(w.hands_warning(take),
            hands_differ_from_plan(w.row(take)->take, w.draft(take)->annotation()));
  EXPECT_TRUE(w.hands_warning(take));
  EXPECT_EQ(w.unsaved_takes(), std::vector<Id>{take});

  // Saved (as the page's worker does, on a copy), then the versions read back.
  AnnotationDraft saved = *w.draft(take);
  saved.set_accepted(true);
  saved.toggle_flag(kFlagOcclusion);
  saved.save(study());
  w.replace_draft(take, saved);
  w.set_history(take, study().annotation_history(take));
  c = w.cells(*w.row(take));
  EXPECT_FALSE(c.unsaved);
  EXPECT_EQ(c.status, "accepted");
  EXPECT_EQ(c.annotated, "44");
  EXPECT_EQ(c.flags, "occlusion");
  EXPECT_TRUE(w.can_adjudicate(take));
}

TEST_F(ClipReviewTest, TheWorklistFiltersAndLeavesInterruptedTakesOutUnlessAsked) {
  const Id ll = add_take("T1", planned(Hand::Left, Hand::Left));
  const Id rr = add_take("T2");
  const Id cut = add_take("T3");
  study().set_take_status(cut, TakeStatus::Interrupted);
  save(version(ll, "ana", 40, Hand::Left, Hand::Left));
  save(version(ll, "bob", 60, Hand::Right, Hand::Right));  // far apart: a disagreement
  Annotation flagged = version(rr, "bob", 45);
  flagged.flags = kFlagTrackingGlitch;
  flagged.accepted = false;
  save(flagged);

  const ClipReviewWorkspace w = workspace("ana");
  auto shown = [&](const ClipFilter& f = {}) {
    std::vector<std::string> keys;
    for (const ClipRow& r : w.rows())
      if (w.visible(r, f)) keys.push_back(r.take.key);
    return keys;
  };
  using Keys = std::vector<std::string>;
  EXPECT_EQ(shown({}), (Keys{"T1", "T2"}));
  EXPECT_EQ(w.interrupted_takes(), 1);
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.show_interrupted = true; })),
            (Keys{"T1", "T2", "T3"}));
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.hands = "LL"; })), Keys{"T1"});
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.status = "rejected"; })), Keys{"T2"});
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.status = "-"; })), Keys{});
  EXPECT_EQ(shown(with([](ClipFilter& f) {
              f.status = "-";
              f.show_interrupted = true;
            })),
            Keys{"T3"});
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.flags = ~0u; })), Keys{"T2"});
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.flags = kFlagOcclusion; })), Keys{});
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.annotator = "ana"; })), Keys{"T1"});
  EXPECT_EQ(shown(with([this](ClipFilter& f) { f.participant = a_; })), (Keys{"T1", "T2"}));
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.participant = 9999; })), Keys{});
  EXPECT_EQ(shown(with([](ClipFilter& f) { f.disagreement_only = true; })), Keys{"T1"});
  EXPECT_EQ(w.cells(*w.row(ll)).settlement, "!");
  EXPECT_EQ(w.annotators(), (std::set<std::string>{"ana", "bob"}));
  // The status shown is ana's own version where she has one.
  EXPECT_EQ(w.status_text(*w.row(ll)), "undecided");
}

TEST_F(ClipReviewTest, AnAdjudicationSettlesTheWorklistAndTheHandsWarning) {
  const Id take = add_take("T1", planned(Hand::Left, Hand::Left));
  save(version(take, "ana", 40, Hand::Left, Hand::Left));
  save(version(take, "bob", 60, Hand::Both, Hand::Both));
  ClipReviewWorkspace w = workspace("carol");
  EXPECT_TRUE(w.visible(*w.row(take), with([](ClipFilter& f) { f.disagreement_only = true; })));
  adjudicate(study(), *current_annotation(study(), take, "bob"), "carol");
  w.set_history(take, study().annotation_history(take));
  w.restart_draft(take);
  EXPECT_FALSE(w.visible(*w.row(take), with([](ClipFilter& f) { f.disagreement_only = true; })));
  EXPECT_EQ(w.cells(*w.row(take)).settlement, "=");
  // The adjudicator decided BB on a take planned LL: nothing left to warn about.
  EXPECT_EQ(w.draft(take)->annotation().hand_a, Hand::Both);
  EXPECT_FALSE(w.hands_warning(take));
  EXPECT_EQ(w.cells(*w.row(take)).hands, "LL\u2260BB");
}

TEST_F(ClipReviewTest, KeptDraftsAreOfferedOnceAndNotOverAnEditMadeMeanwhile) {
  const Id first = add_take("T1");
  const Id second = add_take("T2");
  const Id bobs = add_take("T3");
  for (auto [take, who] : {std::pair{first, "ana"}, {second, "ana"}, {bobs, "bob"}}) {
    AnnotationDraft d(study().take(take), Annotation{}, who);
    d.set_contact(30);
    study().keep_draft(d.kept());
  }
  ClipReviewWorkspace w = workspace("ana");
  w.ensure_draft(second);
  w.editable_draft(second)->set_contact(33);  // edited before the question was asked
  const std::vector<KeptDraft> offered = w.drafts_to_offer();
  ASSERT_EQ(offered.size(), 1u);  // not bob's, not the one edited
  EXPECT_EQ(offered[0].annotation.take_id, first);
  EXPECT_TRUE(w.drafts_to_offer().empty());  // once

  EXPECT_EQ(w.restore(offered), std::vector<Id>{first});
  EXPECT_TRUE(w.has_unsaved(first));
  EXPECT_EQ(w.draft(first)->annotation().contact_frame, 30);
  EXPECT_TRUE(w.draft(first)->can_undo());
  EXPECT_EQ(w.draft(second)->annotation().contact_frame, 33);

  // Discard: the unsaved drafts go; another annotator is offered theirs.
  w.drop_unsaved();
  EXPECT_TRUE(w.unsaved_takes().empty());
  w.switch_annotator("bob");
  EXPECT_EQ(w.draft(first), nullptr);
  const std::vector<KeptDraft> bob = w.drafts_to_offer();
  ASSERT_EQ(bob.size(), 1u);
  EXPECT_EQ(bob[0].annotation.take_id, bobs);
}

TEST_F(ClipReviewTest, WithoutANameNothingIsOfferedAndDraftsStartFromTheSuggestion) {
  const Id take = add_take("T1");
  save(version(take, "ana", 40));
  AnnotationDraft d(study().take(take), *current_annotation(study(), take, "ana"), "ana");
  d.set_contact(41);
  study().keep_draft(d.kept());
  ClipReviewWorkspace w = workspace("");
  EXPECT_TRUE(w.drafts_to_offer().empty());
  w.ensure_draft(take);
  EXPECT_EQ(w.draft(take)->base_version(), 0);
  EXPECT_EQ(w.draft(take)->annotation().contact_frame, std::nullopt);
  w.switch_annotator("ana");
  EXPECT_EQ(w.drafts_to_offer().size(), 1u);
}

}  // namespace
}  // namespace pairlab::annotate
