#include "annotate/recipe.h"

namespace pairlab::annotate {

Id add_cleaning(Study& study, Id take_id, CleaningStep step, const std::string& annotator) {
  if (annotator.empty()) throw CleaningError("cleaning: the annotator's name is empty");
  const Take take = study.take(take_id);
  const Layout& layout = layout_by_name(take.layout);
  auto steps = study.cleaning_steps(take_id);
  step.id = 0;
  step.take_id = take_id;
  step.position = 0;
  step.annotator = annotator;
  step.active = true;
  steps.push_back(step);
  try {
    replay(layout, study.frames(take_id), steps);
  } catch (const CleaningError& e) {
    throw CleaningError("take " + take.key + ": " + e.what());
  }
  return study.add_cleaning_step(step);
}

int add_cleaning_to_every_take(Study& study, const CleaningStep& step,
                               const std::string& annotator) {
  int added = 0;
  study.transaction([&] {
    for (const Take& take : study.takes()) {
      if (take.frame_count == 0) continue;
      add_cleaning(study, take.id, step, annotator);
      ++added;
    }
  });
  return added;
}

Id undo_cleaning(Study& study, Id take_id, int position, const std::string& annotator) {
  if (annotator.empty()) throw CleaningError("cleaning: the annotator's name is empty");
  const Take take = study.take(take_id);
  auto steps = study.cleaning_steps(take_id);
  std::vector<CleaningStep> remaining;
  CleaningStep undone;
  bool found = false;
  for (const auto& s : steps) {
    if (s.position == position) {
      undone = s;
      found = true;
    } else {
      remaining.push_back(s);
    }
  }
  if (!found) {
    throw CleaningError("take " + take.key + ": no cleaning step in force at position " +
                        std::to_string(position));
  }
  try {
    replay(layout_by_name(take.layout), study.frames(take_id), remaining);
  } catch (const CleaningError& e) {
    throw CleaningError("take " + take.key + ": undoing step " + std::to_string(position) +
                        " leaves a recipe that does not apply: " + e.what());
  }
  undone.id = 0;
  undone.active = false;
  undone.annotator = annotator;
  undone.created_at.clear();
  return study.add_cleaning_step(undone);
}

std::vector<Frame> cleaned_frames(const Study& study, Id take_id) {
  const Take take = study.take(take_id);
  try {
    return replay(layout_by_name(take.layout), study.frames(take_id),
                  study.cleaning_steps(take_id));
  } catch (const CleaningError& e) {
    throw CleaningError("take " + take.key + ": " + e.what());
  }
}

Annotation cleaned_annotation(const Study& study, const Annotation& annotation) {
  return cleaned_view(annotation, study.cleaning_steps(annotation.take_id));
}

}  // namespace pairlab::annotate
