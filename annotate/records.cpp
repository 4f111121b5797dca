#include "annotate/records.h"

#include <cstdio>
#include <limits>
#include <sstream>
#include <string_view>

#include "dataset/names.h"
#include "dataset/number_text.h"

namespace pairlab::annotate {
namespace {

struct FlagName {
  unsigned bit;
  const char* name;
};
constexpr FlagName kFlagNames[] = {{kFlagTrackingGlitch, "glitch"},
                                   {kFlagOcclusion, "occlusion"},
                                   {kFlagPersonsSwapped, "swapped"},
                                   {kFlagIncomplete, "incomplete"},
                                   {kFlagOther, "other"}};
constexpr unsigned kAllFlags =
    kFlagTrackingGlitch | kFlagOcclusion | kFlagPersonsSwapped | kFlagIncomplete | kFlagOther;

std::string text(const std::optional<int>& v) {
  return v ? std::to_string(*v) : "";
}
std::string text(const std::optional<Hand>& v) {
  return v ? std::string(1, hand_code(*v)) : "";
}
std::string text(const std::optional<bool>& v) {
  return v ? (*v ? "accepted" : "rejected") : "";
}

bool reserved(const std::string& name) {
  return is_reserved_annotator(name);
}

}  // namespace

Hand parse_hand(const std::string& code, const std::string& field) {
  if (code.size() == 1) {
    try {
      return hand_from_code(code[0]);
    } catch (const std::exception&) {
    }
  }
  throw AnnotationError(field + ": unknown hand code '" + code + "' (use L, R or B)");
}

std::pair<Hand, Hand> parse_hands(const std::string& code) {
  if (code.size() != 2) {
    throw AnnotationError("hands: '" + code +
                          "' is not two hand codes (A's then B's, each L, R or B, e.g. RL)");
  }
  return {parse_hand(code.substr(0, 1), "hand of A"), parse_hand(code.substr(1, 1), "hand of B")};
}

std::pair<int, int> parse_trim(const std::string& t) {
  const auto colon = t.find(':');
  const std::string_view text = t;
  std::string why;
  // Frame numbers by PairLab's number rule (dataset/number_text.h): "010" is not frame 10.
  const auto frame = [&](std::string_view part) -> std::optional<int> {
    const auto v = read_whole_number(part, &why);
    if (v && (*v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())) {
      why = "is too large";
    }
    if (!why.empty()) why = shown_number_text(part) + " " + why;
    return why.empty() ? std::optional<int>(static_cast<int>(*v)) : std::nullopt;
  };
  const auto a = colon == std::string::npos ? std::nullopt : frame(text.substr(0, colon));
  const auto b = a ? frame(text.substr(colon + 1)) : std::nullopt;
  if (!a || !b) {
    throw AnnotationError("trim: '" + t + "' is not START:END (two frame numbers" +
                          (why.empty() ? "" : "; " + why) + ")");
  }
  return {*a, *b};
}

unsigned parse_flags(const std::string& t) {
  unsigned flags = 0;
  std::stringstream in(t);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    bool found = false;
    for (const auto& f : kFlagNames) {
      if (item == f.name) {
        flags |= f.bit;
        found = true;
      }
    }
    if (!found) {
      throw AnnotationError("flags: unknown flag '" + item +
                            "' (use glitch, occlusion, swapped, incomplete, other)");
    }
  }
  return flags;
}

std::string flags_text(unsigned flags) {
  std::string out;
  for (const auto& f : kFlagNames) {
    if (flags & f.bit) out += (out.empty() ? "" : ",") + std::string(f.name);
  }
  return out;
}

void validate_annotation(const Take& take, const Annotation& a) {
  const std::string where = "take " + take.key + ": ";
  const int last = take.frame_count - 1;
  const std::string range = " (the take has frames 0.." + std::to_string(last) + ")";
  if (a.annotator.empty()) throw AnnotationError(where + "annotator name is empty");
  if (a.take_id != take.id) throw AnnotationError(where + "annotation belongs to another take");
  if (a.contact_frame && (*a.contact_frame < 0 || *a.contact_frame > last)) {
    throw AnnotationError(where + "contact frame " + std::to_string(*a.contact_frame) +
                          " is outside the take" + range);
  }
  if (a.trim_start && (*a.trim_start < 0 || *a.trim_start > last)) {
    throw AnnotationError(where + "trim start " + std::to_string(*a.trim_start) +
                          " is outside the take" + range);
  }
  if (a.trim_end && (*a.trim_end < 0 || *a.trim_end > last)) {
    throw AnnotationError(where + "trim end " + std::to_string(*a.trim_end) +
                          " is outside the take" + range);
  }
  if (a.trim_start && a.trim_end && *a.trim_end < *a.trim_start) {
    throw AnnotationError(where + "trim end " + std::to_string(*a.trim_end) +
                          " is before trim start " + std::to_string(*a.trim_start));
  }
  if (a.contact_frame && ((a.trim_start && *a.contact_frame < *a.trim_start) ||
                          (a.trim_end && *a.contact_frame > *a.trim_end))) {
    throw AnnotationError(where + "contact frame " + std::to_string(*a.contact_frame) +
                          " is outside the trim " + text(a.trim_start) + ":" + text(a.trim_end));
  }
  if (a.flags & ~kAllFlags) throw AnnotationError(where + "unknown quality flag bits");
  if (!(a.confidence >= 0.0 && a.confidence <= 1.0)) {
    throw AnnotationError(where + "confidence must be within [0, 1]");
  }
}

Id save_annotation(Study& study, Annotation annotation, bool allow_reserved) {
  if (!allow_reserved && reserved(annotation.annotator)) {
    throw AnnotationError("annotator name '" + annotation.annotator +
                          "' is reserved; choose another name");
  }
  const Take take = study.take(annotation.take_id);
  validate_annotation(take, annotation);
  annotation.id = 0;
  annotation.version = 0;
  annotation.created_at.clear();
  return study.add_annotation(annotation, allow_reserved);
}

std::optional<Annotation> current_annotation(const Study& study, Id take_id,
                                             const std::string& annotator) {
  return study.current_annotation(take_id, annotator);
}

Id adjudicate(Study& study, Annotation chosen, const std::string& adjudicator) {
  if (adjudicator.empty()) throw AnnotationError("adjudicate: the adjudicator's name is empty");
  const std::string source = chosen.annotator;
  chosen.annotator = adjudicator;
  chosen.adjudicated = true;
  if (!source.empty() && source != adjudicator) {
    chosen.note = chosen.note.empty() ? "adjudicated from " + source
                                      : chosen.note + " (adjudicated from " + source + ")";
  }
  // A suggestion adopted by a person is that person's decision.
  chosen.confidence = 1.0;
  return save_annotation(study, chosen, /*allow_reserved=*/false);
}

std::vector<FieldChange> diff_annotations(const std::optional<Annotation>& before,
                                          const Annotation& after) {
  std::vector<FieldChange> changes;
  auto add = [&](const char* field, const std::string& b, const std::string& a) {
    if (a != b) changes.push_back({field, b, a});
  };
  const Annotation empty;
  const Annotation& b = before ? *before : empty;
  add("contact_frame", text(b.contact_frame), text(after.contact_frame));
  add("hand_a", text(b.hand_a), text(after.hand_a));
  add("hand_b", text(b.hand_b), text(after.hand_b));
  add("trim_start", text(b.trim_start), text(after.trim_start));
  add("trim_end", text(b.trim_end), text(after.trim_end));
  add("flags", flags_text(b.flags), flags_text(after.flags));
  add("status", text(b.accepted), text(after.accepted));
  add("adjudicated", b.adjudicated ? "yes" : "", after.adjudicated ? "yes" : "");
  add("note", b.note, after.note);
  return changes;
}

std::vector<HistoryEntry> annotation_history_view(const Study& study, Id take_id) {
  std::vector<HistoryEntry> out;
  const auto versions = study.annotation_history(take_id);
  for (std::size_t i = 0; i < versions.size(); ++i) {
    std::optional<Annotation> previous;
    for (std::size_t k = i; k-- > 0;) {
      if (versions[k].annotator == versions[i].annotator) {
        previous = versions[k];
        break;
      }
    }
    out.push_back({versions[i], diff_annotations(previous, versions[i])});
  }
  return out;
}

std::string history_text(const std::vector<HistoryEntry>& history) {
  std::string out;
  for (const auto& entry : history) {
    out += entry.version.created_at + "  " + entry.version.annotator + " v" +
           std::to_string(entry.version.version) + ":";
    if (entry.changes.empty()) out += " (no change)";
    bool first = true;
    for (const auto& c : entry.changes) {
      out += first ? " " : "; ";
      first = false;
      out += c.field + " " + (c.before.empty() ? "-" : c.before) + " -> " +
             (c.after.empty() ? "-" : c.after);
    }
    out += "\n";
  }
  return out;
}

}  // namespace pairlab::annotate
