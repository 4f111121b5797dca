// Annotation records over the study's append-only annotation store: validation, saving a new
// version, adjudication, and the history view (who changed what, version by version).
// Frame numbers are the take's original Frame::index values; hands and persons are those of
// the original recording (cleaned_view() maps them through person swaps and mirrors).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dataset/study.h"
#include "dataset/types.h"

namespace pairlab::annotate {

class AnnotationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "L" "R" "B" -> Hand; throws AnnotationError naming the code and the field.
Hand parse_hand(const std::string& code, const std::string& field);
// Two letters, A's hand then B's: "RL", "BB", "LB" ...
std::pair<Hand, Hand> parse_hands(const std::string& code);
// "12:140" -> {12, 140}
std::pair<int, int> parse_trim(const std::string& text);
// Comma-separated flag names: glitch, occlusion, swapped, incomplete, other.
unsigned parse_flags(const std::string& text);
std::string flags_text(unsigned flags);  // the same names, comma-separated; "" for none

// Throws AnnotationError naming the take (by key) and the field when the annotation does not
// fit the take: contact frame or trim outside the take's frames [0, frame_count-1], trim end
// before start, contact outside the trim, unknown flag bits, empty annotator name, a
// confidence outside [0, 1].
void validate_annotation(const Take& take, const Annotation& annotation);

// Validates, then appends a new version for (take, annotator). The store assigns version and
// time. Reserved annotator names ("simulator", "suggested") are refused unless allow_reserved.
// Nothing is written when validation fails.
Id save_annotation(Study& study, Annotation annotation, bool allow_reserved = false);

// The latest version by `annotator`, if any.
std::optional<Annotation> current_annotation(const Study& study, Id take_id,
                                             const std::string& annotator);

// Saves `chosen` as a new adjudicated version under `adjudicator` (the person deciding); the
// version training uses. The chosen annotation's own row stays as it was.
Id adjudicate(Study& study, Annotation chosen, const std::string& adjudicator);

struct FieldChange {
  std::string field;   // contact_frame hand_a hand_b trim_start trim_end flags accepted note ...
  std::string before;  // "" when the field was not set
  std::string after;
};

struct HistoryEntry {
  Annotation version;
  // Against the same annotator's previous version; against nothing for a first version.
  std::vector<FieldChange> changes;
};

// Every version of a take's annotations, oldest first, with its changes.
std::vector<HistoryEntry> annotation_history_view(const Study& study, Id take_id);
std::vector<FieldChange> diff_annotations(const std::optional<Annotation>& before,
                                          const Annotation& after);
// One line per version: "2026-12-13T04:00:00Z  alice v2: contact_frame 41 -> 43; hand_b R -> L"
std::string history_text(const std::vector<HistoryEntry>& history);

}  // namespace pairlab::annotate
