// An annotator's edits of one take before they are saved: every change goes on an undo stack,
// undo and redo move along it, and save() writes the result as one new version (validated
// like every save). The studio's Clips page drives it; it has no Qt so tests can too.
#pragma once

#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::annotate {

class AnnotationDraft {
 public:
  // Starts from `base` (the annotator's current version, or the suggestion, or empty).
  AnnotationDraft(Take take, Annotation base, std::string annotator);

  const Annotation& annotation() const { return states_[at_]; }
  const Take& take() const { return take_; }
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

  // Validates and appends a new version; on error nothing is written and the draft stays
  // dirty. Returns the stored row id.
  Id save(Study& study);

 private:
  void change(const Annotation& next);
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  Take take_;
  std::vector<Annotation> states_;
  std::size_t at_ = 0;
  std::size_t saved_at_ = 0;
};

}  // namespace pairlab::annotate
