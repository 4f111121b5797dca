// Unsaved annotation drafts, kept in the `setting` table (one row per take and annotator, the
// fields as a JSON object) so no schema migration is needed: see
// docs/decisions/2026-12-16-annotator-drafts.md. The key only makes the row unique; the take
// and the annotator are read back from the value, so any annotator name is fine in a key.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <tuple>

#include "dataset/study.h"
#include "dataset/study_impl.h"

namespace pairlab {
namespace {

constexpr const char* kPrefix = "annotation-draft/";
// The smallest key after every "annotation-draft/..." key ('0' follows '/'): a range scan on
// the primary key instead of LIKE.
constexpr const char* kPrefixEnd = "annotation-draft0";

std::string draft_key(Id take_id, const std::string& annotator) {
  return kPrefix + std::to_string(take_id) + "/" + annotator;
}

std::optional<Hand> hand_of(const nlohmann::json& value) {
  if (!value.is_string()) return std::nullopt;
  const std::string code = value.get<std::string>();
  if (code.size() != 1) return std::nullopt;
  return hand_from_code(code[0]);
}

nlohmann::json optional_json(const std::optional<int>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

std::optional<int> int_of(const nlohmann::json& value) {
  if (!value.is_number_integer()) return std::nullopt;
  return value.get<int>();
}

// One kept draft read back, or nothing when the row is not a draft any more (hand-edited,
// or written by a tool that did not know the format).
std::optional<KeptDraft> read_draft(const std::string& text) {
  const auto value = nlohmann::json::parse(text, nullptr, false);
  if (value.is_discarded() || !value.is_object()) return std::nullopt;
  if (!value.contains("take_id") || !value["take_id"].is_number_integer()) return std::nullopt;
  if (!value.contains("annotator") || !value["annotator"].is_string()) return std::nullopt;
  const auto field = [&](const char* name) { return value.value(name, nlohmann::json(nullptr)); };
  KeptDraft d;
  Annotation& a = d.annotation;
  a.take_id = value["take_id"].get<Id>();
  a.annotator = value["annotator"].get<std::string>();
  d.base_version = int_of(field("base_version")).value_or(0);
  a.contact_frame = int_of(field("contact_frame"));
  a.hand_a = hand_of(field("hand_a"));
  a.hand_b = hand_of(field("hand_b"));
  a.trim_start = int_of(field("trim_start"));
  a.trim_end = int_of(field("trim_end"));
  const auto flags = field("flags");
  a.flags = flags.is_number_integer() ? flags.get<unsigned>() : 0u;
  const auto accepted = field("accepted");
  if (accepted.is_number_integer()) a.accepted = accepted.get<int>() != 0;
  if (accepted.is_boolean()) a.accepted = accepted.get<bool>();
  const auto note = field("note");
  a.note = note.is_string() ? note.get<std::string>() : std::string();
  const auto kept = field("kept_at");
  d.kept_at = kept.is_string() ? kept.get<std::string>() : std::string();
  return d;
}

}  // namespace

void Study::keep_draft(const KeptDraft& draft) {
  const Annotation& a = draft.annotation;
  if (a.annotator.empty() || a.annotator.size() > 64) {
    throw StudyError("a draft needs an annotator name of 1 to 64 characters");
  }
  impl_->transaction([&] {
    {
      auto q = impl_->query("SELECT 1 FROM take WHERE id = ?");
      q->bind(1, static_cast<int64_t>(a.take_id));
      if (!q.step())
        throw StudyError("draft of take " + std::to_string(a.take_id) +
                         ": the take does not exist");
    }
    // The same fields SQLite's json_object wrote before, so older studies read back alike.
    nlohmann::json value = {{"take_id", a.take_id},
                            {"annotator", a.annotator},
                            {"base_version", draft.base_version},
                            {"contact_frame", optional_json(a.contact_frame)},
                            {"hand_a", nullptr},
                            {"hand_b", nullptr},
                            {"trim_start", optional_json(a.trim_start)},
                            {"trim_end", optional_json(a.trim_end)},
                            {"flags", a.flags},
                            {"accepted", nullptr},
                            {"note", a.note},
                            {"kept_at", now_iso()}};
    if (a.hand_a) value["hand_a"] = std::string(1, hand_code(*a.hand_a));
    if (a.hand_b) value["hand_b"] = std::string(1, hand_code(*a.hand_b));
    if (a.accepted) value["accepted"] = *a.accepted ? 1 : 0;
    auto q = impl_->query(
        "INSERT INTO setting (key, value) VALUES (?, ?) "
        "ON CONFLICT (key) DO UPDATE SET value = excluded.value");
    q->bind(1, draft_key(a.take_id, a.annotator));
    q->bind(2, value.dump());
    q->exec();
  });
}

void Study::discard_draft(Id take_id, const std::string& annotator) {
  impl_->transaction([&] {
    auto q = impl_->query("DELETE FROM setting WHERE key = ?");
    q->bind(1, draft_key(take_id, annotator));
    q->exec();
  });
}

std::vector<KeptDraft> Study::kept_drafts(const std::optional<std::string>& annotator) const {
  return reading(*impl_, "unsaved drafts", [&] {
    std::vector<KeptDraft> out;
    {
      auto q = impl_->query("SELECT value FROM setting WHERE key >= ? AND key < ?");
      q->bind(1, kPrefix);
      q->bind(2, kPrefixEnd);
      while (q.step()) {
        auto draft = read_draft(q->getColumn(0).getString());
        if (!draft || (annotator && draft->annotation.annotator != *annotator)) continue;
        out.push_back(std::move(*draft));
      }
    }
    // Drafts of takes deleted since (only generated takes can be) are left out.
    std::erase_if(out, [&](const KeptDraft& d) {
      auto q = impl_->query("SELECT 1 FROM take WHERE id = ?");
      q->bind(1, static_cast<int64_t>(d.annotation.take_id));
      return !q.step();
    });
    std::sort(out.begin(), out.end(), [](const KeptDraft& x, const KeptDraft& y) {
      return std::tie(x.annotation.take_id, x.annotation.annotator) <
             std::tie(y.annotation.take_id, y.annotation.annotator);
    });
    return out;
  });
}

}  // namespace pairlab
