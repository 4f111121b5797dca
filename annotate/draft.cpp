#include "annotate/draft.h"

namespace pairlab::annotate {
namespace {

// The fields a draft edits; the rest (confidence, adjudication) are not the annotator's edit.
bool same_edit(const Annotation& a, const Annotation& b) {
  return a.contact_frame == b.contact_frame && a.hand_a == b.hand_a && a.hand_b == b.hand_b &&
         a.trim_start == b.trim_start && a.trim_end == b.trim_end && a.flags == b.flags &&
         a.accepted == b.accepted && a.note == b.note;
}

std::string version_name(int version) {
  return version == 0 ? std::string("no saved version") : "version " + std::to_string(version);
}

}  // namespace

AnnotationDraft::AnnotationDraft(Take take, Annotation base, std::string annotator)
    : take_(std::move(take)) {
  if (base.annotator == annotator && base.take_id == take_.id) base_version_ = base.version;
  base.id = 0;
  base.version = 0;
  base.created_at.clear();
  base.take_id = take_.id;
  base.annotator = std::move(annotator);
  base.adjudicated = false;
  base.confidence = 1.0;
  states_.push_back(std::move(base));
}

std::string AnnotationDraft::undo_text() const {
  if (!can_undo()) return {};
  std::string text;
  for (const auto& c : diff_annotations(states_[at_ - 1], states_[at_])) {
    text += (text.empty() ? "" : "; ") + c.field + " " + (c.before.empty() ? "-" : c.before) +
            " -> " + (c.after.empty() ? "-" : c.after);
  }
  return text;
}

void AnnotationDraft::change(const Annotation& next) {
  if (diff_annotations(states_[at_], next).empty()) return;
  // A new edit drops the redo branch; if the saved state was on it, nothing on the stack
  // equals the file any more.
  if (saved_at_ != kNone && saved_at_ > at_) saved_at_ = kNone;
  states_.resize(at_ + 1);
  states_.push_back(next);
  ++at_;
}

void AnnotationDraft::set_contact(int frame) {
  Annotation next = annotation();
  next.contact_frame = frame;
  change(next);
}

void AnnotationDraft::set_hand_a(Hand hand) {
  Annotation next = annotation();
  next.hand_a = hand;
  change(next);
}

void AnnotationDraft::set_hand_b(Hand hand) {
  Annotation next = annotation();
  next.hand_b = hand;
  change(next);
}

void AnnotationDraft::toggle_flag(QualityFlag flag) {
  Annotation next = annotation();
  next.flags ^= flag;
  change(next);
}

void AnnotationDraft::set_trim_start(int frame) {
  Annotation next = annotation();
  next.trim_start = frame;
  change(next);
}

void AnnotationDraft::set_trim_end(int frame) {
  Annotation next = annotation();
  next.trim_end = frame;
  change(next);
}

void AnnotationDraft::set_accepted(std::optional<bool> accepted) {
  Annotation next = annotation();
  next.accepted = accepted;
  change(next);
}

void AnnotationDraft::set_note(const std::string& note) {
  Annotation next = annotation();
  next.note = note;
  change(next);
}

void AnnotationDraft::undo() {
  if (can_undo()) --at_;
}

void AnnotationDraft::redo() {
  if (can_redo()) ++at_;
}

void AnnotationDraft::refresh_take(const Take& take) {
  if (take.id != take_.id) {
    throw AnnotationError("take " + take.key + " is not the draft's take " + take_.key);
  }
  take_ = take;
}

std::optional<Id> AnnotationDraft::save(Study& study) {
  const Annotation& mine = annotation();
  validate_annotation(take_, mine);
  std::optional<Id> id;
  int saved_version = base_version_;
  // One transaction: a version another process saves after the check waits for this one, so
  // the check cannot go stale before the append.
  study.transaction([&] {
    const auto current = study.current_annotation(take_.id, mine.annotator);
    const int now = current ? current->version : 0;
    if (now != base_version_) {
      throw DraftConflict("take " + take_.key + ": '" + mine.annotator + "' saved " +
                              version_name(now) + (current ? " at " + current->created_at : "") +
                              " after this draft started from " + version_name(base_version_),
                          current);
    }
    if (!current || !same_edit(*current, mine)) {
      id = save_annotation(study, mine);
      saved_version = now + 1;
    }
    study.discard_draft(take_.id, mine.annotator);
  });
  base_version_ = saved_version;
  saved_at_ = at_;
  return id;
}

void AnnotationDraft::rebase(const Annotation& current) {
  base_version_ = current.version;
}

KeptDraft AnnotationDraft::kept() const {
  KeptDraft k;
  k.annotation = annotation();
  k.annotation.take_id = take_.id;
  k.base_version = base_version_;
  return k;
}

void AnnotationDraft::restore(const KeptDraft& kept) {
  Annotation next = annotation();
  const Annotation& a = kept.annotation;
  next.contact_frame = a.contact_frame;
  next.hand_a = a.hand_a;
  next.hand_b = a.hand_b;
  next.trim_start = a.trim_start;
  next.trim_end = a.trim_end;
  next.flags = a.flags;
  next.accepted = a.accepted;
  next.note = a.note;
  change(next);
  // A kept state equal to the saved version is nothing to restore; otherwise the edits still
  // apply to the version they were made on (a newer one is a conflict at save).
  if (dirty()) base_version_ = kept.base_version;
}

}  // namespace pairlab::annotate
