#include "annotate/recipe.h"

#include <map>

namespace pairlab::annotate {
namespace {

// `step` as a new active row of the take's recipe under `annotator` (the store numbers it).
CleaningStep new_row(CleaningStep step, Id take_id, const std::string& annotator) {
  step.id = 0;
  step.take_id = take_id;
  step.position = 0;
  step.annotator = annotator;
  step.active = true;
  return step;
}

// What a step was checked against: the take's frames and the recipe in force.
struct CheckedAgainst {
  int frames_in_use = 0;
  int frame_count = 0;
  std::vector<Id> steps;
  bool operator==(const CheckedAgainst&) const = default;
};

CheckedAgainst checked_against(const Take& take, const std::vector<CleaningStep>& recipe) {
  CheckedAgainst a{take.frames_in_use, take.frame_count, {}};
  for (const CleaningStep& s : recipe) a.steps.push_back(s.id);
  return a;
}

// Refuses, naming the take, when `step` does not replay after the take's recipe; returns what
// it was checked against (the recipe read once, so nothing slips in between).
CheckedAgainst check_step(const Study& study, const Take& take, const CleaningStep& step) {
  auto steps = study.cleaning_steps(take.id);
  const CheckedAgainst checked = checked_against(take, steps);
  steps.push_back(step);
  try {
    replay(layout_by_name(take.layout), study.frames(take.id), steps);
  } catch (const CleaningError& e) {
    throw CleaningError("take " + take.key + ": " + e.what());
  }
  return checked;
}

}  // namespace

Id add_cleaning(Study& study, Id take_id, CleaningStep step, const std::string& annotator) {
  if (annotator.empty()) throw CleaningError("cleaning: the annotator's name is empty");
  step = new_row(std::move(step), take_id, annotator);
  check_step(study, study.take(take_id), step);
  return study.add_cleaning_step(step);
}

int add_cleaning_to_every_take(Study& study, const CleaningStep& step,
                               const std::string& annotator) {
  if (annotator.empty()) throw CleaningError("cleaning: the annotator's name is empty");
  // Replayed before the write transaction: thousands of takes replay for a minute or more, and
  // an annotator saving meanwhile must not wait that long on the study's lock. Under the lock
  // only a take whose frames or recipe changed since is replayed again.
  std::map<Id, CheckedAgainst> checked;
  for (const Take& take : study.takes()) {
    if (take.frame_count == 0) continue;
    checked.emplace(take.id, check_step(study, take, new_row(step, take.id, annotator)));
  }
  int added = 0;
  study.transaction([&] {
    for (const Take& take : study.takes()) {
      if (take.frame_count == 0) continue;
      const CleaningStep row = new_row(step, take.id, annotator);
      const auto at = checked.find(take.id);
      if (at == checked.end() ||
          !(at->second == checked_against(take, study.cleaning_steps(take.id))))
        check_step(study, take, row);
      study.add_cleaning_step(row);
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
