#include "annotate/clip_review.h"

#include <algorithm>

#include "annotate/records.h"

namespace pairlab::annotate {

namespace {

std::string frame_text(const std::optional<int>& frame) {
  return frame ? std::to_string(*frame) : std::string("-");
}

}  // namespace

std::vector<ClipRow> read_clip_rows(const Study& study, const std::vector<Take>& takes,
                                    const std::map<Id, std::string>& codes) {
  std::vector<ClipRow> rows;
  rows.reserve(takes.size());
  for (const Take& take : takes) {
    ClipRow row;
    row.take = take;
    const auto a = codes.find(take.participant_a);
    const auto b = codes.find(take.participant_b);
    row.persons = a != codes.end() && b != codes.end() ? a->second + "\u2013" + b->second : "?";
    for (Annotation& version : study.annotation_history(take.id))
      row.current[version.annotator] = std::move(version);
    row.settlement = settlement(row.current);
    rows.push_back(std::move(row));
  }
  return rows;
}

ClipReviewWorkspace::ClipReviewWorkspace(std::string annotator) : me_(std::move(annotator)) {}

void ClipReviewWorkspace::switch_annotator(std::string annotator) {
  me_ = std::move(annotator);
  drafts_.clear();
  offered_ = false;
}

void ClipReviewWorkspace::set_rows(std::vector<ClipRow> rows, std::vector<KeptDraft> kept) {
  rows_ = std::move(rows);
  for (auto& [take_id, draft] : drafts_)
    if (const ClipRow* r = row(take_id)) draft.refresh_take(r->take);
  kept_ = std::move(kept);
}

const ClipRow* ClipReviewWorkspace::row(Id take_id) const {
  for (const ClipRow& r : rows_) {
    if (r.take.id == take_id) return &r;
  }
  return nullptr;
}

void ClipReviewWorkspace::set_history(Id take_id, const std::vector<Annotation>& history) {
  for (ClipRow& r : rows_) {
    if (r.take.id != take_id) continue;
    r.current.clear();
    for (const Annotation& version : history) r.current[version.annotator] = version;
    r.settlement = settlement(r.current);
  }
}

const AnnotationDraft* ClipReviewWorkspace::draft(Id take_id) const {
  const auto it = drafts_.find(take_id);
  return it == drafts_.end() ? nullptr : &it->second;
}

AnnotationDraft* ClipReviewWorkspace::editable_draft(Id take_id) {
  const auto it = drafts_.find(take_id);
  return it == drafts_.end() ? nullptr : &it->second;
}

AnnotationDraft ClipReviewWorkspace::fresh_draft(const ClipRow& row) const {
  // The annotator's own saved version, else the suggestion's frame and hands (no version).
  // Adjudicated since the annotator's own version: the adjudicated values, on top of that
  // version (an edit saves the annotator's next version, never a conflict).
  const auto mine = me_.empty() ? row.current.end() : row.current.find(me_);
  const auto adjudicated = adjudicated_version(row.current);
  if (adjudicated && (mine == row.current.end() || adjudicated->id > mine->second.id)) {
    AnnotationDraft draft(row.take, *adjudicated, me_);
    if (mine != row.current.end()) draft.rebase(mine->second);
    return draft;
  }
  Annotation base;
  if (mine != row.current.end()) {
    base = mine->second;
  } else if (auto s = row.current.find(kSuggestionAnnotator); s != row.current.end()) {
    base.contact_frame = s->second.contact_frame;
    base.hand_a = s->second.hand_a;
    base.hand_b = s->second.hand_b;
  }
  return AnnotationDraft(row.take, base, me_);
}

void ClipReviewWorkspace::ensure_draft(Id take_id) {
  if (take_id == 0 || drafts_.count(take_id)) return;
  if (const ClipRow* r = row(take_id)) drafts_.emplace(take_id, fresh_draft(*r));
}

void ClipReviewWorkspace::replace_draft(Id take_id, AnnotationDraft saved) {
  if (const ClipRow* r = row(take_id)) saved.refresh_take(r->take);
  drafts_.insert_or_assign(take_id, std::move(saved));
}

void ClipReviewWorkspace::restart_draft(Id take_id) {
  drafts_.erase(take_id);
  ensure_draft(take_id);
}

void ClipReviewWorkspace::drop_unsaved() {
  for (Id take : unsaved_takes()) drafts_.erase(take);
}

bool ClipReviewWorkspace::has_unsaved(Id take_id) const {
  const AnnotationDraft* d = draft(take_id);
  return d && d->dirty();
}

std::vector<Id> ClipReviewWorkspace::unsaved_takes() const {
  std::vector<Id> out;
  for (const auto& [take, d] : drafts_) {
    if (d.dirty()) out.push_back(take);
  }
  return out;
}

std::optional<Annotation> ClipReviewWorkspace::shown_annotation(const ClipRow& row) const {
  return speaking_annotation(row.current, me_);
}

std::string ClipReviewWorkspace::status_text(const ClipRow& row) const {
  // The same words as the Takes page's review column.
  const auto a = shown_annotation(row);
  const ReviewState state = !a             ? ReviewState::Unannotated
                            : !a->accepted ? ReviewState::Undecided
                            : *a->accepted ? ReviewState::Accepted
                                           : ReviewState::Rejected;
  return review_state_text(state);
}

std::string ClipReviewWorkspace::hands_text(const ClipRow& row) const {
  const std::string planned = row.take.hands ? row.take.hands->code() : std::string("-");
  // The draft when there is one (what the annotator just set), else the version shown.
  std::optional<Annotation> a;
  if (const AnnotationDraft* d = draft(row.take.id)) {
    a = d->annotation();
  } else {
    a = shown_annotation(row);
  }
  if (a && hands_differ_from_plan(row.take, *a)) {
    return planned + "\u2260" + hand_code(*a->hand_a) + hand_code(*a->hand_b);  // ≠
  }
  return planned;
}

ClipCells ClipReviewWorkspace::cells(const ClipRow& row) const {
  const auto shown = shown_annotation(row);
  const auto suggested = row.current.find(kSuggestionAnnotator);
  ClipCells c;
  c.key = row.take.key;
  c.status = status_text(row);
  c.unsaved = has_unsaved(row.take.id);
  // Settled once adjudicated: "=" (the people still differ, the history keeps both).
  c.settlement = settlement_mark(row.settlement);
  c.flags = shown ? flags_text(shown->flags) : std::string();
  c.hands = hands_text(row);
  c.annotated = frame_text(shown ? shown->contact_frame : std::nullopt);
  c.suggested =
      frame_text(suggested != row.current.end() ? suggested->second.contact_frame : std::nullopt);
  c.persons = row.persons;
  c.height = row.take.height ? height_code(*row.take.height) : std::string("-");
  return c;
}

bool ClipReviewWorkspace::can_adjudicate(Id take_id) const {
  const ClipRow* r = row(take_id);
  return r && std::any_of(r->current.begin(), r->current.end(),
                          [](const auto& version) { return is_person(version.first); });
}

std::optional<std::string> ClipReviewWorkspace::hands_warning(Id take_id) const {
  const ClipRow* r = row(take_id);
  const AnnotationDraft* d = draft(take_id);
  if (!r || !d) return std::nullopt;
  const Annotation& a = d->annotation();
  // The adjudicator has decided the hands: the warning is for hands nobody settled.
  const auto adjudicated = adjudicated_version(r->current);
  if (adjudicated && adjudicated->hand_a == a.hand_a && adjudicated->hand_b == a.hand_b)
    return std::nullopt;
  return hands_differ_from_plan(r->take, a);
}

bool ClipReviewWorkspace::visible(const ClipRow& row, const ClipFilter& filter) const {
  const Take& take = row.take;
  if (filter.participant && take.participant_a != *filter.participant &&
      take.participant_b != *filter.participant)
    return false;
  if (filter.hands && !(take.hands && take.hands->code() == *filter.hands)) return false;
  if (filter.height && !(take.height && height_code(*take.height) == *filter.height)) return false;
  if (filter.status && status_text(row) != *filter.status) return false;
  if (filter.flags) {
    const auto shown = shown_annotation(row);
    if (!shown || (shown->flags & *filter.flags) == 0) return false;
  }
  if (filter.annotator && !row.current.count(*filter.annotator)) return false;
  if (filter.disagreement_only && row.settlement != Settlement::Disagreement) return false;
  return take.status != TakeStatus::Interrupted || filter.show_interrupted;
}

int ClipReviewWorkspace::interrupted_takes() const {
  return static_cast<int>(std::count_if(rows_.begin(), rows_.end(), [](const ClipRow& r) {
    return r.take.status == TakeStatus::Interrupted;
  }));
}

std::set<std::string> ClipReviewWorkspace::annotators() const {
  std::set<std::string> names;
  for (const ClipRow& r : rows_) {
    for (const auto& [name, version] : r.current) names.insert(name);
  }
  return names;
}

std::vector<KeptDraft> ClipReviewWorkspace::drafts_to_offer() {
  if (me_.empty() || offered_) return {};
  offered_ = true;  // before the question: rows may be read again while it is asked
  std::vector<KeptDraft> mine;
  for (const KeptDraft& k : kept_) {
    const Id take = k.annotation.take_id;
    if (k.annotation.annotator == me_ && row(take) && !has_unsaved(take)) mine.push_back(k);
  }
  return mine;
}

std::vector<Id> ClipReviewWorkspace::restore(const std::vector<KeptDraft>& kept) {
  std::vector<Id> restored;
  for (const KeptDraft& k : kept) {
    const Id take = k.annotation.take_id;
    const ClipRow* r = row(take);
    if (!r || has_unsaved(take) || k.annotation.annotator != me_) continue;
    AnnotationDraft draft = fresh_draft(*r);
    draft.restore(k);
    drafts_.insert_or_assign(take, std::move(draft));
    restored.push_back(take);
  }
  return restored;
}

}  // namespace pairlab::annotate
