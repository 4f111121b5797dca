#include "annotate/agreement.h"

namespace pairlab::annotate {

Agreement agreement(const Study& study, const std::vector<Id>& take_ids, const std::string& first,
                    const std::string& second, const AgreementOptions& options) {
  std::vector<Take> takes;
  if (take_ids.empty()) {
    takes = study.takes();
  } else {
    for (Id id : take_ids) takes.push_back(study.take(id));
  }
  std::vector<AnnotationPair> pairs;
  for (const Take& take : takes) {
    auto one = study.current_annotation(take.id, first);
    auto two = study.current_annotation(take.id, second);
    if (one && two) pairs.push_back({take, *one, *two});
  }
  return agreement(pairs, options);
}

}  // namespace pairlab::annotate
