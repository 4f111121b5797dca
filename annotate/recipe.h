// A take's cleaning recipe in the study: adding and undoing steps, and the cleaned frames.
// Every step is tried on the take's frames (with the steps already in force) before it is
// stored, so a step that cannot apply (a swap on a one-person take, a trim outside the take)
// is refused with CleaningError and nothing is written.
#pragma once

#include <string>
#include <vector>

#include "annotate/cleaning.h"
#include "dataset/study.h"

namespace pairlab::annotate {

// Appends `step` (operation and parameters filled, e.g. by trim_step()) to the take's recipe
// under `annotator`; returns the row id.
Id add_cleaning(Study& study, Id take_id, CleaningStep step, const std::string& annotator);

// Appends `step` to the recipe of every take that has frames, in one transaction: a step that
// cannot apply to one take (a swap on a one-person take) refuses the whole batch, naming the
// take, and nothing is written. Returns how many takes received it.
int add_cleaning_to_every_take(Study& study, const CleaningStep& step,
                               const std::string& annotator);

// Deactivates the step in force at `position` (appends an inactive row; history keeps both).
// Refused when what remains does not replay.
Id undo_cleaning(Study& study, Id take_id, int position, const std::string& annotator);

// Original frames with the active steps replayed.
std::vector<Frame> cleaned_frames(const Study& study, Id take_id);

// The annotation as it reads on the cleaned take (see cleaned_view()).
Annotation cleaned_annotation(const Study& study, const Annotation& annotation);

}  // namespace pairlab::annotate
