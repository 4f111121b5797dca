#include "annotate/draft.h"

#include "annotate/records.h"

namespace pairlab::annotate {

AnnotationDraft::AnnotationDraft(Take take, Annotation base, std::string annotator)
    : take_(std::move(take)) {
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

Id AnnotationDraft::save(Study& study) {
  const Id id = save_annotation(study, annotation());
  saved_at_ = at_;
  return id;
}

}  // namespace pairlab::annotate
