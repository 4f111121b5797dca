// Where a take stands in annotation, as every list of takes shows it (the studio's Grid, Takes
// and Clips pages): which version speaks for the take, whether it is accepted, rejected or
// undecided, whether the people who annotated it disagree, and whether the annotated hands
// differ from the planned ones. One rule, so the pages cannot tell different stories.
#pragma once

#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "dataset/study.h"
#include "dataset/types.h"

namespace pairlab::annotate {

enum class ReviewState {
  Unannotated,  // no person has a version (a suggestion or the simulator does not count)
  Undecided,    // annotated, neither accepted nor rejected
  Accepted,
  Rejected,
};
std::string review_state_text(ReviewState state);  // "-" "undecided" "accepted" "rejected"

// Where the people who annotated a take stand with each other, as every page marks it: nothing
// to settle (""), a disagreement nobody settled ("!"), or adjudicated ("="; the people's own
// versions may still differ, the adjudicated one speaks for the take and is what training uses).
enum class Settlement { None, Disagreement, Adjudicated };
std::string settlement_mark(Settlement settlement);  // "" "!" "="

struct TakeReview {
  ReviewState state = ReviewState::Unannotated;
  std::optional<Annotation> speaking;  // the version the state is read from
  std::optional<int> suggested_contact;
  Settlement settlement = Settlement::None;
  bool disagreement = false;  // settlement == Disagreement
};

// Neither the simulator's ground truth nor the suggestions are people's work.
bool is_person(const std::string& annotator);

// The adjudicated version among each annotator's current version (`current`, by annotator),
// as Study::adjudicated_annotation reads it: a later version without the mark withdraws it.
std::optional<Annotation> adjudicated_version(const std::map<std::string, Annotation>& current);

// The version that speaks for a take, from each annotator's current version: the adjudicated
// one, unless `me` saved a version of my own after it (then mine); else `me`'s own, else the
// first person's (by name). Empty when no person annotated it.
std::optional<Annotation> speaking_annotation(const std::map<std::string, Annotation>& current,
                                              const std::string& me);

// People disagree: two of them (not adjudicated) differ in contact beyond the agreement's
// tolerance or in hands (annotate/agreement.h).
bool people_disagree(const std::map<std::string, Annotation>& current);

// Adjudicated when a person's current version is adjudicated (whatever the others say), else
// Disagreement when people disagree, else None. The one rule the Grid, Takes and Clips use.
Settlement settlement(const std::map<std::string, Annotation>& current);

// From every version of one take, oldest first (Study::annotation_history).
TakeReview review_take(const std::vector<Annotation>& history, const std::string& me);

// Every take's review by take id; stops early (returning what it has) when `stop` is asked.
std::map<Id, TakeReview> review_takes(const Study& study, const std::vector<Take>& takes,
                                      const std::string& me, std::stop_token stop = {});

// "annotated BB, planned LL" when the annotation's hands (both set) differ from the take's
// planned hand combination; empty when they agree or either is not known.
std::optional<std::string> hands_differ_from_plan(const Take& take, const Annotation& annotation);

}  // namespace pairlab::annotate
