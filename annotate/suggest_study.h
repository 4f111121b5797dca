// Suggestions for a study's takes, stored under the reserved annotator "suggested": what
// `pairlab annotate suggest` and the studio's Study > Suggest contacts both run.
#pragma once

#include <functional>
#include <stop_token>
#include <vector>

#include "dataset/study.h"

namespace pairlab::annotate {

struct SuggestedTake {
  Take take;
  Annotation annotation;
  bool saved = false;  // a new version; false when the stored suggestion was the same
};

struct SuggestReport {
  std::vector<SuggestedTake> takes;  // those done, in the order given
  int saved = 0;
  bool stopped = false;  // `stop` was asked before every take was done
};

// The takes suggest_and_save works on when none are named: every complete take.
std::vector<Take> takes_to_suggest(const Study& study);

// Suggests the contact frame and hands of each take and stores a version only when it differs
// from the stored suggestion (so running it twice adds nothing). Each take is its own write:
// a stop keeps the takes already done. `progress(done, total)` is called after each take.
SuggestReport suggest_and_save(Study& study, const std::vector<Take>& takes,
                               const std::function<void(int, int)>& progress = {},
                               std::stop_token stop = {});

}  // namespace pairlab::annotate
