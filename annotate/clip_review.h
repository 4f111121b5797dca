// The Clips page's work without the page: one annotator reviewing a study's takes. It holds
// the takes as listed (each annotator's current version, the settlement), the annotator's
// drafts and their lifecycle (started from the annotator's saved version, else the adjudicated
// one, else the suggestion; replaced once saved; started again after a discard or an
// adjudication), the filters of the worklist, what each row shows, and the drafts a crashed
// studio kept in the study, offered back once. It reads and writes nothing itself: the page
// reads rows on a worker (read_clip_rows) and saves through the drafts on another, then hands
// back what the study holds now (set_history), so every rule here is tested without Qt
// (tests/annotate/clip_review_test.cpp) and the page only shows it.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "annotate/draft.h"
#include "annotate/review.h"
#include "dataset/study.h"

namespace pairlab::annotate {

// One take of the list.
struct ClipRow {
  Take take;
  std::string persons;                        // "P01–P02"; "?" when a code is not known
  std::map<std::string, Annotation> current;  // per annotator, latest version
  Settlement settlement = Settlement::None;   // the Grid's and Takes page's rule too
};

// Every take's row, read in one pass (a worker's own connection); `codes` by participant id.
std::vector<ClipRow> read_clip_rows(const Study& study, const std::vector<Take>& takes,
                                    const std::map<Id, std::string>& codes);

// The worklist's filters; empty ones let every take through.
struct ClipFilter {
  std::optional<Id> participant;         // A or B
  std::optional<std::string> hands;      // planned, "RL"
  std::optional<std::string> height;     // "high"
  std::optional<std::string> status;     // review_state_text of the version shown
  std::optional<unsigned> flags;         // any of these bits in the version shown
  std::optional<std::string> annotator;  // has a version of theirs
  bool disagreement_only = false;        // the adjudicator's worklist: not settled yet
  bool show_interrupted = false;         // the worklist is of complete takes
};

// What the list shows of one take, in the page's words.
struct ClipCells {
  std::string key;
  std::string status;  // "-", "undecided", "accepted", "rejected"
  bool unsaved = false;
  std::string settlement;  // "", "!", "="
  std::string flags;
  std::string hands;      // planned; "LL≠BB" when the draft or version shown differs
  std::string annotated;  // contact frame of the version shown, "-" when none
  std::string suggested;  // the stored suggestion's contact frame, "-" when none
  std::string persons;
  std::string height;
};

class ClipReviewWorkspace {
 public:
  explicit ClipReviewWorkspace(std::string annotator = {});

  // The annotator of the drafts ("" until asked).
  const std::string& annotator() const { return me_; }
  // Another annotator: every draft starts again from their saved version and their kept drafts
  // are offered again. The caller has asked to save or discard the unsaved drafts first.
  void switch_annotator(std::string annotator);

  // The rows as read again (and the drafts the study keeps, every annotator's). A draft begun
  // while its take was recorded validates against the take as it is now; edits stay.
  void set_rows(std::vector<ClipRow> rows, std::vector<KeptDraft> kept);
  const std::vector<ClipRow>& rows() const { return rows_; }
  const ClipRow* row(Id take_id) const;
  // The take's versions as a write read them back.
  void set_history(Id take_id, const std::vector<Annotation>& history);

  // Drafts, of the annotator only.
  const AnnotationDraft* draft(Id take_id) const;
  AnnotationDraft* editable_draft(Id take_id);
  // Starts the take's draft if it has none (a take not listed has none).
  void ensure_draft(Id take_id);
  // After a save: the draft as the save left it.
  void replace_draft(Id take_id, AnnotationDraft saved);
  // After a discard or an adjudication: from the version that now speaks for the take.
  void restart_draft(Id take_id);
  // After Discard of every unsaved draft.
  void drop_unsaved();
  bool has_unsaved(Id take_id) const;
  std::vector<Id> unsaved_takes() const;

  // Review state.
  std::optional<Annotation> shown_annotation(const ClipRow& row) const;
  std::string status_text(const ClipRow& row) const;
  std::string hands_text(const ClipRow& row) const;
  ClipCells cells(const ClipRow& row) const;
  // Someone (a person) annotated it, so there is something to adjudicate.
  bool can_adjudicate(Id take_id) const;
  // "annotated BB, planned LL" for the draft's hands unless the adjudicator settled them so.
  std::optional<std::string> hands_warning(Id take_id) const;

  // Filters.
  bool visible(const ClipRow& row, const ClipFilter& filter) const;
  int interrupted_takes() const;
  // Everyone with a version of a listed take (people, the suggestion, the simulator).
  std::set<std::string> annotators() const;

  // The annotator's kept drafts to offer back, once per study and annotator: the takes listed
  // without unsaved edits. Empty when there are none or they were offered already.
  std::vector<KeptDraft> drafts_to_offer();
  // Puts them back as drafts (each one undoable edit), skipping takes edited meanwhile; returns
  // the takes restored.
  std::vector<Id> restore(const std::vector<KeptDraft>& kept);

 private:
  AnnotationDraft fresh_draft(const ClipRow& row) const;

  std::string me_;
  std::vector<ClipRow> rows_;
  std::map<Id, AnnotationDraft> drafts_;
  std::vector<KeptDraft> kept_;
  bool offered_ = false;
};

}  // namespace pairlab::annotate
