#include "annotate/suggest_study.h"

#include <cmath>

#include "annotate/records.h"
#include "annotate/suggest.h"
#include "dataset/layout.h"

namespace pairlab::annotate {
namespace {
bool same_suggestion(const Annotation& a, const Annotation& b) {
  return a.contact_frame == b.contact_frame && a.hand_a == b.hand_a && a.hand_b == b.hand_b &&
         std::abs(a.confidence - b.confidence) < 1e-9;
}
}  // namespace

std::vector<Take> takes_to_suggest(const Study& study) {
  TakeFilter filter;
  filter.status = TakeStatus::Complete;
  return study.takes(filter);
}

SuggestReport suggest_and_save(Study& study, const std::vector<Take>& takes,
                               const std::function<void(int, int)>& progress,
                               std::stop_token stop) {
  SuggestReport report;
  const int total = static_cast<int>(takes.size());
  for (const Take& take : takes) {
    if (stop.stop_requested()) {
      report.stopped = true;
      break;
    }
    const Suggestion s =
        suggest(layout_by_name(take.layout), study.frames(take.id), {}, take.hands);
    SuggestedTake done{take, suggestion_annotation(take.id, s), false};
    const auto previous = study.current_annotation(take.id, kSuggestionAnnotator);
    if (!previous || !same_suggestion(*previous, done.annotation)) {
      save_annotation(study, done.annotation, /*allow_reserved=*/true);
      done.saved = true;
      ++report.saved;
    }
    report.takes.push_back(std::move(done));
    if (progress) progress(static_cast<int>(report.takes.size()), total);
  }
  return report;
}

}  // namespace pairlab::annotate
