// An annotator's edits of one take before they are saved: every change goes on an undo stack,
// undo and redo move along it, and save() writes the result as one new version (validated
// like every save). The studio's Clips page drives it; it has no Qt so tests can too.
//
// A draft remembers which of the annotator's saved versions it started from. save() refuses
// with DraftConflict when the annotator has saved another version since (another studio,
// `pairlab annotate set`), so nobody's newer version is superseded without being seen; the
// caller shows it and either rebases the draft onto it or takes it. kept() / restore() carry
// the unsaved state through the study file (Study::keep_draft) across a crash.
#pragma once

#include <string>
#include <vector>

#include "annotate/records.h"
#include "dataset/study.h"

namespace pairlab::annotate {

// The annotator's current version is not the one the draft started from.
class DraftConflict : public AnnotationError {
 public:
  DraftConflict(const std::string& message, std::optional<Annotation> current)
      : AnnotationError(message), current_(std::move(current)) {}
  // The version saved in between (empty if the annotator's versions are gone, which the
  // append-only store does not allow for recorded takes).
  const std::optional<Annotation>& current() const { return current_; }

 private:
  std::optional<Annotation> current_;
};

class AnnotationDraft {
 public:
  // Starts from `base`: the annotator's current version (then the draft remembers its
  // version), or the suggestion, or empty (then it starts from "no version yet").
  AnnotationDraft(Take take, Annotation base, std::string annotator);

  const Annotation& annotation() const { return states_[at_]; }
  const Take& take() const { return take_; }
  // The take as the study has it now (a take listed while it was recorded has its frames
  // since); the edits stay. Throws AnnotationError for another take.
  void refresh_take(const Take& take);
  bool dirty() const { return at_ != saved_at_; }
  bool can_undo() const { return at_ > 0; }
  bool can_redo() const { return at_ + 1 < states_.size(); }
  // What undo would revert, e.g. "contact frame 41 -> 44"; empty when nothing.
  std::string undo_text() const;

  void set_contact(int frame);
  void set_hand_a(Hand hand);
  void set_hand_b(Hand hand);
  void toggle_flag(QualityFlag flag);
  void set_trim_start(int frame);
  void set_trim_end(int frame);
  void set_accepted(std::optional<bool> accepted);
  void set_note(const std::string& note);
  void undo();
  void redo();

  // The annotator's saved version the edits apply to; 0 when there was none.
  int base_version() const { return base_version_; }

  // In one transaction: checks that the annotator's current version is still base_version()
  // (else DraftConflict), appends the draft as a new version unless it equals that version in
  // every field a draft edits, and discards the draft kept in the study. Refused drafts
  // (invalid, conflict) stay dirty and write nothing. Returns the new row id, or nothing when
  // no new version was needed.
  std::optional<Id> save(Study& study);
  // After a conflict the user chose to keep these edits on top of `current` (shown to them):
  // the next save appends after it.
  void rebase(const Annotation& current);

  // The unsaved state as the study keeps it; restore() puts such a state back as one edit
  // (undoable, dirty) and takes over the version it started from.
  KeptDraft kept() const;
  void restore(const KeptDraft& kept);

 private:
  void change(const Annotation& next);
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  Take take_;
  int base_version_ = 0;
  std::vector<Annotation> states_;
  std::size_t at_ = 0;
  std::size_t saved_at_ = 0;
};

}  // namespace pairlab::annotate
