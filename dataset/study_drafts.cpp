// Unsaved annotation drafts, kept in the `setting` table (one row per take and annotator, the
// fields as a JSON object) so no schema migration is needed: see
// docs/decisions/2026-12-16-annotator-drafts.md. The key only makes the row unique; the take
// and the annotator are read back from the value, so any annotator name is fine in a key.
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

std::optional<std::string> hand_text(const std::optional<Hand>& hand) {
  if (!hand) return std::nullopt;
  return std::string(1, hand_code(*hand));
}

std::optional<Hand> hand_of(SQLite::Statement& s, int index) {
  if (s.getColumn(index).isNull()) return std::nullopt;
  const std::string code = s.getColumn(index).getString();
  if (code.size() != 1) return std::nullopt;
  return hand_from_code(code[0]);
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
    auto q = impl_->query(
        "INSERT INTO setting (key, value) VALUES (?, json_object('take_id', ?, 'annotator', ?, "
        "'base_version', ?, 'contact_frame', ?, 'hand_a', ?, 'hand_b', ?, 'trim_start', ?, "
        "'trim_end', ?, 'flags', ?, 'accepted', ?, 'note', ?, 'kept_at', ?)) "
        "ON CONFLICT (key) DO UPDATE SET value = excluded.value");
    q->bind(1, draft_key(a.take_id, a.annotator));
    q->bind(2, static_cast<int64_t>(a.take_id));
    q->bind(3, a.annotator);
    q->bind(4, draft.base_version);
    bind_optional(*q, 5, a.contact_frame);
    bind_optional_text(*q, 6, hand_text(a.hand_a));
    bind_optional_text(*q, 7, hand_text(a.hand_b));
    bind_optional(*q, 8, a.trim_start);
    bind_optional(*q, 9, a.trim_end);
    q->bind(10, static_cast<int64_t>(a.flags));
    if (a.accepted) {
      q->bind(11, *a.accepted ? 1 : 0);
    } else {
      q->bind(11);
    }
    q->bind(12, a.note);
    q->bind(13, now_iso());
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
    // The join leaves out drafts of takes deleted since (only generated takes can be).
    auto q = impl_->query(
        "SELECT json_extract(s.value, '$.take_id'), json_extract(s.value, '$.annotator'), "
        "json_extract(s.value, '$.base_version'), json_extract(s.value, '$.contact_frame'), "
        "json_extract(s.value, '$.hand_a'), json_extract(s.value, '$.hand_b'), "
        "json_extract(s.value, '$.trim_start'), json_extract(s.value, '$.trim_end'), "
        "json_extract(s.value, '$.flags'), json_extract(s.value, '$.accepted'), "
        "json_extract(s.value, '$.note'), json_extract(s.value, '$.kept_at') "
        "FROM setting s JOIN take t ON t.id = json_extract(s.value, '$.take_id') "
        "WHERE s.key >= ? AND s.key < ? AND json_valid(s.value) "
        "AND (? IS NULL OR json_extract(s.value, '$.annotator') = ?) ORDER BY 1, 2");
    q->bind(1, kPrefix);
    q->bind(2, kPrefixEnd);
    bind_optional_text(*q, 3, annotator);
    bind_optional_text(*q, 4, annotator);
    std::vector<KeptDraft> out;
    while (q.step()) {
      KeptDraft d;
      Annotation& a = d.annotation;
      a.take_id = q->getColumn(0).getInt64();
      a.annotator = q->getColumn(1).getString();
      d.base_version = q->getColumn(2).getInt();
      a.contact_frame = column_optional_int(*q, 3);
      a.hand_a = hand_of(*q, 4);
      a.hand_b = hand_of(*q, 5);
      a.trim_start = column_optional_int(*q, 6);
      a.trim_end = column_optional_int(*q, 7);
      a.flags = static_cast<unsigned>(q->getColumn(8).getInt64());
      if (!q->getColumn(9).isNull()) a.accepted = q->getColumn(9).getInt() != 0;
      a.note = q->getColumn(10).getString();
      d.kept_at = q->getColumn(11).getString();
      out.push_back(std::move(d));
    }
    return out;
  });
}

}  // namespace pairlab
