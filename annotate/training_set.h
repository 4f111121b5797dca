// The training set handed to the trainer: accepted takes, each with the annotation training
// uses and its cleaned frames.
//
// For each take asked for:
//   - the annotation is the adjudicated one (or, with `annotator` set, that annotator's
//     current version);
//   - a take without one is left out, unless fall_back_to_suggestion is set: then the stored
//     "suggested" annotation is used (computed on the fly when the take has none stored);
//   - a take whose annotation is not accepted is left out (suggestions carry no decision and
//     are taken as accepted only in the fallback);
//   - the frames are the cleaned frames (recipe replayed), cut to the annotation's trim and
//     renumbered from 0 with time from 0; the annotation is moved to the same numbering
//     (contact frame and trim) and read through the recipe (person swaps, mirrors).
// Left-out takes are listed with the reason in TrainingSet::skipped.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dataset/study.h"

namespace pairlab::annotate {

struct TrainingSetOptions {
  std::optional<std::string> annotator;  // empty: the adjudicated annotation
  bool fall_back_to_suggestion = false;
  bool require_accepted = true;
};

struct LabelledTake {
  Take take;
  std::vector<Frame> frames;  // cleaned, trimmed, renumbered from 0
  Annotation annotation;      // in the numbering and persons of `frames`
};

struct SkippedTake {
  Id take_id = 0;
  std::string take_key;
  std::string reason;
};

struct TrainingSet {
  std::vector<LabelledTake> takes;
  std::vector<SkippedTake> skipped;
};

TrainingSet training_set(const Study& study, const std::vector<Id>& take_ids,
                         const TrainingSetOptions& options = {});
std::vector<LabelledTake> training_takes(const Study& study, const std::vector<Id>& take_ids,
                                         const TrainingSetOptions& options = {});

}  // namespace pairlab::annotate
