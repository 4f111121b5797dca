#include "annotate/review.h"

#include "annotate/agreement.h"

namespace pairlab::annotate {

std::string review_state_text(ReviewState state) {
  switch (state) {
    case ReviewState::Undecided:
      return "undecided";
    case ReviewState::Accepted:
      return "accepted";
    case ReviewState::Rejected:
      return "rejected";
    case ReviewState::Unannotated:
      break;
  }
  return "-";
}

std::string settlement_mark(Settlement settlement) {
  switch (settlement) {
    case Settlement::Disagreement:
      return "!";
    case Settlement::Adjudicated:
      return "=";
    case Settlement::None:
      break;
  }
  return "";
}

bool is_person(const std::string& annotator) {
  return annotator != kSimulatorAnnotator && annotator != kSuggestionAnnotator;
}

std::optional<Annotation> adjudicated_version(const std::map<std::string, Annotation>& current) {
  std::optional<Annotation> latest;
  for (const auto& [name, a] : current) {
    if (is_person(name) && a.adjudicated && (!latest || a.id > latest->id)) latest = a;
  }
  return latest;
}

std::optional<Annotation> speaking_annotation(const std::map<std::string, Annotation>& current,
                                              const std::string& me) {
  const auto mine = me.empty() ? current.end() : current.find(me);
  if (auto adjudicated = adjudicated_version(current)) {
    // Once adjudicated, the losing annotator's version no longer speaks for the take; a version
    // of mine saved after the adjudication is my newer word and does.
    if (mine != current.end() && mine->second.id > adjudicated->id) return mine->second;
    return adjudicated;
  }
  if (mine != current.end()) return mine->second;
  for (const auto& [name, a] : current) {
    if (is_person(name)) return a;
  }
  return std::nullopt;
}

bool people_disagree(const std::map<std::string, Annotation>& current) {
  std::vector<const Annotation*> people;
  for (const auto& [name, a] : current) {
    if (is_person(name) && !a.adjudicated) people.push_back(&a);
  }
  std::vector<AnnotationPair> pairs;
  for (std::size_t i = 0; i < people.size(); ++i) {
    for (std::size_t k = i + 1; k < people.size(); ++k) {
      pairs.push_back({Take{}, *people[i], *people[k]});
    }
  }
  return !pairs.empty() && !agreement(pairs).disagreements.empty();
}

Settlement settlement(const std::map<std::string, Annotation>& current) {
  if (adjudicated_version(current)) return Settlement::Adjudicated;
  return people_disagree(current) ? Settlement::Disagreement : Settlement::None;
}

TakeReview review_take(const std::vector<Annotation>& history, const std::string& me) {
  std::map<std::string, Annotation> current;
  for (const Annotation& a : history) current[a.annotator] = a;
  TakeReview review;
  if (auto s = current.find(kSuggestionAnnotator); s != current.end())
    review.suggested_contact = s->second.contact_frame;
  review.speaking = speaking_annotation(current, me);
  review.settlement = settlement(current);
  review.disagreement = review.settlement == Settlement::Disagreement;
  if (review.speaking) {
    review.state = !review.speaking->accepted   ? ReviewState::Undecided
                   : *review.speaking->accepted ? ReviewState::Accepted
                                                : ReviewState::Rejected;
  }
  return review;
}

std::map<Id, TakeReview> review_takes(const Study& study, const std::vector<Take>& takes,
                                      const std::string& me, std::stop_token stop) {
  std::map<Id, TakeReview> reviews;
  for (const Take& take : takes) {
    if (stop.stop_requested()) break;
    reviews[take.id] = review_take(study.annotation_history(take.id), me);
  }
  return reviews;
}

std::optional<std::string> hands_differ_from_plan(const Take& take, const Annotation& annotation) {
  if (!take.hands || !annotation.hand_a || !annotation.hand_b) return std::nullopt;
  const HandCombination annotated{*annotation.hand_a, *annotation.hand_b};
  if (annotated == *take.hands) return std::nullopt;
  return "annotated " + annotated.code() + ", planned " + take.hands->code();
}

}  // namespace pairlab::annotate
