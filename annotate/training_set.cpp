#include "annotate/training_set.h"

#include "annotate/recipe.h"
#include "annotate/suggest.h"

namespace pairlab::annotate {

TrainingSet training_set(const Study& study, const std::vector<Id>& take_ids,
                         const TrainingSetOptions& options) {
  TrainingSet out;
  for (Id id : take_ids) {
    const Take take = study.take(id);
    auto skip = [&](const std::string& reason) { out.skipped.push_back({id, take.key, reason}); };
    std::optional<Annotation> annotation = options.annotator
                                               ? study.current_annotation(id, *options.annotator)
                                               : study.adjudicated_annotation(id);
    bool from_suggestion = false;
    if (!annotation && options.fall_back_to_suggestion) {
      annotation = study.current_annotation(id, kSuggestionAnnotator);
      if (!annotation) {
        annotation =
            suggestion_annotation(id, suggest(layout_by_name(take.layout), study.frames(id)));
      }
      from_suggestion = true;
    }
    if (!annotation) {
      skip(options.annotator ? "no annotation by " + *options.annotator
                             : "no adjudicated annotation");
      continue;
    }
    if (options.require_accepted && !from_suggestion && annotation->accepted != true) {
      skip(annotation->accepted ? "rejected" : "not accepted yet");
      continue;
    }
    if (annotation->accepted == false) {
      skip("rejected");
      continue;
    }
    std::vector<Frame> frames = cleaned_frames(study, id);
    Annotation view = cleaned_annotation(study, *annotation);
    const int start = view.trim_start.value_or(frames.empty() ? 0 : frames.front().index);
    const int end = view.trim_end.value_or(frames.empty() ? -1 : frames.back().index);
    std::erase_if(frames, [&](const Frame& f) { return f.index < start || f.index > end; });
    if (frames.empty()) {
      skip("no frames left after cleaning and trimming");
      continue;
    }
    if (view.contact_frame &&
        (*view.contact_frame < frames.front().index || *view.contact_frame > frames.back().index)) {
      skip("contact frame " + std::to_string(*view.contact_frame) +
           " is outside the cleaned frames");
      continue;
    }
    const int first = frames.front().index;
    const double t0 = frames.front().time_s;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      frames[k].index = static_cast<int>(k);
      frames[k].time_s -= t0;
    }
    if (view.contact_frame) {
      // Cleaning may drop frames inside the range (never today), so find the contact by index.
      *view.contact_frame -= first;
    }
    view.trim_start = 0;
    view.trim_end = static_cast<int>(frames.size()) - 1;
    LabelledTake labelled{take, std::move(frames), std::move(view)};
    labelled.take.frame_count = static_cast<int>(labelled.frames.size());
    out.takes.push_back(std::move(labelled));
  }
  return out;
}

std::vector<LabelledTake> training_takes(const Study& study, const std::vector<Id>& take_ids,
                                         const TrainingSetOptions& options) {
  return training_set(study, take_ids, options).takes;
}

}  // namespace pairlab::annotate
